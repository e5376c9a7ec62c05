// bench/CpuGaps.hpp counts the steps between two clock reads longer than a threshold: checked
// on a clock of the test's own, whose reads step by 1 us with three known jumps.
#include "bench/CpuGaps.hpp"

#include <gtest/gtest.h>

#include <vector>

using tumble::count_gaps;
using tumble::CpuGaps;

namespace {

// Reads 0, 1, 2, ... us, with jumps of 10, 3 and 50 us after the 5th, 20th and 30th reads.
struct SteppedClock {
  std::vector<double> jumps_after_read;  // us added after read r (index r), 0 elsewhere
  int reads = 0;
  double t_us = 0;
  double operator()() {
    const double now = t_us * 1e-6;
    t_us += 1 + (reads < static_cast<int>(jumps_after_read.size()) ? jumps_after_read[reads] : 0);
    ++reads;
    return now;
  }
};

}  // namespace

TEST(CpuGaps, CountsTheStepsLongerThanTheThresholdAndTheirTime) {
  SteppedClock clock;
  clock.jumps_after_read.assign(100, 0);
  clock.jumps_after_read[5] = 10;   // a step of 11 us
  clock.jumps_after_read[20] = 3;   // 4 us
  clock.jumps_after_read[30] = 50;  // 51 us
  const CpuGaps g = count_gaps(clock, 200e-6, 5e-6);  // only steps over 5 us count
  EXPECT_EQ(g.gaps, 2);
  EXPECT_NEAR(g.lost_s, 62e-6, 1e-12);
  // Up to the first read at or past 200 us (the jumps shift the reads off the whole 200: 201).
  EXPECT_NEAR(g.seconds, 201e-6, 1e-12);
  EXPECT_NEAR(g.lost_share(), 62.0 / 201, 1e-9);
  EXPECT_NEAR(g.mean_gap_us(), 31, 1e-6);
  EXPECT_NEAR(g.per_second(), 2 / 201e-6, 1e-6);
}

TEST(CpuGaps, AClockWithoutJumpsHasNoGaps) {
  SteppedClock clock;
  const CpuGaps g = count_gaps(clock, 50e-6, 2e-6);
  EXPECT_EQ(g.gaps, 0);
  EXPECT_EQ(g.lost_s, 0);
  EXPECT_EQ(g.mean_gap_us(), 0);
  EXPECT_EQ(CpuGaps{}.lost_share(), 0);  // nothing measured: no share
}

TEST(CpuGaps, ACpuTheProcessMayNotUseIsRefusedByName) {
  try {
    tumble::cpu_gaps({100000}, 0.01, 2e-6);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("100000"), std::string::npos) << e.what();
  }
}

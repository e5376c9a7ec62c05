// Same seed and scene, 1 thread and 2 threads: identical state bit for bit.
#include "TestWorlds.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>
#include <random>

using namespace tumble;
using namespace tumble::test;

namespace {

World make_drum_world() { return drum_bed_world(3); }

BeadState run(int threads, int steps) {
  omp_set_num_threads(threads);
  World w = make_drum_world();
  for (int s = 0; s < steps; ++s) EXPECT_FALSE(w.step());
  EXPECT_GT(w.diagnostics().bead_contacts, 50);  // a dense, colliding bed
  return w.beads();
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

}  // namespace

TEST(Determinism, OneAndTwoThreadsGiveIdenticalPositionsAfter1000Steps) {
  const BeadState one = run(1, 1000);
  const BeadState two = run(2, 1000);
  omp_set_num_threads(2);
  ASSERT_EQ(one.size(), two.size());
  EXPECT_TRUE(same_bits(one.x, two.x));
  EXPECT_TRUE(same_bits(one.v, two.v));
  EXPECT_TRUE(same_bits(one.w, two.w));
}

// More threads than cores, and an odd count: the force stage cuts its blocks into as many
// runs of equal work as there are threads, and the cut must not change a bit.
TEST(Determinism, ThreeAndFiveThreadsGiveTheBitsOfOne) {
  const BeadState one = run(1, 1000);
  for (int threads : {3, 5}) {
    const BeadState many = run(threads, 1000);
    ASSERT_EQ(one.size(), many.size());
    EXPECT_TRUE(same_bits(one.x, many.x)) << threads << " threads";
    EXPECT_TRUE(same_bits(one.w, many.w)) << threads << " threads";
  }
  omp_set_num_threads(2);
}

TEST(Determinism, RestoredStateContinuesBitForBit) {
  omp_set_num_threads(2);
  const BeadState straight = run(2, 1000);
  World first = make_drum_world();
  for (int s = 0; s < 400; ++s) ASSERT_FALSE(first.step());
  const WorldState saved = first.export_state();
  World second = make_drum_world();
  second.import_state(saved);
  EXPECT_EQ(second.step_count(), 400);
  for (int s = 0; s < 600; ++s) ASSERT_FALSE(second.step());
  EXPECT_TRUE(same_bits(straight.x, second.beads().x));
  EXPECT_TRUE(same_bits(straight.v, second.beads().v));
  EXPECT_TRUE(same_bits(straight.w, second.beads().w));
  World third = make_drum_world();
  for (int s = 0; s < 1000; ++s) ASSERT_FALSE(third.step());
  EXPECT_EQ(second.diagnostics().rebuilds, third.diagnostics().rebuilds);  // the same rebuild schedule
}

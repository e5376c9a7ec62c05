// The cut in force (World::thread_run_firsts) and what it moves between the cores' caches
// (bench/CutTraffic.hpp, bench_engine's "cut" line): counted by hand on a small list, and on a
// real team's lists, where the beads read from a run above are the beads summed from slots.
#include "TestWorlds.hpp"
#include "bench/CutTraffic.hpp"

#include <gtest/gtest.h>
#include <omp.h>

using namespace tumble;
using namespace tumble::test;

namespace {

// 8 beads, pairs sorted by first bead; the second sides' slots in the order of the second
// beads (ContactLists.cpp's layout).
BeadPairList small_list() {
  BeadPairList l;
  l.pair = {{0, 1}, {2, 4}, {3, 4}, {3, 5}, {5, 6}};
  l.touching = {1, 1, 0, 1, 1};
  l.second_slot = {0, 1, 2, 3, 4};
  l.first_partner = {0, 0, 2, 3, 2, 3, 5, 7};
  return l;
}

}  // namespace

TEST(CutTraffic, CountsThePairsBeadsAndLinesAcrossACutByHand) {
  const CutTraffic c = cut_traffic(small_list(), {0, 4, 8});
  EXPECT_EQ(c.team, 2);
  EXPECT_EQ(c.cross_candidates, 3);  // (2,4), (3,4), (3,5)
  EXPECT_EQ(c.cross_touching, 2);    // (2,4), (3,5)
  EXPECT_EQ(c.far_beads, 2);         // 4 and 5
  // Centres of 4 and 5 share a 64-byte line (32 bytes each); their speeds (24 bytes) share one
  // line too, and so do their spins.
  EXPECT_EQ(c.far_lines, 3);
  EXPECT_EQ(c.beads_in_slots, 2);    // 4 and 5: their first partners lie below the run
  EXPECT_EQ(c.slot_lines, 2);        // slots 1 (bytes 48-95: line 0) and 3 (144-191: line 2)
  EXPECT_EQ(c.lines(), 5);
}

TEST(CutTraffic, NothingCrossesWithoutACut) {
  const CutTraffic one = cut_traffic(small_list(), {0, 8});
  EXPECT_EQ(one.team, 0);
  EXPECT_EQ(one.lines(), 0);
  EXPECT_EQ(cut_traffic(small_list(), {}).team, 0);
}

TEST(CutTraffic, ATeamOfTwoReadsAboveItsCutWhatItSumsFromSlots) {
  omp_set_num_threads(2);
  World w = drum_bed_world(5);
  for (int s = 0; s < 300; ++s) ASSERT_FALSE(w.step()) << s;
  const std::size_t n = w.beads().size();
  // The engine's cut: two runs covering every bead. Where it falls follows the threads' learned
  // speeds (ThreadRuns::learn), so on a loaded machine one run may be empty: the counts are
  // checked at a cut of the test's own as well.
  const std::vector<std::size_t> firsts = w.thread_run_firsts();
  ASSERT_EQ(firsts.size(), 3u);
  EXPECT_EQ(firsts[0], 0u);
  EXPECT_LE(firsts[1], n);
  EXPECT_EQ(firsts[2], n);
  for (const std::vector<std::size_t>& runs : {firsts, std::vector<std::size_t>{0, n / 2, n}}) {
    const CutTraffic c = cut_traffic(w.bead_pairs(), runs);
    EXPECT_EQ(c.team, 2);
    EXPECT_GE(c.cross_candidates, c.cross_touching);
    // A bead is summed from slots exactly when a pair from a run below reads it.
    EXPECT_EQ(c.beads_in_slots, c.far_beads) << "cut at " << runs[1];
  }
  const CutTraffic middle = cut_traffic(w.bead_pairs(), {0, n / 2, n});
  EXPECT_GT(middle.cross_candidates, 0);
  EXPECT_GT(middle.cross_touching, 0);
  EXPECT_GT(middle.far_lines, 0);
  EXPECT_GT(middle.slot_lines, 0);
  omp_set_num_threads(1);
  World alone = drum_bed_world(5);
  for (int s = 0; s < 50; ++s) ASSERT_FALSE(alone.step()) << s;
  const std::vector<std::size_t> one = alone.thread_run_firsts();
  EXPECT_TRUE(one.empty() || one.size() == 2u);
  EXPECT_EQ(cut_traffic(alone.bead_pairs(), one).lines(), 0);
}

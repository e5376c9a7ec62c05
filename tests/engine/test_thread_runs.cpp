// Each thread's run of beads (engine/ThreadRuns.hpp): the runs cover every bead once, in order;
// they split the counted work evenly at first, then in proportion to each thread's measured
// speed; and the cut never changes a result (the determinism hash test runs 1 and 2 threads).
#include "engine/ThreadRuns.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace tumble;

namespace {

// Work of blocks [0, block) when block b costs cost[b].
struct RunningWork {
  std::vector<double> cost;
  double operator()(std::size_t block) const {
    double sum = 0;
    for (std::size_t b = 0; b < block && b < cost.size(); ++b) sum += cost[b];
    return sum;
  }
};

double work_of(const ThreadRuns& runs, int t, const RunningWork& work) {
  const auto [first, last] = runs.blocks(t);
  return work(last) - work(first);
}

}  // namespace

TEST(ThreadRuns, TheRunsCoverEveryBeadOnceInOrder) {
  for (const std::size_t beads : {0u, 1u, 63u, 64u, 65u, 1000u, 2734u}) {
    for (const int threads : {1, 2, 3, 7}) {
      ThreadRuns runs;
      const std::size_t blocks = (beads + 63) / 64;
      runs.cut(beads, 64, threads, RunningWork{std::vector<double>(blocks, 1.0)});
      ASSERT_TRUE(runs.valid_for(beads, threads));
      std::size_t next = 0;
      for (int t = 0; t < threads; ++t) {
        const auto [first, last] = runs.beads(t, threads, beads);
        EXPECT_EQ(first, next) << beads << " beads, thread " << t << " of " << threads;
        EXPECT_LE(first, last);
        next = last;
      }
      EXPECT_EQ(next, beads);
      // Another team size (a stage before the first cut of that team): equal counts, all beads.
      next = 0;
      for (int t = 0; t < threads + 1; ++t) {
        const auto [first, last] = runs.beads(t, threads + 1, beads);
        EXPECT_EQ(first, next);
        EXPECT_LE(last - first, beads / (threads + 1) + 1);
        next = last;
      }
      EXPECT_EQ(next, beads);
    }
  }
}

TEST(ThreadRuns, TheFirstCutSplitsTheCountedWorkEvenly) {
  // The bottom of a bed: the first half of the blocks costs three times the second.
  RunningWork work;
  for (int b = 0; b < 400; ++b) work.cost.push_back(b < 200 ? 3.0 : 1.0);
  ThreadRuns runs;
  runs.cut(400 * 64, 64, 2, work);
  const double total = work(400);
  EXPECT_NEAR(work_of(runs, 0, work), total / 2, 3.0);
  EXPECT_NEAR(work_of(runs, 1, work), total / 2, 3.0);
  EXPECT_LT(runs.blocks(0).second, 200u);  // fewer, costlier blocks for thread 0
}

TEST(ThreadRuns, SharesFollowTheThreadsSpeedHalfWayPerLearn) {
  RunningWork work{std::vector<double>(1000, 1.0)};
  ThreadRuns runs;
  runs.cut(1000 * 64, 64, 2, work);
  EXPECT_DOUBLE_EQ(runs.share(0), 0.5);
  // Thread 1 is twice as slow per unit of work: its fair share is 1/3.
  for (int round = 0; round < 12; ++round) {
    const double w0 = work_of(runs, 0, work), w1 = work_of(runs, 1, work);
    const double before = runs.share(1);
    runs.learn({w0 * 1.0, w1 * 2.0});
    if (round == 0) {
      EXPECT_NEAR(runs.share(1), 0.5 * (0.5 + 1.0 / 3.0), 2e-3);  // half way
    }
    EXPECT_LE(runs.share(1), before + 1e-12);  // never overshoots
    EXPECT_NEAR(runs.share(0) + runs.share(1), 1.0, 1e-12);
    runs.cut(1000 * 64, 64, 2, work);
  }
  EXPECT_NEAR(runs.share(1), 1.0 / 3.0, 2e-3);
  EXPECT_NEAR(work_of(runs, 1, work), 1000.0 / 3.0, 2.0);
}

TEST(ThreadRuns, AStalledOrEmptyIntervalDoesNotStarveAThread) {
  RunningWork work{std::vector<double>(1000, 1.0)};
  ThreadRuns runs;
  runs.cut(1000 * 64, 64, 2, work);
  runs.learn({0.0, 1.0});  // no time measured for thread 0: nothing learned
  EXPECT_DOUBLE_EQ(runs.share(0), 0.5);
  runs.learn({1.0});  // the wrong team size: nothing learned
  EXPECT_DOUBLE_EQ(runs.share(0), 0.5);
  for (int round = 0; round < 30; ++round) {  // thread 1 a thousand times slower
    runs.learn({work_of(runs, 0, work) * 1e-3, work_of(runs, 1, work)});
    runs.cut(1000 * 64, 64, 2, work);
  }
  EXPECT_GT(runs.share(1), 0.04);  // a tenth of an even share, less the normalisation
  EXPECT_GT(runs.blocks(1).second, runs.blocks(1).first);
}

TEST(ThreadRuns, ASmallBedKeepsABlockForEveryThreadAndItsShareRecovers) {
  // 10 blocks (a 600-bead bed): thread 0 stalled for a while, its share driven to the floor,
  // which alone would round to no block at all; then both threads equally fast again.
  RunningWork work{std::vector<double>(10, 1.0)};
  ThreadRuns runs;
  runs.cut(10 * 64, 64, 2, work);
  for (int round = 0; round < 30; ++round) {
    runs.learn({work_of(runs, 0, work) * 1e3, work_of(runs, 1, work)});
    runs.cut(10 * 64, 64, 2, work);
    ASSERT_GT(runs.blocks(0).second, runs.blocks(0).first) << "round " << round;
    ASSERT_GT(runs.blocks(1).second, runs.blocks(1).first) << "round " << round;
  }
  EXPECT_LT(runs.share(0), 0.06);
  for (int round = 0; round < 30; ++round) {
    runs.learn({work_of(runs, 0, work), work_of(runs, 1, work)});
    runs.cut(10 * 64, 64, 2, work);
  }
  EXPECT_GT(runs.share(0), 0.4);  // it learned again
  EXPECT_GE(runs.blocks(0).second - runs.blocks(0).first, 4u);
  // Three threads on three blocks: one each, whatever the shares.
  RunningWork three{std::vector<double>(3, 1.0)};
  ThreadRuns tiny;
  tiny.cut(3 * 64, 64, 3, three);
  for (int round = 0; round < 10; ++round) {
    tiny.learn({work_of(tiny, 0, three) * 1e3, work_of(tiny, 1, three), work_of(tiny, 2, three) * 1e3});
    tiny.cut(3 * 64, 64, 3, three);
  }
  for (int t = 0; t < 3; ++t) EXPECT_EQ(tiny.blocks(t).second - tiny.blocks(t).first, 1u) << "thread " << t;
}

TEST(ThreadRuns, TheCutIsTheBlockBoundaryNearestTheShare) {
  // 43 blocks of equal work (drum100's 2,734 beads): half the work is 21.5 blocks. Rounding
  // down gave thread 0 the 21 blocks whatever its share; a share of 0.51 (21.93 blocks) must
  // give it 22.
  RunningWork work{std::vector<double>(43, 1.0)};
  ThreadRuns runs;
  runs.cut(2734, 64, 2, work);
  EXPECT_EQ(runs.blocks(0).second, 21u);  // 21.5: either is nearest; the lower one
  // Thread 1 a little slower per unit of work, until thread 0's share is near 0.51.
  for (int round = 0; round < 20 && runs.share(0) < 0.509; ++round) {
    runs.learn({work_of(runs, 0, work) * 1.0, work_of(runs, 1, work) * 1.05});
    runs.cut(2734, 64, 2, work);
  }
  ASSERT_GT(runs.share(0), 0.505);
  ASSERT_LT(runs.share(0), 0.52);
  EXPECT_EQ(runs.blocks(0).second, 22u) << "share " << runs.share(0);
}

// World::step() runs a step that builds no lists in one parallel region
// (World::run_stages_of_step); calling the stage functions one by one must give the same bits,
// on 1 and 2 threads, through list builds, bead reorders and the step's wall transforms.
#include "TestWorlds.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>

using namespace tumble;
using namespace tumble::test;

namespace {

void step_stage_by_stage(World& w) {
  w.integrate_positions();
  w.move_kinematic_bodies();
  w.detect();
  w.update_contacts_and_forces();
  w.accumulate_forces();
  w.integrate_velocities();
  // step() also counts the step; observe() would report the same problems.
}

bool same_bits(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Eigen::Vector3d)) == 0;
}

}  // namespace

TEST(StepInOneRegion, EqualsTheStagesCalledOneByOne) {
  for (const int threads : {1, 2}) {
    omp_set_num_threads(threads);
    // Reorders every 2 list builds, so that the region path meets reordered beads often.
    const auto often = [](WorldSettings& s) { s.reorder_every_rebuilds = 2; };
    World fused = drum_bed_world(3, often), staged = drum_bed_world(3, often);
    ASSERT_FALSE(fused.step());  // the first step also evaluates F(0): both take it through step()
    ASSERT_FALSE(staged.step());
    std::int64_t builds_before = staged.diagnostics().rebuilds;
    for (int s = 0; s < 800; ++s) {
      ASSERT_FALSE(fused.step()) << s;
      step_stage_by_stage(staged);
      ASSERT_FALSE(staged.observe()) << s;
    }
    EXPECT_TRUE(same_bits(fused.beads().x, staged.beads().x)) << threads << " threads";
    EXPECT_TRUE(same_bits(fused.beads().v, staged.beads().v)) << threads << " threads";
    EXPECT_TRUE(same_bits(fused.beads().w, staged.beads().w)) << threads << " threads";
    EXPECT_TRUE(same_bits(fused.beads().force, staged.beads().force)) << threads << " threads";
    EXPECT_EQ(fused.diagnostics().rebuilds, staged.diagnostics().rebuilds);
    EXPECT_EQ(fused.diagnostics().bead_contacts, staged.diagnostics().bead_contacts);
    EXPECT_DOUBLE_EQ(fused.diagnostics().max_overlap_ratio, staged.diagnostics().max_overlap_ratio);
    // The run built its lists (the region's other way out) and took steps without (the region).
    EXPECT_GT(staged.diagnostics().rebuilds - builds_before, 10);
    EXPECT_LT(staged.diagnostics().rebuilds - builds_before, 700);
    EXPECT_GT(fused.diagnostics().bead_contacts, 50);
    // Most of the region's steps ran as the pipelined sweep; the stages one by one never do.
    EXPECT_GT(fused.diagnostics().pipelined_steps, 400);
    EXPECT_EQ(staged.diagnostics().pipelined_steps, 0);
  }
}

// Runs two drum beds, one with a speed-only setting changed, side by side for 600 steps on 1
// and 2 threads, and compares their bits (x, v, w, and the force when with_force).
template <class Change>
void expect_same_bits_with(const Change& change, bool with_force) {
  for (const int threads : {1, 2}) {
    omp_set_num_threads(threads);
    const auto often = [](WorldSettings& s) { s.reorder_every_rebuilds = 2; };
    World base = drum_bed_world(5, often), changed = drum_bed_world(5, often);
    change(changed);
    for (int s = 0; s < 600; ++s) {
      ASSERT_FALSE(base.step()) << s;
      ASSERT_FALSE(changed.step()) << s;
    }
    EXPECT_TRUE(same_bits(base.beads().x, changed.beads().x)) << threads << " threads";
    EXPECT_TRUE(same_bits(base.beads().v, changed.beads().v)) << threads << " threads";
    EXPECT_TRUE(same_bits(base.beads().w, changed.beads().w)) << threads << " threads";
    if (with_force) {
      EXPECT_TRUE(same_bits(base.beads().force, changed.beads().force)) << threads << " threads";
    }
    EXPECT_GT(base.diagnostics().bead_contacts, 50);
  }
}

// The force stage's partner prefetch (engine/PartnerPrefetch.hpp) is speed only: with it off,
// the same bed runs the same bits, on 1 and 2 threads (the threads' runs start their requests
// at their own first block), and the sanitized build checks its reads of the lists' offsets.
TEST(StepInOneRegion, ThePartnerPrefetchChangesNoBit) {
  ASSERT_TRUE(WorldSettings{}.prefetch_partners);  // the default
  expect_same_bits_with([](World& w) { w.set_prefetch_partners(false); }, false);
}

// Where the second sides are summed (engine/SecondSideSink.hpp) changes no bit: the sweep sums
// them in pair order as it meets them, the accumulation stage sums the slots in the same
// order. With every bead's in its slots, and with the sweep's (on 2 threads, the beads near
// the cut still use their slots), the same bed runs the same bits.
TEST(StepInOneRegion, TheSecondSidesSummedInTheSweepChangeNoBit) {
  ASSERT_TRUE(WorldSettings{}.second_sides_in_sweep);  // the default
  expect_same_bits_with([](World& w) { w.set_second_sides_in_sweep(false); }, true);
}

// The pipelined sweep (World::run_stages_of_step: the drift just ahead of the force stage, the
// closing kick right behind it) runs the same bits as the stages in passes of their own, on 1
// and 2 threads (where the upper run's head is drifted first), through list builds and bead
// reorders; the staged step's forces are the same too.
TEST(StepInOneRegion, ThePipelinedSweepChangesNoBit) {
  ASSERT_TRUE(WorldSettings{}.pipelined_sweep);  // the default
  expect_same_bits_with([](World& w) { w.set_pipelined_sweep(false); }, true);
  omp_set_num_threads(2);
  World w = drum_bed_world(5);
  for (int s = 0; s < 300; ++s) ASSERT_FALSE(w.step());
  EXPECT_GT(w.diagnostics().pipelined_steps, 150);
  w.set_pipelined_sweep(false);
  const std::int64_t before = w.diagnostics().pipelined_steps;
  for (int s = 0; s < 50; ++s) ASSERT_FALSE(w.step());
  EXPECT_EQ(w.diagnostics().pipelined_steps, before);
}

// A pipelined step takes its move check from the last closing kick (ClosingKick), found for
// the step length and drum of that moment. A driver that changes the step or the drum between
// steps must get what the stages one by one give: the same list builds and the same bits.
TEST(StepInOneRegion, AStepOrDrumChangedBetweenStepsIsNotJudgedByAnOldMoveCheck) {
  for (const int threads : {1, 2}) {
    omp_set_num_threads(threads);
    World fused = drum_bed_world(7), staged = drum_bed_world(7);
    staged.set_pipelined_sweep(false);
    const double dt = fused.settings().time_step_s;
    for (int s = 0; s < 600; ++s) {
      for (World* w : {&fused, &staged}) {
        if (s % 7 == 3) w->set_time_step(s % 2 ? 2.5 * dt : 0.4 * dt);
        if (s % 50 == 25) {
          DrumMotion m;
          m.speed_rpm = s % 100 == 25 ? 300 : 30;
          w->set_drum_motion(m);
        }
        ASSERT_FALSE(w->step()) << s;
      }
    }
    EXPECT_GT(fused.diagnostics().pipelined_steps, 100);
    EXPECT_EQ(fused.diagnostics().rebuilds, staged.diagnostics().rebuilds) << threads << " threads";
    EXPECT_TRUE(same_bits(fused.beads().x, staged.beads().x)) << threads << " threads";
    EXPECT_TRUE(same_bits(fused.beads().v, staged.beads().v)) << threads << " threads";
  }
  omp_set_num_threads(2);
}

// The team's waits (StageTimes::team_wait): none on one thread; on two, more than nothing and
// less than the team's thread-time in the steps that built no lists (two threads cannot wait
// on each other longer than they ran).
TEST(StepInOneRegion, TheTeamsWaitsAreCountedWithinItsThreadTime) {
  for (const int threads : {1, 2}) {
    omp_set_num_threads(threads);
    World w = drum_bed_world(3);
    const double t0 = omp_get_wtime();
    for (int s = 0; s < 300; ++s) ASSERT_FALSE(w.step());
    const double wall = omp_get_wtime() - t0;
    const StageTimes& times = w.stage_times();
    if (threads == 1) {
      EXPECT_EQ(times.team_wait, 0.0);
    } else {
      EXPECT_GT(times.team_wait, 0.0);
      EXPECT_LT(times.team_wait, threads * wall);
    }
  }
  omp_set_num_threads(2);
}

// The steps that build lists are timed whole and apart (StageTimes::building): a step adds to
// it exactly when it builds the lists, and never more than its own wall time.
TEST(StepInOneRegion, TheStepsThatBuildListsAreTimedApart) {
  for (const int threads : {1, 2}) {
    omp_set_num_threads(threads);
    World w = drum_bed_world(3);
    ASSERT_FALSE(w.step());  // (the first step's lists come before its stages)
    int built = 0, plain = 0;
    for (int s = 0; s < 300; ++s) {
      const double before = w.stage_times().building;
      const std::int64_t rebuilds = w.diagnostics().rebuilds;
      const double t0 = omp_get_wtime();
      ASSERT_FALSE(w.step());
      const double wall = omp_get_wtime() - t0;
      const double added = w.stage_times().building - before;
      if (w.diagnostics().rebuilds > rebuilds) {
        ++built;
        EXPECT_GT(added, 0.0) << s;
        EXPECT_LE(added, wall) << s;
      } else {
        ++plain;
        EXPECT_EQ(added, 0.0) << s;
      }
    }
    EXPECT_GT(built, 0) << threads << " threads";
    EXPECT_GT(plain, built) << threads << " threads";
  }
  omp_set_num_threads(2);
}

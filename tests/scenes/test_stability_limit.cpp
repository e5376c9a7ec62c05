// time_step.stability_limit: the step is cut when the contact stability bound of the present
// contacts exceeds the limit, by the documented factor, logged, carried by checkpoints, and a
// resumed run with cuts equals the uninterrupted one.
#include "scenes/Checkpoint.hpp"
#include "scenes/InputError.hpp"
#include "scenes/RunFolder.hpp"
#include "scenes/SceneReader.hpp"
#include "scenes/Simulation.hpp"
#include "test_checkpoint_scene.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>

using namespace tumble;
using namespace tumble::test;

namespace {

// The tiny checkpoint scene with a coarse step (0.9 of Rayleigh) and a limit its settled bed
// exceeds, so that the step is cut while settling.
std::string cut_scene_text(const std::string& time_step) {
  std::string text = tiny_scene_text(0.1, "tiny_cut");
  const std::string from = "time_step: {rayleigh_fraction: 0.4}";
  text.replace(text.find(from), from.size(), "time_step: " + time_step);
  return text;
}

}  // namespace

TEST(StabilityLimit, CutsTheStepByTheDocumentedFactorWhenTheBoundIsAbove) {
  const std::string dir = fresh_dir("stability_cut");
  Simulation sim(read_scene(write_text(dir + "/s.yaml", cut_scene_text("{rayleigh_fraction: 0.9, stability_limit: 0.3}"))));
  const double dt0 = sim.time_step().time_step_s;
  EXPECT_NEAR(dt0, 0.9 * sim.time_step().rayleigh_s, 1e-15);
  const auto r = sim.settle();
  ASSERT_FALSE(r.problem) << r.problem.message;
  const auto& cuts = sim.time_step().cuts;
  ASSERT_FALSE(cuts.empty());
  EXPECT_DOUBLE_EQ(cuts.front().from_s, dt0);
  double dt = dt0;
  for (const TimeStepCut& c : cuts) {
    EXPECT_GT(c.bound, 0.3);
    EXPECT_DOUBLE_EQ(c.from_s, dt);  // cuts chain, and the step only goes down
    EXPECT_DOUBLE_EQ(c.to_s, c.from_s * 0.9 * 0.3 / c.bound);
    EXPECT_GE(c.bead_id, 0);
    dt = c.to_s;
  }
  EXPECT_DOUBLE_EQ(sim.world().settings().time_step_s, dt);
  EXPECT_DOUBLE_EQ(sim.time_step().time_step_s, dt);
  // The settled bed at the cut step, measured now: close to the limit (contacts change
  // between checks, so a little above it is possible, not far).
  EXPECT_LT(sim.world().contact_stability().bound, 0.3 * 1.2);
}

TEST(StabilityLimit, NoLimitOrABoundBelowItLeavesTheStepAlone) {
  const std::string dir = fresh_dir("stability_none");
  for (const std::string& ts : {std::string("{rayleigh_fraction: 0.4}"), std::string("{rayleigh_fraction: 0.4, stability_limit: 2}")}) {
    Simulation sim(read_scene(write_text(dir + "/s.yaml", cut_scene_text(ts))));
    const double dt0 = sim.time_step().time_step_s;
    ASSERT_FALSE(sim.settle().problem);
    for (int s = 0; s < 2000; ++s) ASSERT_FALSE(sim.rotate_step());
    EXPECT_TRUE(sim.time_step().cuts.empty()) << ts;
    EXPECT_EQ(sim.world().settings().time_step_s, dt0) << ts;
    EXPECT_LT(sim.world().contact_stability().bound, 2.0) << ts;
  }
}

TEST(StabilityLimit, IsReadWithItsRangeAndRefusedOutsideIt) {
  const std::string dir = fresh_dir("stability_keys");
  const Scene s = read_scene(write_text(dir + "/ok.yaml", cut_scene_text("{rayleigh_fraction: 0.4, stability_limit: 0.8}")));
  ASSERT_TRUE(s.time_step.stability_limit);
  EXPECT_DOUBLE_EQ(*s.time_step.stability_limit, 0.8);
  for (const std::string& bad : {std::string("0"), std::string("-1"), std::string("2.5"), std::string("fast")}) {
    const std::string file = write_text(dir + "/bad.yaml", cut_scene_text("{stability_limit: " + bad + "}"));
    try {
      read_scene(file);
      ADD_FAILURE() << "stability_limit " << bad << " was accepted";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("bad.yaml"), std::string::npos) << what;
      EXPECT_NE(what.find("stability_limit"), std::string::npos) << what;
    }
  }
}

TEST(StabilityLimit, ACheckpointCarriesTheCutStepAndTheResumedRunIsBitIdentical) {
  const std::string dir = fresh_dir("stability_resume");
  const Scene scene = read_scene(write_text(dir + "/s.yaml", cut_scene_text("{rayleigh_fraction: 0.9, stability_limit: 0.3}")));
  RunOptions straight;
  straight.out_dir = dir + "/straight";
  std::vector<std::string> lines;
  straight.log = [&](const std::string& line) { lines.push_back(line); };
  const RunOutcome a = run_scene(scene, straight);
  ASSERT_TRUE(a.ok) << a.message;
  int cut_lines = 0;
  for (const auto& l : lines) cut_lines += l.find("time step cut at t = ") != std::string::npos;
  EXPECT_GT(cut_lines, 0);
  const Checkpoint end = read_checkpoint(straight.out_dir + "/checkpoint.bin");
  EXPECT_LT(end.world.time_step_s, 0.9 * Simulation(scene).time_step().rayleigh_s);

  // Stopped in the middle of settling (after the first cut) and resumed: the same run.
  std::atomic<int> stop{0};
  RunOptions part;
  part.out_dir = dir + "/parts";
  part.stop = &stop;
  part.log = [&](const std::string& line) {
    if (line.find("time step cut at t = ") != std::string::npos) stop = 15;
  };
  const RunOutcome b = run_scene(scene, part);
  ASSERT_EQ(b.stopped_by_signal, 15);
  stop = 0;
  part.log = {};
  const RunOutcome c = resume_run(part);
  ASSERT_TRUE(c.ok) << c.message;
  EXPECT_EQ(c.steps, a.steps);
  EXPECT_EQ(read_bytes(straight.out_dir + "/timeseries.csv"), read_bytes(part.out_dir + "/timeseries.csv"));
  EXPECT_EQ(encode_checkpoint(read_checkpoint(straight.out_dir + "/checkpoint.bin")),
            encode_checkpoint(read_checkpoint(part.out_dir + "/checkpoint.bin")));
}

// Run-time safety: beads that leave the drum are counted and removed; an overlap above 5 %
// of a diameter or a NaN stops the step with a message naming the bead and the step; settings out
// of range are refused when the World is built, naming the setting.
#include "TestWorlds.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>

using namespace tumble;
using namespace tumble::test;

namespace {
World contained_world() {
  WorldSettings s;
  s.time_step_s = 1e-5;
  s.containment = {0.02, 0.01};
  PairTable t(2);
  t.set(0, 0, {0.3, 0.5, 0.0});
  t.set(0, 1, {0.3, 0.5, 0.0});
  t.set(1, 1, {0.3, 0.5, 0.0});
  return World(s, {ca(), steel()}, t);
}
}  // namespace

TEST(Safety, BeadsOutsideTheDrumAreCountedAndRemoved) {
  World w = contained_world();
  w.add_bead(bead(7, 1e-3, {0, 0, 0}));
  w.add_bead(bead(8, 1e-3, {0.03, 0, 0}));   // 10 mm beyond the 20 mm radius
  w.add_bead(bead(9, 1e-3, {0, 0, -0.016})); // beyond the panels
  EXPECT_FALSE(w.step());
  EXPECT_EQ(w.beads().size(), 1u);
  EXPECT_EQ(w.beads().id[0], 7);
  EXPECT_EQ(w.diagnostics().beads_lost, 2);
  EXPECT_EQ(w.lost_bead_ids(), (std::vector<std::int64_t>{8, 9}));
  for (int s = 0; s < 10; ++s) EXPECT_FALSE(w.step());  // the remaining bead goes on
}

TEST(Safety, ExcessiveOverlapStopsNamingBeadAndStep) {
  World w = contained_world();
  w.add_bead(bead(3, 1e-3, {0, 0, 0}));
  w.add_bead(bead(4, 0.8e-3, {1.6e-3, 0, 0}));  // overlap 0.2 mm: 12.5 % of the smaller diameter
  const StepProblem p = w.step();
  ASSERT_TRUE(p);
  EXPECT_EQ(p.kind, StepProblem::Kind::ExcessiveOverlap);
  EXPECT_EQ(p.bead_id, 4);
  EXPECT_EQ(p.step, 1);
  EXPECT_NEAR(p.value, 0.125, 0.01);
  EXPECT_NE(p.message.find("bead 4"), std::string::npos) << p.message;
  EXPECT_NE(p.message.find("step 1"), std::string::npos) << p.message;
  EXPECT_NE(p.message.find("worst contact is with bead 3"), std::string::npos) << p.message;
}

TEST(Safety, TheOverlapLimitIsTheWorldsSetting) {
  // The same 12.5 % overlap passes under a 20 % limit (a scene's max_overlap_percent) and
  // stops under 10 %, and the message says the limit in force.
  for (const double limit : {0.20, 0.10}) {
    WorldSettings s;
    s.time_step_s = 1e-5;
    s.containment = {0.02, 0.01};
    s.max_overlap_ratio = limit;
    PairTable t(1);
    t.set(0, 0, {0.3, 0.5, 0.0});
    World w(s, {ca()}, t);
    w.add_bead(bead(3, 1e-3, {0, 0, 0}));
    w.add_bead(bead(4, 0.8e-3, {1.6e-3, 0, 0}));
    const StepProblem p = w.step();
    EXPECT_EQ(static_cast<bool>(p), limit < 0.125) << limit;
    if (p) {
      EXPECT_NE(p.message.find("above the limit of 10 %"), std::string::npos) << p.message;
    }
  }
}

TEST(Safety, NotANumberStopsNamingTheBead) {
  World w = contained_world();
  w.add_bead(bead(5, 1e-3, {0, 0, 0}));
  w.add_bead(bead(6, 1e-3, {0.005, 0, 0}, {std::numeric_limits<double>::quiet_NaN(), 0, 0}));
  const StepProblem p = w.step();
  ASSERT_TRUE(p);
  EXPECT_EQ(p.kind, StepProblem::Kind::NotANumber);
  EXPECT_EQ(p.bead_id, 6);
  EXPECT_NE(p.message.find("bead 6"), std::string::npos) << p.message;
}

TEST(Safety, AWorldRefusesSettingsOutOfRangeAndNamesThem) {
  // The scene reader refuses these too; a driver that builds its WorldSettings itself gets the
  // same refusal from the engine, with the setting's name and what is allowed.
  const auto refusal = [](auto&& change) {
    try {
      drum_bed_world(5, change);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string reorder = refusal([](WorldSettings& s) { s.reorder_every_rebuilds = -1; });
  EXPECT_NE(reorder.find("reorder_every_rebuilds -1"), std::string::npos) << reorder;
  EXPECT_NE(reorder.find("0 (never) or more"), std::string::npos) << reorder;
  const std::string threads = refusal([](WorldSettings& s) { s.threads = -2; });
  EXPECT_NE(threads.find("threads -2"), std::string::npos) << threads;
  const std::string overlap = refusal([](WorldSettings& s) { s.max_overlap_ratio = 0; });
  EXPECT_NE(overlap.find("max_overlap_ratio"), std::string::npos) << overlap;
  EXPECT_EQ(refusal([](WorldSettings& s) { s.reorder_every_rebuilds = 0; }), "");  // never: allowed
}

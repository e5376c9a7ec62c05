// Per-bead skins (engine/BeadSkins.hpp): each bead's skin from its speed at every list build,
// and the rebuild rule on the excesses (move minus the bead's own skin). They change which
// pairs are candidates and how often the lists are built, never a contact: the trajectory of
// a flowing bed is the uniform skin's, bit for bit, and every overlapping pair is a candidate
// at every step.
#include "engine/BeadSkins.hpp"
#include "engine/LargestMoves.hpp"
#include "TestWorlds.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <limits>

using namespace tumble;
using namespace tumble::test;

namespace {
PerBeadSkinSettings skins(double min_m, double max_m, double lookahead_s, double wall_m = 1e-4) {
  PerBeadSkinSettings s;
  s.enabled = true;
  s.min_m = min_m;
  s.max_m = max_m;
  s.lookahead_s = lookahead_s;
  s.wall_m = wall_m;
  return s;
}

// Every pair whose spheres overlap, by brute force, must be a candidate.
int overlapping_pairs_missing(const World& w) {
  const BeadState& b = w.beads();
  const auto& pl = w.bead_pairs();
  std::set<std::pair<int, int>> listed(pl.pair.begin(), pl.pair.end());
  int missing = 0;
  for (std::size_t i = 0; i < b.size(); ++i)
    for (std::size_t j = i + 1; j < b.size(); ++j)
      if ((b.x[i] - b.x[j]).norm() < b.radius[i] + b.radius[j])
        missing += listed.count({static_cast<int>(i), static_cast<int>(j)}) == 0;
  return missing;
}
}  // namespace

TEST(BeadSkins, ASkinGrowsWithSpeedFromTheMinimumToTheMaximum) {
  const PerBeadSkinSettings s = skins(1e-4, 5e-4, 2e-3);
  EXPECT_DOUBLE_EQ(bead_skin(s, Eigen::Vector3d::Zero()), 1e-4);
  EXPECT_DOUBLE_EQ(bead_skin(s, Eigen::Vector3d(0.1, 0, 0)), 1e-4 + 2e-4);   // 0.1 m/s x 2 ms
  EXPECT_DOUBLE_EQ(bead_skin(s, Eigen::Vector3d(0, 0, -0.1)), 1e-4 + 2e-4);  // the speed, any direction
  EXPECT_DOUBLE_EQ(bead_skin(s, Eigen::Vector3d(3, 0, 0)), 5e-4);            // capped
}

TEST(BeadSkins, SettingsOutOfRangeAreRefusedNamingTheSetting) {
  EXPECT_NO_THROW(validate(skins(1e-4, 1e-4, 0)));
  const auto message = [](const PerBeadSkinSettings& s) {
    try {
      validate(s);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message(skins(0, 1e-4, 1e-3)).find("min"), std::string::npos);
  EXPECT_NE(message(skins(2e-4, 1e-4, 1e-3)).find("max"), std::string::npos);
  EXPECT_NE(message(skins(1e-4, 2e-4, -1)).find("lookahead"), std::string::npos);
  EXPECT_NE(message(skins(1e-4, 2e-4, 1e-3, 0)).find("walls"), std::string::npos);
  EXPECT_NE(message(skins(1e-4, std::numeric_limits<double>::infinity(), 1e-3)).find("max"), std::string::npos);
  World w = drum_bed_world(1);
  EXPECT_THROW(w.set_per_bead_skin(skins(1e-4, 5e-5, 1e-3)), std::invalid_argument);
}

TEST(LargestMoves, ExcessesExceedWhenTheTwoLargestAddUpPastZeroOrTheWallsUseTheirAllowance) {
  LargestMoves m;
  EXPECT_FALSE(m.exceeds_bead_skins(1e-4, 0));  // no beads
  m.add_excess(-3e-5);
  EXPECT_FALSE(m.exceeds_bead_skins(1e-4, 9e-5));  // one bead: no pair, and -3e-5 + 9e-5 < 1e-4
  EXPECT_TRUE(m.exceeds_bead_skins(1e-4, 1.31e-4));
  m.add_excess(2e-5);
  EXPECT_FALSE(m.exceeds_bead_skins(1e-4, 0));  // 2e-5 - 3e-5 < 0: the pair's skins still cover both moves
  LargestMoves other;
  other.add_excess(1.5e-5);
  other.add_excess(-1e-3);
  m.merge(other);
  EXPECT_DOUBLE_EQ(m.first_excess, 2e-5);
  EXPECT_DOUBLE_EQ(m.second_excess, 1.5e-5);
  EXPECT_TRUE(m.exceeds_bead_skins(1e-4, 0));
}

TEST(BeadSkins, AFastBeadMeetingARestingOneTouchesAtTheFirstOverlappingStep) {
  // One bead at rest (the narrowest skin, 20 um) and one flying at it at 1 m/s (its skin at
  // the build: 20 um + 1 m/s x 0.2 ms = 220 um; 20 um a step): the contact must be listed at
  // the first step where the spheres overlap, for starting gaps that put the last build
  // before the touch at every distance. No walls, and an allowance for them that never
  // binds: only the pair rule decides.
  const double r = 1e-3;
  for (double gap = 0.4e-3; gap < 1.2e-3; gap += 0.0137e-3) {
    World w = make_world(2e-5, {0.3, 0.5, 0.01}, {0.3, 0.5, 0.01}, {}, Eigen::Vector3d::Zero(), BeadPairMethod::CellGrid,
                         [](WorldSettings& s) { s.per_bead_skin = skins(2e-5, 1e-3, 2e-4, 1e-2); });
    w.add_bead(bead(0, r, {0, 0, 0}));
    w.add_bead(bead(1, r, {2 * r + gap, 0, 0}, {-1.0, 0, 0}));
    int touched_steps = 0;
    for (int s = 0; s < 60; ++s) {
      ASSERT_FALSE(w.step());
      const BeadState& b = w.beads();
      const bool overlap = (b.x[0] - b.x[1]).norm() < b.radius[0] + b.radius[1];
      ASSERT_EQ(any_pair_touching(w), overlap) << "gap " << gap << ", step " << s;
      touched_steps += overlap;
    }
    EXPECT_GT(touched_steps, 0) << "the beads never met (gap " << gap << ")";
  }
}

TEST(BeadSkins, AFlowingBedRunsTheUniformSkinsTrajectoryBitForBitWithFewerBuilds) {
  // The same rotating bed with the test worlds' uniform 0.2 mm skin and with per-bead skins
  // (40 um at rest up to 0.6 mm). The memory order stays put (reorder off), so every force is
  // summed in the same order: the states must be equal to the bit, on the grid and on Bullet's
  // broadphase, while the per-bead lists are built less often. At every step, every
  // overlapping pair is a candidate.
  for (const BeadPairMethod method : {BeadPairMethod::CellGrid, BeadPairMethod::BulletBroadphase})
   for (const bool drum_frame : {true, false}) {
    const auto uniform = [&](WorldSettings& s) {
      s.reorder_every_rebuilds = 0;
      s.finder.bead_pairs = method;
    };
    const auto per_bead = [&](WorldSettings& s) {
      uniform(s);
      s.per_bead_skin = skins(4e-5, 6e-4, 4e-3, 1e-4);
      s.per_bead_skin.drum_frame = drum_frame;
    };
    World a = drum_bed_world(5, uniform);
    World b = drum_bed_world(5, per_bead);
    int missing = 0;
    for (int s = 0; s < 1500; ++s) {
      ASSERT_FALSE(a.step());
      ASSERT_FALSE(b.step());
      if (s % 5 == 0) missing += overlapping_pairs_missing(b);
    }
    EXPECT_EQ(missing, 0);
    const BeadState &x = a.beads(), &y = b.beads();
    ASSERT_EQ(x.size(), y.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      ASSERT_EQ(x.x[i], y.x[i]) << "bead " << i;
      ASSERT_EQ(x.v[i], y.v[i]) << "bead " << i;
      ASSERT_EQ(x.w[i], y.w[i]) << "bead " << i;
    }
    EXPECT_GT(a.diagnostics().wall_contacts, 0);
    EXPECT_LT(b.diagnostics().rebuilds, a.diagnostics().rebuilds) << "per-bead skins should build less often here";
  }
}

TEST(BeadSkins, InTheDrumsFrameBeadsTurningWithTheDrumCountAsAtRest) {
  // No gravity, 12 beads far apart on a ring of 15 mm, each moving at the drum's own speed
  // there (60 rpm: 0.094 m/s). In the lab they travel a skin every few milliseconds; in the
  // drum's frame they drift off the circle only as w^2 r t^2 / 2, so the lists last far longer.
  std::int64_t builds[2];
  for (const bool drum_frame : {true, false}) {
    World w = make_world(2e-5, {0.3, 0.5, 0.01}, {0.3, 0.5, 0.01}, {}, Eigen::Vector3d::Zero(), BeadPairMethod::CellGrid,
                         [&](WorldSettings& s) {
                           s.per_bead_skin = skins(5e-5, 1e-3, 2e-3);
                           s.per_bead_skin.drum_frame = drum_frame;
                         });
    DrumMotion m;
    m.speed_rpm = 60;
    w.set_drum_motion(m);
    const double omega = m.target_omega(), r = 0.015;
    for (int k = 0; k < 12; ++k) {
      const double a = 2 * M_PI * k / 12;
      const Eigen::Vector3d x(r * std::cos(a), r * std::sin(a), 0);
      w.add_bead(bead(k, 1e-3, x, Eigen::Vector3d(0, 0, omega).cross(x)));
    }
    ASSERT_FALSE(w.step());
    const std::int64_t first = w.diagnostics().rebuilds;
    for (int s = 0; s < 2000; ++s) ASSERT_FALSE(w.step());
    builds[drum_frame] = w.diagnostics().rebuilds - first;
  }
  EXPECT_GE(builds[false], 10);  // 0.04 s at 0.094 m/s: 3.8 mm of travel, skins of 0.24 mm
  EXPECT_LE(builds[true], builds[false] / 3);
}

namespace {
// A box baffle of half-size a centred at (c, 0, 0) in the drum's frame.
TriangleMesh baffle_mesh(double c, double a) {
  TriangleMesh m = box_mesh(a);
  m.name = "baffle";
  for (auto& v : m.vertices) v.x() += c;
  return m;
}
}  // namespace

TEST(BeadSkins, ABaffleSweepingOntoABeadAtRestTouchesItAtTheFirstOverlappingStep) {
  // The walls do not move in the drum's frame, so there the rule has no wall move to add:
  // instead the beads move. A bead at rest in the lab (no gravity), just ahead of a 4 mm box
  // baffle turning at 60 rpm (0.094 m/s at 15 mm): the contact must be listed at the first step
  // where the bead overlaps the box, for several starting angles.
  const double c = 0.015, a = 2e-3, r = 1e-3;
  for (double start = 0.22; start < 0.40; start += 0.0173) {
    World w = make_world(2e-5, {0.3, 0.5, 0.01}, {0.3, 0.5, 0.01}, {}, Eigen::Vector3d::Zero(), BeadPairMethod::CellGrid,
                         [](WorldSettings& s) { s.per_bead_skin = skins(2e-5, 1e-3, 1e-3, 3e-5); });
    w.add_wall({"baffle", 1, false, WallShape::ConvexHull}, baffle_mesh(c, a));
    DrumMotion m;
    m.speed_rpm = 60;
    w.set_drum_motion(m);
    const Eigen::Vector3d p(c * std::cos(start), c * std::sin(start), 0);
    w.add_bead(bead(0, r, p));
    int touched_steps = 0;
    for (int s = 0; s < 2000 && touched_steps < 3; ++s) {
      ASSERT_FALSE(w.step());
      // The bead's centre in the baffle's frame, and its distance from the box.
      const double angle = w.drum_angle();
      const Eigen::Vector3d x = w.beads().x[0];
      const Eigen::Vector3d q(std::cos(angle) * x.x() + std::sin(angle) * x.y(),
                              -std::sin(angle) * x.x() + std::cos(angle) * x.y(), x.z());
      const Eigen::Vector3d outside(std::max(std::abs(q.x() - c) - a, 0.0), std::max(std::abs(q.y()) - a, 0.0),
                                    std::max(std::abs(q.z()) - a, 0.0));
      const double distance = outside.norm();
      if (std::abs(distance - r) < 1e-9) continue;  // too close to call
      const bool overlap = distance < r;
      ASSERT_EQ(w.diagnostics().wall_contacts > 0, overlap) << "start " << start << ", step " << s;
      touched_steps += overlap;
    }
    EXPECT_GT(touched_steps, 0) << "the baffle never reached the bead (start " << start << ")";
  }
}

TEST(BeadSkins, SwitchingThemOnAndOffBetweenStepsRebuildsAtOnceAndKeepsTheContacts) {
  World a = drum_bed_world(3, [](WorldSettings& s) { s.reorder_every_rebuilds = 0; });
  World b = drum_bed_world(3, [](WorldSettings& s) { s.reorder_every_rebuilds = 0; });
  for (int s = 0; s < 400; ++s) {
    ASSERT_FALSE(a.step());
    ASSERT_FALSE(b.step());
  }
  b.set_per_bead_skin(skins(3e-5, 4e-4, 3e-3));
  const std::int64_t builds = b.diagnostics().rebuilds;
  ASSERT_FALSE(a.step());
  ASSERT_FALSE(b.step());
  EXPECT_EQ(b.diagnostics().rebuilds, builds + 1);
  for (int s = 0; s < 300; ++s) {
    ASSERT_FALSE(a.step());
    ASSERT_FALSE(b.step());
  }
  b.set_per_bead_skin(PerBeadSkinSettings{});  // off again: the uniform skin
  for (int s = 0; s < 300; ++s) {
    ASSERT_FALSE(a.step());
    ASSERT_FALSE(b.step());
  }
  for (std::size_t i = 0; i < a.beads().size(); ++i) ASSERT_EQ(a.beads().x[i], b.beads().x[i]) << "bead " << i;
}

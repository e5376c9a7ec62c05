// Head-on impacts recover the restitution coefficient; the contact lasts the Hertz time.
#include "contact/EffectiveProperties.hpp"
#include "contact/TimeStep.hpp"
#include "TestWorlds.hpp"

#include <gtest/gtest.h>

#include <cstdio>

using namespace tumble;
using namespace tumble::test;

namespace {

const double kR = 1e-3;  // 2 mm CA beads

struct Impact {
  double restitution;
  double contact_time;
};

Impact bead_bead_impact(double e, double v0) {
  const Material m = ca();
  const double estar = effective_youngs(m, m);
  const double mstar = effective_mass(1280 * 4.0 / 3 * M_PI * kR * kR * kR, 1280 * 4.0 / 3 * M_PI * kR * kR * kR);
  const double tc = hertz_contact_time(mstar, kR / 2, estar, 2 * v0);
  World w = make_world(tc / 2000, {0.3, e, 0}, {0.3, e, 0}, {}, Eigen::Vector3d::Zero());
  w.add_bead(bead(0, kR, {-kR - 1e-6, 0, 0}, {v0, 0, 0}));
  w.add_bead(bead(1, kR, {kR + 1e-6, 0, 0}, {-v0, 0, 0}));
  int touching_steps = 0;
  for (int s = 0; s < 20000; ++s) {
    w.step();
    if (!w.bead_pairs().touching.empty() && w.bead_pairs().touching[0]) ++touching_steps;
    else if (touching_steps > 0) break;
  }
  const double v_after = w.beads().v[1].x() - w.beads().v[0].x();
  return {v_after / (2 * v0), touching_steps * w.settings().time_step_s};
}

Impact bead_wall_impact(double e, double v0) {
  const double tc = hertz_contact_time(1280 * 4.0 / 3 * M_PI * kR * kR * kR, kR, effective_youngs(ca(), steel()), v0);
  World w = make_world(tc / 2000, {0.3, e, 0}, {0.3, e, 0}, {}, Eigen::Vector3d::Zero());
  w.add_wall({"plane", 1, false, WallShape::TriangleMesh}, plane_mesh(0.01));
  w.add_bead(bead(0, kR, {0.001, kR + 1e-6, 0.002}, {0, -v0, 0}));
  int touching_steps = 0;
  for (int s = 0; s < 20000; ++s) {
    w.step();
    if (w.wall_candidates().size() && w.wall_candidates().touching[0]) ++touching_steps;
    else if (touching_steps > 0) break;
  }
  return {w.beads().v[0].y() / v0, touching_steps * w.settings().time_step_s};
}

}  // namespace

class Restitution : public ::testing::TestWithParam<double> {};

TEST_P(Restitution, BeadBeadHeadOnRecoversCoefficient) {
  const double e = GetParam();
  for (double v0 : {0.05, 0.5}) {
    const double got = bead_bead_impact(e, v0).restitution;
    std::printf("measured: bead-bead e = %.3f at %.2f m/s gives %.5f\n", e, v0, got);
    EXPECT_NEAR(got, e, 0.03 * e) << "v0 " << v0;
  }
}

TEST_P(Restitution, BeadWallHeadOnRecoversCoefficient) {
  const double e = GetParam();
  for (double v0 : {0.05, 0.5}) {
    const double got = bead_wall_impact(e, v0).restitution;
    std::printf("measured: bead-wall e = %.3f at %.2f m/s gives %.5f\n", e, v0, got);
    EXPECT_NEAR(got, e, 0.03 * e) << "v0 " << v0;
  }
}

INSTANTIATE_TEST_SUITE_P(PaperAndBounds, Restitution, ::testing::Values(0.3, 0.5, 0.9));

TEST(ContactDuration, MatchesHertzTimeAsRestitutionTendsToOne) {
  const Material m = ca();
  const double mass = 1280 * 4.0 / 3 * M_PI * kR * kR * kR;
  for (double v0 : {0.05, 0.5}) {
    const double tc_pair = hertz_contact_time(mass / 2, kR / 2, effective_youngs(m, m), 2 * v0);
    const double got_pair = bead_bead_impact(0.999, v0).contact_time;
    EXPECT_NEAR(got_pair, tc_pair, 0.03 * tc_pair);
    const double tc_wall = hertz_contact_time(mass, kR, effective_youngs(m, steel()), v0);
    const double got_wall = bead_wall_impact(0.999, v0).contact_time;
    EXPECT_NEAR(got_wall, tc_wall, 0.03 * tc_wall);
    std::printf("measured: contact time at e = 0.999, %.2f m/s: bead-bead %.4g s (Hertz %.4g), bead-wall %.4g s (Hertz %.4g)\n",
                v0, got_pair, tc_pair, got_wall, tc_wall);
  }
}

TEST(ContactDuration, LongerAtLowRestitutionAsCONTACTmdSays) {
  // About 19 % longer at e = 0.3 than the elastic Hertz time.
  const double mass = 1280 * 4.0 / 3 * M_PI * kR * kR * kR;
  const double tc = hertz_contact_time(mass / 2, kR / 2, effective_youngs(ca(), ca()), 1.0);
  const double ratio = bead_bead_impact(0.3, 0.5).contact_time / tc;
  std::printf("measured: contact time at e = 0.3 over the elastic Hertz time: %.4f\n", ratio);
  EXPECT_NEAR(ratio, 1.19, 0.03);
}

// DAR of a synthetic bed with a plane free surface at a known angle.
#include "analysis/AngleOfRepose.hpp"
#include "SyntheticBed.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

using namespace tumble;
using namespace tumble::analysis;

namespace {

Snapshot plane_bed(double angle_deg, double sign, unsigned seed) {
  Snapshot s = test::empty_drum();
  const double b = sign * std::tan(angle_deg * std::numbers::pi / 180);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::bernoulli_distribution small(0.77);
  while (s.size() < 20000) {
    const int c = small(rng) ? 0 : 1;
    const double r = 0.5 * s.classes[c].diameter_m;
    const double x = 0.15 * u(rng), y = 0.15 * u(rng), z = 0.0195 + 0.0015 * u(rng);
    // Whole bead below the plane y = -0.04 + b x, centre inside the drum.
    if (x * x + y * y > (0.15 - r) * (0.15 - r)) continue;
    if ((y - (-0.04 + b * x)) / std::sqrt(1 + b * b) > -r) continue;
    test::add_bead(s, c, x, y, z);
  }
  return s;
}

}  // namespace

TEST(AngleOfRepose, PlaneSurfaceAt27DegreesWithinHalfADegree) {
  for (double sign : {1.0, -1.0}) {
    const Snapshot s = plane_bed(27.0, sign, 7);
    const auto a = dynamic_angle_of_repose(s, AngleOfReposeSettings{});
    EXPECT_NEAR(a.angle_deg, 27.0, 0.5);
    EXPECT_GT(a.slope * sign, 0);
    EXPECT_GT(a.points, 10);
    EXPECT_LT(a.residual_m, 0.002);
  }
}

TEST(AngleOfRepose, StrayFlyingBeadIsRejected) {
  Snapshot s = plane_bed(27.0, 1.0, 8);
  test::add_bead(s, 1, 0.0, 0.05, 0.0195);   // far above the surface, middle of the span
  const auto a = dynamic_angle_of_repose(s, AngleOfReposeSettings{});
  EXPECT_NEAR(a.angle_deg, 27.0, 0.5);
}

TEST(AngleOfRepose, EmptyFrontLayerGivesNaN) {
  Snapshot s = test::empty_drum();
  test::add_bead(s, 0, 0, -0.1, 0);
  EXPECT_TRUE(std::isnan(dynamic_angle_of_repose(s, AngleOfReposeSettings{}).angle_deg));
}

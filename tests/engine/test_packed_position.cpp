// The force stage's packed overlap test must decide exactly as the Eigen expression it
// replaces, also for pairs whose distance equals the sum of radii to the last bits.
#include "engine/PackedPosition.hpp"

#include <gtest/gtest.h>

#include <random>

namespace tumble {
namespace {

TEST(PackedPosition, OverlapDecidesAsEigensSquaredNormOnBoundaryPairs) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), radius(0.5e-3, 2e-3), tiny(-4e-16, 4e-16);
  int both = 0, neither = 0;
  for (int trial = 0; trial < 200000; ++trial) {
    const Eigen::Vector3d a(0.1 * unit(rng), 0.1 * unit(rng), 0.02 * unit(rng));
    Eigen::Vector3d dir(unit(rng), unit(rng), unit(rng));
    dir.normalize();
    const double ra = radius(rng), rb = radius(rng);
    // The partner at the sum of radii, give or take a few last bits.
    const Eigen::Vector3d b = a + (ra + rb) * (1.0 + tiny(rng)) * dir;
    const bool eigen = (a - b).squaredNorm() < (ra + rb) * (ra + rb);
    const bool packed = spheres_overlap({a.x(), a.y(), a.z(), ra}, {b.x(), b.y(), b.z(), rb});
    ASSERT_EQ(packed, eigen) << "trial " << trial;
    (eigen ? both : neither) += 1;
  }
  // Both outcomes occur, so the comparison above tested the boundary and not one side of it.
  EXPECT_GT(both, 1000);
  EXPECT_GT(neither, 1000);
}

}  // namespace
}  // namespace tumble

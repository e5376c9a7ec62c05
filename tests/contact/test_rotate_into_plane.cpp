// The tangential spring is carried into the new tangent plane with its length kept, by a
// series for small turns of the normal and the exact formula otherwise (MindlinTangential.hpp).
#include "contact/MindlinTangential.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace tumble;

TEST(RotateIntoPlane, KeepsTheLengthAndLiesInThePlaneForSmallAndLargeTurns) {
  const Eigen::Vector3d xi(2e-6, -1e-6, 0);  // in the plane z = 0
  for (double angle : {0.0, 1e-9, 1e-6, 1e-4, 1e-3, 2e-3, 0.1, 1.0, 1.5}) {
    const Eigen::Vector3d n = Eigen::Vector3d(0.3 * std::sin(angle), std::sin(angle), std::cos(angle)).normalized();
    const Eigen::Vector3d r = rotate_into_plane(xi, n);
    EXPECT_NEAR(r.norm(), xi.norm(), 1e-15 * xi.norm()) << "turn " << angle;
    EXPECT_NEAR(r.dot(n), 0.0, 1e-15 * xi.norm()) << "turn " << angle;
    // Same direction as the projection.
    const Eigen::Vector3d p = xi - xi.dot(n) * n;
    EXPECT_NEAR(r.normalized().dot(p.normalized()), 1.0, 1e-15) << "turn " << angle;
  }
}

TEST(RotateIntoPlane, ZeroAndNormalSpringsGiveZero) {
  const Eigen::Vector3d n(0, 0, 1);
  EXPECT_EQ(rotate_into_plane(Eigen::Vector3d::Zero(), n), Eigen::Vector3d::Zero());
  EXPECT_EQ(rotate_into_plane(Eigen::Vector3d(0, 0, 3e-6), n), Eigen::Vector3d::Zero());
}

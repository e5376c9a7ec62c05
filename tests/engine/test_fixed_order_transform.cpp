// Rigid transforms with a fixed summation order (engine/FixedOrderTransform.hpp): the rows are
// summed left to right, whatever the build's SIMD width, and the inverse undoes the transform.
#include "engine/FixedOrderTransform.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace tumble;

TEST(FixedOrderTransform, RowsSumLeftToRight) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 1000; ++k) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = Eigen::AngleAxisd(3 * u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
    t.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng));
    const Eigen::Vector3d v(u(rng), u(rng), u(rng));
    const Eigen::Vector3d p = transformed(t, v);
    for (int r = 0; r < 3; ++r) {
      double sum = t.linear()(r, 0) * v.x();
      sum = sum + t.linear()(r, 1) * v.y();
      sum = sum + t.linear()(r, 2) * v.z();
      sum = sum + t.translation()(r);
      EXPECT_EQ(p(r), sum);
    }
    const Eigen::Vector3d back = transformed(rigid_inverse(t), p);
    EXPECT_NEAR((back - v).norm(), 0.0, 4e-15);  // |v| <= 1.7, |t| <= 1.7: a few ulps
    EXPECT_NEAR((rotated(t.linear(), v) - t.linear() * v).norm(), 0.0, 2e-15);  // Eigen's, up to rounding
  }
}

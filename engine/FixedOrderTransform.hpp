#pragma once
// Rotations and rigid transforms of 3-vectors with every row summed in one fixed order
// (r0 x + r1 y + r2 z, left to right, then the translation). Eigen's matrix-vector products
// choose their summation order by the build's SIMD width, so a -march=native build and a
// portable one moved the walls by different last bits; with these both give the same bits
// (tests/engine/test_fixed_order_transform.cpp; the determinism hash holds in both builds).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tumble {

inline Eigen::Vector3d rotated(const Eigen::Matrix3d& r, const Eigen::Vector3d& v) {
  return {r(0, 0) * v.x() + r(0, 1) * v.y() + r(0, 2) * v.z(), r(1, 0) * v.x() + r(1, 1) * v.y() + r(1, 2) * v.z(),
          r(2, 0) * v.x() + r(2, 1) * v.y() + r(2, 2) * v.z()};
}

inline Eigen::Vector3d transformed(const Eigen::Isometry3d& t, const Eigen::Vector3d& v) {
  return rotated(t.linear(), v) + t.translation();
}

// The inverse of a rigid transform: R^T and -R^T t.
inline Eigen::Isometry3d rigid_inverse(const Eigen::Isometry3d& t) {
  Eigen::Isometry3d inv = Eigen::Isometry3d::Identity();
  inv.linear() = t.linear().transpose();
  inv.translation() = -rotated(inv.linear(), t.translation());
  return inv;
}

}  // namespace tumble

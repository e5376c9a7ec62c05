#pragma once
// A bead's centre and radius in one 32-byte aligned record: the force stage copies them here
// once per step (engine/World.cpp), so that the candidate test and the pair batches' gathers
// read one cache line per partner bead instead of a 24-byte position that may straddle two
// lines plus a radius from another array. A copy, not the state: BeadState keeps x and radius.
#include <Eigen/Core>

namespace tumble {

struct alignas(32) PackedPosition {
  double x, y, z;  // m
  double radius;   // m
};

// Whether beads a and b overlap, in exactly the operations of
// (x_a - x_b).squaredNorm() < (r_a + r_b)^2 with Eigen's Vector3d ((x^2 + y^2) + z^2, in the
// portable and the native build alike; tests/engine/test_packed_position.cpp).
inline bool spheres_overlap(const PackedPosition& a, const PackedPosition& b) {
  const double dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
  const double sum_r = a.radius + b.radius;
  return (dx * dx + dy * dy) + dz * dz < sum_r * sum_r;
}

}  // namespace tumble

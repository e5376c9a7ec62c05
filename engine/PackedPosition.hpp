#pragma once
// A bead's centre and radius in one 32-byte aligned record: the force stage copies them here
// once per step (engine/World.cpp), so that the candidate test and the pair batches' gathers
// read one cache line per partner bead instead of a 24-byte position that may straddle two
// lines plus a radius from another array. A copy, not the state: BeadState keeps x and radius.
#include "contact/SpherePair.hpp"

#include <Eigen/Core>

namespace tumble {

struct alignas(32) PackedPosition {
  double x, y, z;  // m
  double radius;   // m
};

// Whether beads a and b overlap (contact/SpherePair.hpp's test, as every search makes it).
inline bool spheres_overlap(const PackedPosition& a, const PackedPosition& b) {
  return spheres_within(a.x - b.x, a.y - b.y, a.z - b.z, a.radius + b.radius);
}

}  // namespace tumble

#pragma once
// Geometry and relative motion of two touching spheres (bead 1 at x1, bead 2 at x2), per lane
// (contact/Lanes.hpp): the normal from bead 2 to bead 1, the overlap, the arms from each
// centre to the contact point (half the overlap taken from each) and the velocity of bead 1's
// contact point relative to bead 2's. The engine's batched loop and the one-contact checks
// share it, so both see the same bits. And the distance test that decides which pairs are
// candidates and which touch.
#include "contact/ContactGeometry.hpp"

namespace tumble {

// Whether two centres (difference dx, dy, dz, m) are closer than reach (m): the one distance
// test of the candidate searches (reach: radii plus the skin) and of the force stage (reach: the
// radii), for one pair (double) or kLanes pairs (Lanes). The sum is Eigen's squaredNorm's,
// (dx^2 + dy^2) + dz^2, so every search decides alike (tests/engine/test_packed_position.cpp).
template <class S>
TUMBLE_INLINE MaskOf<S> spheres_within(S dx, S dy, S dz, S reach) {
  return (dx * dx + dy * dy) + dz * dz < reach * reach;
}

template <class S>
TUMBLE_INLINE ContactGeometryOf<S> sphere_pair_geometry(const VecOf<S>& x1, const VecOf<S>& x2, S radius1, S radius2) {
  const VecOf<S> d = x1 - x2;
  const S dist = lane_sqrt(squared_norm(d));
  ContactGeometryOf<S> g;
  g.normal = d * (1.0 / dist);  // from bead 2 to bead 1
  g.overlap = radius1 + radius2 - dist;
  g.arm1 = radius1 - 0.5 * g.overlap;
  g.arm2 = radius2 - 0.5 * g.overlap;
  return g;
}

// v, w: velocities (m/s) and spins (rad/s) of the two beads.
template <class S>
TUMBLE_INLINE RelativeMotionOf<S> sphere_pair_motion(const ContactGeometryOf<S>& g, const VecOf<S>& v1,
                                                     const VecOf<S>& v2, const VecOf<S>& w1, const VecOf<S>& w2) {
  RelativeMotionOf<S> m;
  const VecOf<S> to_contact_1 = -g.arm1 * g.normal;  // from centre 1 to the contact point
  const VecOf<S> to_contact_2 = g.arm2 * g.normal;   // from centre 2 to the contact point
  m.velocity = v1 - v2 + cross(w1, to_contact_1) - cross(w2, to_contact_2);
  m.spin = w1 - w2;
  return m;
}

}  // namespace tumble

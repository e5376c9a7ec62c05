#pragma once
// The material-pair constants of a batch of kLanes contacts on lanes (engine/PairBatch.hpp,
// engine/WallBatch.hpp): one broadcast per constant when every lane has the same pair (a bed
// of one material, or a batch of like pairs), else each lane's own. R* and m* are the
// caller's (from the two beads, or from the bead alone against a wall).
#include "contact/ContactGeometry.hpp"
#include "contact/Lanes.hpp"

namespace tumble {

TUMBLE_INLINE ContactConstantsOf<Lanes> lane_constants(const ContactConstants* const (&pc)[kLanes]) {
  bool one_pair = true;
  for (int l = 1; l < kLanes; ++l) one_pair &= pc[l] == pc[0];
  const auto field = [&](double ContactConstants::*member) {
    return one_pair ? Lanes(pc[0]->*member) : Lanes([&](int l) { return pc[l]->*member; });
  };
  ContactConstantsOf<Lanes> c;
  c.youngs_star = field(&ContactConstants::youngs_star);
  c.shear_star = field(&ContactConstants::shear_star);
  c.inertia_star = field(&ContactConstants::inertia_star);
  c.beta = field(&ContactConstants::beta);
  c.sliding_friction = field(&ContactConstants::sliding_friction);
  c.rolling_friction = field(&ContactConstants::rolling_friction);
  c.tangential_stiffness_ratio = field(&ContactConstants::tangential_stiffness_ratio);
  c.sqrt_tangential_stiffness_ratio = field(&ContactConstants::sqrt_tangential_stiffness_ratio);
  return c;
}

}  // namespace tumble

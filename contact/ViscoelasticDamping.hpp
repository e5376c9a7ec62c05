#pragma once
// Viscoelastic damping tied to restitution (CONTACT.md):
//   F_d = 2 sqrt(5/6) beta sqrt(S m*) v,  beta = ln e / sqrt(ln^2 e + pi^2) <= 0,
// so F_d opposes v. Used for the normal (S = S_n, v = v_n) and tangential (S_t, v_t) parts.
#include "contact/ContactGeometry.hpp"

#include <cmath>

namespace tumble {

template <class S>
TUMBLE_INLINE S viscoelastic_damping_coefficient(S beta, S stiffness, S mass_star) {
  return 2.0 * std::sqrt(5.0 / 6.0) * beta * lane_sqrt(stiffness * mass_star);  // N s/m, <= 0
}

}  // namespace tumble

#pragma once
// Viscoelastic damping tied to restitution (CONTACT.md):
//   F_d = 2 sqrt(5/6) beta sqrt(S m*) v,  beta = ln e / sqrt(ln^2 e + pi^2) <= 0,
// so F_d opposes v. Used for the normal (S = S_n, v = v_n) and tangential (S_t, v_t) parts.
#include "contact/ContactGeometry.hpp"

#include <cmath>

namespace tumble {

TUMBLE_INLINE double viscoelastic_damping_coefficient(double beta, double stiffness, double mass_star) {
  return 2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(stiffness * mass_star);  // N s/m, <= 0
}

}  // namespace tumble

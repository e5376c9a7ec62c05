#pragma once
// Cohesion slot. None by default; the simplified JKR law of LIGGGHTS ("sjkr"):
//   F_c = k_c A, A = pi a^2 = pi R* delta (Hertz contact area), pulling body 1 towards body 2.
#include "contact/ContactGeometry.hpp"

#include <cmath>
#include <variant>

namespace tumble {

struct NoCohesion {};

struct SimplifiedJkrCohesion {
  double energy_density_j_m3 = 0;  // k_c, J/m^3, >= 0
};

using CohesionLaw = std::variant<NoCohesion, SimplifiedJkrCohesion>;

// Signed normal force, N, along +normal (negative = attractive).
template <class S>
TUMBLE_INLINE S cohesion_force(const NoCohesion&, const ContactConstantsOf<S>&, S) {
  return S(0.0);
}
template <class S>
TUMBLE_INLINE S cohesion_force(const SimplifiedJkrCohesion& law, const ContactConstantsOf<S>& c, S overlap) {
  return -law.energy_density_j_m3 * M_PI * c.radius_star * overlap;
}

}  // namespace tumble

#pragma once
// Hertz normal contact (CONTACT.md "Normal force"):
//   F_n,elastic = 4/3 E* sqrt(R*) delta^(3/2),  S_n = 2 E* sqrt(R* delta).
#include "contact/ContactGeometry.hpp"

#include <cmath>

namespace tumble {

struct HertzNormal {
  double force = 0;      // N, along +normal (pushes body 1 away from body 2)
  double stiffness = 0;  // S_n, N/m
};

TUMBLE_INLINE HertzNormal hertz_normal(const ContactConstants& c, double overlap) {
  const double root = std::sqrt(c.radius_star * overlap);
  return {4.0 / 3.0 * c.youngs_star * root * overlap, 2.0 * c.youngs_star * root};
}

}  // namespace tumble

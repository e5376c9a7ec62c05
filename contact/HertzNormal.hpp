#pragma once
// Hertz normal contact (CONTACT.md "Normal force"):
//   F_n,elastic = 4/3 E* sqrt(R*) delta^(3/2),  S_n = 2 E* sqrt(R* delta).
#include "contact/ContactGeometry.hpp"

#include <cmath>

namespace tumble {

template <class S>
struct HertzNormalOf {
  S force = 0;      // N, along +normal (pushes body 1 away from body 2)
  S stiffness = 0;  // S_n, N/m
};
using HertzNormal = HertzNormalOf<double>;

template <class S>
TUMBLE_INLINE HertzNormalOf<S> hertz_normal(const ContactConstantsOf<S>& c, S overlap) {
  const S root = lane_sqrt(c.radius_star * overlap);
  return {4.0 / 3.0 * c.youngs_star * root * overlap, 2.0 * c.youngs_star * root};
}

}  // namespace tumble

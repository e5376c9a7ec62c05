#pragma once
// Effective properties of a contact between bodies 1 and 2 (CONTACT.md, "Effective properties").
#include "contact/Material.hpp"

#include <cmath>
#include <limits>

namespace tumble {

// 1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2, Pa
inline double effective_youngs(const Material& a, const Material& b) {
  return 1.0 / ((1 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus_pa +
                (1 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus_pa);
}

// 1/G* = 2 (2 - nu1)(1 + nu1)/E1 + 2 (2 - nu2)(1 + nu2)/E2, Pa
inline double effective_shear(const Material& a, const Material& b) {
  return 1.0 / (2 * (2 - a.poisson_ratio) * (1 + a.poisson_ratio) / a.youngs_modulus_pa +
                2 * (2 - b.poisson_ratio) * (1 + b.poisson_ratio) / b.youngs_modulus_pa);
}

// x1 x2 / (x1 + x2) of two finite values, for a double or a batch of lanes (contact/Lanes.hpp):
// R* and m* of two beads, the force stage's pair batches computing them on their lanes.
template <class T>
inline T reduced(const T& x1, const T& x2) {
  return x1 * x2 / (x1 + x2);
}

// R* = R1 R2 / (R1 + R2); a wall passes infinity and gets R* = R1. m
inline double effective_radius(double r1, double r2) {
  if (std::isinf(r2)) return r1;
  return reduced(r1, r2);
}

// m* = m1 m2 / (m1 + m2); a kinematic wall passes infinity and gets m* = m1. kg
inline double effective_mass(double m1, double m2) {
  if (std::isinf(m2)) return m1;
  return reduced(m1, m2);
}

// beta = ln(e) / sqrt(ln(e)^2 + pi^2), 1, beta <= 0 (beta = 0 for e = 1)
inline double damping_beta(double restitution) {
  const double l = std::log(restitution);
  return l / std::sqrt(l * l + M_PI * M_PI);
}

}  // namespace tumble

#pragma once
// Mindlin no-slip tangential spring with history and the Coulomb limit (CONTACT.md):
//   S_t = 8 G* sqrt(R* delta),  F_t = -S_t xi + 2 sqrt(5/6) beta sqrt(S_t m*) v_t,
//   |F_t| <= mu_s F_n; on slip, xi is scaled back so that |S_t xi| = mu_s F_n.
// The spring xi (m) is first rotated into the current tangent plane (normal part projected
// out, length kept), then advanced by v_t dt.
#include "contact/ContactGeometry.hpp"
#include "contact/ViscoelasticDamping.hpp"

#include <algorithm>
#include <cmath>

namespace tumble {

struct MindlinTangential {
  Eigen::Vector3d force;   // N, on body 1, in the tangent plane
  Eigen::Vector3d spring;  // xi after this step, m
  bool sliding = false;    // the Coulomb limit was reached
};

TUMBLE_INLINE Eigen::Vector3d rotate_into_plane(const Eigen::Vector3d& v, const Eigen::Vector3d& n) {
  const double len2 = v.squaredNorm();
  if (len2 == 0) return v;
  const double vn = v.dot(n);
  const Eigen::Vector3d p = v - vn * n;
  // Length kept: p sqrt(|v|^2 / |p|^2) = p / sqrt(1 - r), r = (v.n)^2 / |v|^2. Between two steps
  // the normal turns little and r is tiny: then the series 1 + r/2 + 3r^2/8 is exact in double
  // precision (the next term, 5r^3/16, is below 1e-18) and saves a square root.
  const double r = vn * vn / len2;
  if (r < 1e-6) return p * (1.0 + r * (0.5 + 0.375 * r));
  const double p2 = p.squaredNorm();
  if (p2 == 0) return Eigen::Vector3d::Zero();
  return p * std::sqrt(len2 / p2);
}

// The tangential spring and dashpot from the normal ones (same R*, delta, m*, beta):
//   S_t = 8 G* sqrt(R* delta) = S_n (4 G* / E*),
//   2 sqrt(5/6) beta sqrt(S_t m*) = (normal damping coefficient) sqrt(4 G* / E*).
struct MindlinSpring {
  double stiffness = 0;  // S_t, N/m
  double damping = 0;    // N s/m, <= 0
};

TUMBLE_INLINE MindlinSpring mindlin_spring(const ContactConstants& c, double normal_stiffness, double normal_damping) {
  return {c.tangential_stiffness_ratio * normal_stiffness, c.sqrt_tangential_stiffness_ratio * normal_damping};
}

// normal_force: the total normal force (elastic + damping) used for the Coulomb limit; a
// negative value (the unclamped damping pulling near the end of a contact) allows no friction.
TUMBLE_INLINE MindlinTangential mindlin_tangential(const ContactConstants& c, const MindlinSpring& spring,
                                            double normal_force, const Eigen::Vector3d& n,
                                            const Eigen::Vector3d& v_t, double dt,
                                            const Eigen::Vector3d& spring_before) {
  const double s_t = spring.stiffness;
  Eigen::Vector3d xi = rotate_into_plane(spring_before, n) + v_t * dt;
  Eigen::Vector3d f = -s_t * xi + spring.damping * v_t;
  const double limit = c.sliding_friction * std::max(normal_force, 0.0);
  const double f2 = f.squaredNorm();
  bool sliding = false;
  if (f2 > limit * limit) {
    sliding = true;
    f = f2 > 0 ? Eigen::Vector3d(f * (limit / std::sqrt(f2))) : Eigen::Vector3d::Zero();
    xi = -f / s_t;
  }
  return {f, xi, sliding};
}

}  // namespace tumble

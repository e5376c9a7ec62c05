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

template <class S>
struct MindlinTangentialOf {
  VecOf<S> force;    // N, on body 1, in the tangent plane
  VecOf<S> spring;   // xi after this step, m
  MaskOf<S> sliding;  // the Coulomb limit was reached
};
using MindlinTangential = MindlinTangentialOf<double>;

// Per lane: v with its normal part projected out and its length kept.
template <class S>
TUMBLE_INLINE VecOf<S> rotate_into_plane(const VecOf<S>& v, const VecOf<S>& n) {
  const S len2 = squared_norm(v);
  const S vn = dot(v, n);
  const VecOf<S> p = v - vn * n;
  // Length kept: p sqrt(|v|^2 / |p|^2) = p / sqrt(1 - r), r = (v.n)^2 / |v|^2. Between two steps
  // the normal turns little and r is tiny: then the series 1 + r/2 + 3r^2/8 is exact in double
  // precision (the next term, 5r^3/16, is below 1e-18) and saves a square root.
  const MaskOf<S> none = len2 == 0.0;
  const S r = vn * vn / select(none, S(1.0), len2);
  VecOf<S> out = p * (1.0 + r * (0.5 + 0.375 * r));
  const MaskOf<S> exact = !(r < 1e-6);
  if (any(exact)) {  // a normal that turned by more than 0.06 degrees (rare)
    const S p2 = squared_norm(p);
    const MaskOf<S> flat = p2 == 0.0;
    const VecOf<S> kept = p * lane_sqrt(len2 / select(flat, S(1.0), p2));
    out = select(exact, select(flat, zero_vector<S>(), kept), out);
  }
  return select(none, v, out);
}

inline Eigen::Vector3d rotate_into_plane(const Eigen::Vector3d& v, const Eigen::Vector3d& n) {
  return rotate_into_plane<double>(v, n);
}

// The tangential spring and dashpot from the normal ones (same R*, delta, m*, beta):
//   S_t = 8 G* sqrt(R* delta) = S_n (4 G* / E*),
//   2 sqrt(5/6) beta sqrt(S_t m*) = (normal damping coefficient) sqrt(4 G* / E*).
template <class S>
struct MindlinSpringOf {
  S stiffness = 0;  // S_t, N/m
  S damping = 0;    // N s/m, <= 0
};

template <class S>
TUMBLE_INLINE MindlinSpringOf<S> mindlin_spring(const ContactConstantsOf<S>& c, S normal_stiffness, S normal_damping) {
  return {c.tangential_stiffness_ratio * normal_stiffness, c.sqrt_tangential_stiffness_ratio * normal_damping};
}

// normal_force: the total normal force (elastic + damping) used for the Coulomb limit; a
// negative value (the unclamped damping pulling near the end of a contact) allows no friction.
template <class S>
TUMBLE_INLINE MindlinTangentialOf<S> mindlin_tangential(const ContactConstantsOf<S>& c, const MindlinSpringOf<S>& spring,
                                                        S normal_force, const VecOf<S>& n, const VecOf<S>& v_t,
                                                        double dt, const VecOf<S>& spring_before) {
  const S s_t = spring.stiffness;
  VecOf<S> xi = rotate_into_plane<S>(spring_before, n) + v_t * S(dt);
  VecOf<S> f = -s_t * xi + spring.damping * v_t;
  const S limit = c.sliding_friction * lane_max(normal_force, S(0.0));
  const S f2 = squared_norm(f);
  const MaskOf<S> sliding = f2 > limit * limit;
  if (any(sliding)) {  // scaled back to the Coulomb limit: |S_t xi| = mu_s F_n
    const MaskOf<S> some = f2 > 0.0;
    const VecOf<S> capped = select(some, VecOf<S>(f * (limit / lane_sqrt(select(some, f2, S(1.0))))), zero_vector<S>());
    f = select(sliding, capped, f);
    xi = select(sliding, VecOf<S>(-capped / s_t), xi);
  }
  return {f, xi, sliding};
}

// Where the Coulomb limit is tested (the scene's contact.tangential_limit).
enum class TangentialLimit {
  TotalForce,  // CONTACT.md (mindlin_tangential): spring + dashpot capped at mu_s F_n
  SpringForce  // LIGGGHTS 3.8's `tangential history` (mindlin_tangential_spring_limit)
};

// LIGGGHTS 3.8's variant of the same spring and dashpot (tangential_model_history.h): the
// spring is advanced by v_t dt first and then projected onto the tangent plane (its length not
// kept); the spring force alone is tested against mu_s |F_n|; while sliding the force is the
// spring's, scaled to the limit, with no dashpot, and the spring is set to match; while
// sticking the dashpot is added uncapped, so |F_t| may exceed mu_s |F_n|. For the peer
// comparison (bench/peers/README.md); the default is mindlin_tangential.
template <class S>
TUMBLE_INLINE MindlinTangentialOf<S> mindlin_tangential_spring_limit(const ContactConstantsOf<S>& c,
                                                                     const MindlinSpringOf<S>& spring, S normal_force,
                                                                     const VecOf<S>& n, const VecOf<S>& v_t, double dt,
                                                                     const VecOf<S>& spring_before) {
  const S s_t = spring.stiffness;
  const VecOf<S> advanced = spring_before + v_t * S(dt);
  VecOf<S> xi = advanced - dot(advanced, n) * n;
  const VecOf<S> f_spring = -s_t * xi;
  VecOf<S> f = f_spring + spring.damping * v_t;
  const S limit = c.sliding_friction * select(normal_force < 0.0, S(-normal_force), normal_force);
  const S f2 = squared_norm(f_spring);
  const MaskOf<S> sliding = f2 > limit * limit;
  if (any(sliding)) {  // f2 > limit^2 >= 0: the spring force is not zero here
    const VecOf<S> capped = f_spring * (limit / lane_sqrt(select(sliding, f2, S(1.0))));
    f = select(sliding, capped, f);
    xi = select(sliding, VecOf<S>(-capped / s_t), xi);
  }
  return {f, xi, sliding};
}

}  // namespace tumble

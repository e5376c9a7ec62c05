#pragma once
// Rolling resistance laws (CONTACT.md "Rolling resistance"). One slot, three alternatives.
#include "contact/ContactGeometry.hpp"
#include "contact/MindlinTangential.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <variant>

namespace tumble {

struct NoRollingResistance {};

// EDEM's default ('type A'): tau_i = -mu_r F_n R_i w_rel/|w_rel|, R_i the arm of body i.
// clamp: the torque is scaled down so that it cannot reverse the relative spin within one
// step (the law's jitter near w = 0).
// The two options give LIGGGHTS's variant (rolling_model_cdt.h): the lever R* for both bodies
// (half the arm for two equal beads; R_i against a wall) and the elastic normal force only;
// LIGGGHTS has no clamp. Used to compare the codes (bench/peers/README.md, difference 4).
enum class CdtLever {
  ContactArm,      // R_i, the distance from body i's centre to the contact point (EDEM, CONTACT.md)
  EffectiveRadius  // R* = R_1 R_2 / (R_1 + R_2) for both bodies (LIGGGHTS)
};
struct ConstantDirectionalTorque {
  bool clamp = true;
  CdtLever lever = CdtLever::ContactArm;
  bool elastic_normal_force = false;  // F_n without its damping part (LIGGGHTS) instead of the total
};

// Elastic-plastic spring-dashpot ('type C', Ai et al. 2011, Powder Technol. 206:269):
//   k_r = 2.25 S_n mu_r^2 R*^2, M_k += -k_r w_r dt, |M_k| <= mu_r R* F_n,
//   M_d = -eta 2 sqrt(I_r k_r) w_r while below the limit; w_r the rolling part of w_rel.
struct ElasticPlasticSpringDashpot {
  double viscous_damping_ratio = 0.3;  // eta_r, 1
};

using RollingResistanceLaw =
    std::variant<NoRollingResistance, ConstantDirectionalTorque, ElasticPlasticSpringDashpot>;

// Whether a law keeps a rolling spring in the contact history (the engine stores one per
// contact only then).
template <class Law>
inline constexpr bool keeps_rolling_spring = std::is_same_v<Law, ElasticPlasticSpringDashpot>;

inline bool keeps_rolling_spring_of(const RollingResistanceLaw& law) {
  return std::visit([](const auto& l) { return keeps_rolling_spring<std::decay_t<decltype(l)>>; }, law);
}

template <class S>
struct RollingTorqueOf {
  VecOf<S> on_1 = zero_vector<S>();    // N m, about the centre of body 1
  VecOf<S> on_2 = zero_vector<S>();    // N m, about the centre of body 2
  VecOf<S> spring = zero_vector<S>();  // EPSD spring torque after the step
};
using RollingTorque = RollingTorqueOf<double>;

template <class S>
struct RollingInputOf {
  const ContactConstantsOf<S>& c;
  const ContactGeometryOf<S>& g;
  const RelativeMotionOf<S>& m;
  S normal_force;          // N, total; negative counts as zero
  S elastic_normal_force;  // N, the Hertz part alone
  S normal_stiffness;      // S_n, N/m
  S inv_inertia_1;         // 1/I1, 1/(kg m^2); 0 for a locked or kinematic body
  S inv_inertia_2;
  double dt;               // s
  VecOf<S> spring_before;  // EPSD history, N m
};
using RollingInput = RollingInputOf<double>;

template <class S>
TUMBLE_INLINE RollingTorqueOf<S> rolling_torque(const NoRollingResistance&, const RollingInputOf<S>&) {
  return {};
}

template <class S>
TUMBLE_INLINE RollingTorqueOf<S> rolling_torque(const ConstantDirectionalTorque& law, const RollingInputOf<S>& in) {
  RollingTorqueOf<S> out;
  const S w = lane_sqrt(squared_norm(in.m.spin));
  const S fn = lane_max(law.elastic_normal_force ? in.elastic_normal_force : in.normal_force, S(0.0));
  const MaskOf<S> idle = w == 0.0 || fn == 0.0;  // no torque (and no division by w)
  if (!any(!idle)) return out;
  const VecOf<S> dir = in.m.spin * (1.0 / select(idle, S(1.0), w));
  const bool arms = law.lever == CdtLever::ContactArm;
  // A wall (arm2 = 0) gets no torque; with the R* lever its reaction is not applied either.
  S m1 = in.c.rolling_friction * fn * (arms ? in.g.arm1 : in.c.radius_star);
  S m2 = in.c.rolling_friction * fn * (arms ? in.g.arm2 : select(in.g.arm2 > 0.0, in.c.radius_star, S(0.0)));
  if (law.clamp) {
    const S dw = in.dt * (m1 * in.inv_inertia_1 + m2 * in.inv_inertia_2);
    const MaskOf<S> reverses = dw > w;
    if (any(reverses)) {
      const S s = w / select(reverses, dw, S(1.0));
      m1 = select(reverses, S(m1 * s), m1);
      m2 = select(reverses, S(m2 * s), m2);
    }
  }
  out.on_1 = select(idle, zero_vector<S>(), VecOf<S>(-m1 * dir));
  out.on_2 = select(idle, zero_vector<S>(), VecOf<S>(m2 * dir));
  return out;
}

template <class S>
TUMBLE_INLINE RollingTorqueOf<S> rolling_torque(const ElasticPlasticSpringDashpot& law, const RollingInputOf<S>& in) {
  RollingTorqueOf<S> out;
  const VecOf<S>& n = in.g.normal;
  const VecOf<S> w_r = in.m.spin - dot(in.m.spin, n) * n;
  const S r = in.c.radius_star;
  const S k_r = 2.25 * in.normal_stiffness * in.c.rolling_friction * in.c.rolling_friction * r * r;
  VecOf<S> spring = rotate_into_plane<S>(in.spring_before, n) - k_r * w_r * S(in.dt);
  const S limit = in.c.rolling_friction * r * lane_max(in.normal_force, S(0.0));
  const S s2 = squared_norm(spring);
  const MaskOf<S> capped = s2 > limit * limit;
  VecOf<S> total = spring;
  if (any(capped)) {
    const MaskOf<S> some = s2 > 0.0;
    const VecOf<S> at_limit =
        select(some, VecOf<S>(spring * (limit / lane_sqrt(select(some, s2, S(1.0))))), zero_vector<S>());
    spring = select(capped, at_limit, spring);
  }
  // Below the limit the dashpot adds to the spring torque.
  const S inv_sum = in.inv_inertia_1 + in.inv_inertia_2;
  const MaskOf<S> damped = !capped && inv_sum > 0.0;
  if (any(damped)) {
    const S i_r = 1.0 / select(damped, inv_sum, S(1.0));
    total = select(damped, VecOf<S>(total - law.viscous_damping_ratio * 2.0 * lane_sqrt(i_r * k_r) * w_r), total);
  }
  total = select(capped, spring, total);
  out.on_1 = total;
  out.on_2 = -total;
  out.spring = spring;
  return out;
}

}  // namespace tumble

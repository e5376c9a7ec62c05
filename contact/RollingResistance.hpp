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

struct RollingTorque {
  Eigen::Vector3d on_1 = Eigen::Vector3d::Zero();  // N m, about the centre of body 1
  Eigen::Vector3d on_2 = Eigen::Vector3d::Zero();  // N m, about the centre of body 2
  Eigen::Vector3d spring = Eigen::Vector3d::Zero();  // EPSD spring torque after the step
};

struct RollingInput {
  const ContactConstants& c;
  const ContactGeometry& g;
  const RelativeMotion& m;
  double normal_force;     // N, total; negative counts as zero
  double elastic_normal_force;  // N, the Hertz part alone
  double normal_stiffness; // S_n, N/m
  double inv_inertia_1;    // 1/I1, 1/(kg m^2); 0 for a locked or kinematic body
  double inv_inertia_2;
  double dt;               // s
  Eigen::Vector3d spring_before;  // EPSD history, N m
};

TUMBLE_INLINE RollingTorque rolling_torque(const NoRollingResistance&, const RollingInput&) { return {}; }

TUMBLE_INLINE RollingTorque rolling_torque(const ConstantDirectionalTorque& law, const RollingInput& in) {
  RollingTorque out;
  const double w = in.m.spin.norm();
  const double fn = std::max(law.elastic_normal_force ? in.elastic_normal_force : in.normal_force, 0.0);
  if (w == 0 || fn == 0) return out;
  const Eigen::Vector3d dir = in.m.spin * (1.0 / w);
  const bool arms = law.lever == CdtLever::ContactArm;
  // A wall (arm2 = 0) gets no torque; with the R* lever its reaction is not applied either.
  double m1 = in.c.rolling_friction * fn * (arms ? in.g.arm1 : in.c.radius_star);
  double m2 = in.c.rolling_friction * fn * (arms ? in.g.arm2 : (in.g.arm2 > 0 ? in.c.radius_star : 0.0));
  if (law.clamp) {
    const double dw = in.dt * (m1 * in.inv_inertia_1 + m2 * in.inv_inertia_2);
    if (dw > w) {
      const double s = w / dw;
      m1 *= s;
      m2 *= s;
    }
  }
  out.on_1 = -m1 * dir;
  out.on_2 = m2 * dir;
  return out;
}

TUMBLE_INLINE RollingTorque rolling_torque(const ElasticPlasticSpringDashpot& law, const RollingInput& in) {
  RollingTorque out;
  const Eigen::Vector3d& n = in.g.normal;
  const Eigen::Vector3d w_r = in.m.spin - in.m.spin.dot(n) * n;
  const double r = in.c.radius_star;
  const double k_r = 2.25 * in.normal_stiffness * in.c.rolling_friction * in.c.rolling_friction * r * r;
  Eigen::Vector3d spring = rotate_into_plane(in.spring_before, n) - k_r * w_r * in.dt;
  const double limit = in.c.rolling_friction * r * std::max(in.normal_force, 0.0);
  const double s2 = spring.squaredNorm();
  Eigen::Vector3d total = spring;
  if (s2 > limit * limit) {
    spring = s2 > 0 ? Eigen::Vector3d(spring * (limit / std::sqrt(s2))) : Eigen::Vector3d::Zero();
    total = spring;
  } else {
    const double inv_sum = in.inv_inertia_1 + in.inv_inertia_2;
    if (inv_sum > 0) {
      const double i_r = 1.0 / inv_sum;
      total -= law.viscous_damping_ratio * 2.0 * std::sqrt(i_r * k_r) * w_r;
    }
  }
  out.on_1 = total;
  out.on_2 = -total;
  out.spring = spring;
  return out;
}

}  // namespace tumble

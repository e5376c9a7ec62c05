#pragma once
// The contact model: a fixed pipeline of slots (STYLE.md)
//   normal (Hertz) -> damping (viscoelastic) -> cohesion -> tangential (Mindlin + Coulomb)
//   -> rolling resistance.
// A slot that is not used holds its "No..." alternative. evaluate_contact is a pure function
// of its inputs and the contact's history; the engine owns the history.
#include "contact/Cohesion.hpp"
#include "contact/ContactGeometry.hpp"
#include "contact/HertzNormal.hpp"
#include "contact/MindlinTangential.hpp"
#include "contact/RollingResistance.hpp"
#include "contact/ViscoelasticDamping.hpp"

#include <variant>

namespace tumble {

// Run-time choices inside the slots (uniform over a run: one predicted branch per contact or
// batch, not a type of their own).
struct LawOptions {
  // Clamp the total normal force at >= 0. Off by default: clamping biases restitution
  // upwards (0.3 -> 0.397 for CA beads, CONTACT.md).
  bool clamp_normal_force = false;
  // Where the tangential slot tests the Coulomb limit (MindlinTangential.hpp).
  TangentialLimit tangential_limit = TangentialLimit::TotalForce;
};

struct ContactModel {
  RollingResistanceLaw rolling = ConstantDirectionalTorque{};
  CohesionLaw cohesion = NoCohesion{};
  LawOptions options;
};

// History the engine keeps per contact while it lasts.
template <class S>
struct ContactHistoryOf {
  VecOf<S> tangential_spring = zero_vector<S>();  // xi, m
  VecOf<S> rolling_spring = zero_vector<S>();     // EPSD torque, N m
};
using ContactHistory = ContactHistoryOf<double>;

template <class S>
struct ContactForcesOf {
  VecOf<S> force_on_1;   // N (body 2 gets the opposite)
  VecOf<S> torque_on_1;  // N m about the centre of body 1
  VecOf<S> torque_on_2;  // N m about the centre of body 2
  S normal_force = 0;    // N, total along +normal
  MaskOf<S> sliding{};
};
using ContactForces = ContactForcesOf<double>;

template <class S>
struct BodyInertiaOf {
  S inv_inertia_1 = 0;  // 1/(kg m^2)
  S inv_inertia_2 = 0;  // 0 for a wall
};
using BodyInertia = BodyInertiaOf<double>;

// The pipeline with the slot laws as types: the engine's force loop picks the types once per
// step (std::visit outside the loop), so every law is inlined into the loop. S = double
// evaluates one contact, S = Lanes a batch of kLanes contacts (contact/Lanes.hpp).
template <class S, class Rolling, class Cohesion>
TUMBLE_INLINE ContactForcesOf<S> evaluate_contact_laws(const Rolling& rolling, const Cohesion& cohesion,
                                                       const LawOptions& options, const ContactConstantsOf<S>& c,
                                                       const ContactGeometryOf<S>& g, const RelativeMotionOf<S>& m,
                                                       const BodyInertiaOf<S>& inertia, double dt,
                                                       ContactHistoryOf<S>& history) {
  const VecOf<S>& n = g.normal;
  // Normal slot and damping slot.
  const HertzNormalOf<S> hertz = hertz_normal<S>(c, g.overlap);
  const S v_n = dot(m.velocity, n);  // < 0 when approaching
  const S damping_n = viscoelastic_damping_coefficient<S>(c.beta, hertz.stiffness, c.mass_star);
  S f_n = hertz.force + damping_n * v_n;
  // Cohesion slot.
  f_n += cohesion_force<S>(cohesion, c, g.overlap);
  if (options.clamp_normal_force) f_n = select(f_n < 0.0, S(0.0), f_n);
  // Tangential slot.
  const VecOf<S> v_t = m.velocity - v_n * n;
  const MindlinSpringOf<S> spring = mindlin_spring<S>(c, hertz.stiffness, damping_n);
  const MindlinTangentialOf<S> t =
      options.tangential_limit == TangentialLimit::TotalForce
          ? mindlin_tangential<S>(c, spring, f_n, n, v_t, dt, history.tangential_spring)
          : mindlin_tangential_spring_limit<S>(c, spring, f_n, n, v_t, dt, history.tangential_spring);
  history.tangential_spring = t.spring;
  // Rolling slot.
  const RollingInputOf<S> rin{c, g, m, f_n, hertz.force, hertz.stiffness, inertia.inv_inertia_1,
                              inertia.inv_inertia_2, dt, history.rolling_spring};
  const RollingTorqueOf<S> r = rolling_torque<S>(rolling, rin);
  history.rolling_spring = r.spring;

  ContactForcesOf<S> out;
  out.force_on_1 = f_n * n + t.force;
  const VecOf<S> n_x_ft = cross(n, t.force);
  // The tangential force acts at the contact point: -arm1 n from centre 1, +arm2 n from centre 2.
  out.torque_on_1 = -g.arm1 * n_x_ft + r.on_1;
  out.torque_on_2 = -g.arm2 * n_x_ft + r.on_2;
  out.normal_force = f_n;
  out.sliding = t.sliding;
  return out;
}

// The same for a model held as variants (tests, single contacts).
inline ContactForces evaluate_contact(const ContactModel& model, const ContactConstants& c,
                                      const ContactGeometry& g, const RelativeMotion& m,
                                      const BodyInertia& inertia, double dt,
                                      ContactHistory& history) {
  return std::visit(
      [&](const auto& rolling, const auto& cohesion) {
        return evaluate_contact_laws<double>(rolling, cohesion, model.options, c, g, m, inertia, dt, history);
      },
      model.rolling, model.cohesion);
}

}  // namespace tumble

#pragma once
// What a contact law sees of one contact at one instant. Bodies 1 and 2; body 1 is always a
// bead, body 2 a bead or a wall.
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

#include <cmath>

#include "contact/Lanes.hpp"


namespace tumble {

// S: double for one contact, Lanes for a batch (contact/Lanes.hpp).
template <class S>
struct ContactGeometryOf {
  VecOf<S> normal;   // unit, points from body 2 towards body 1
  S overlap = 0;     // delta_n, m, > 0 when touching
  S arm1 = 0;        // distance from the centre of body 1 to the contact point, m
  S arm2 = 0;        // same for body 2 (a bead), m; 0 for a wall
};
using ContactGeometry = ContactGeometryOf<double>;

template <class S>
struct RelativeMotionOf {
  VecOf<S> velocity;  // velocity of body 1's contact point minus body 2's, m/s
  VecOf<S> spin;      // w1 - w2, rad/s
};
using RelativeMotion = RelativeMotionOf<double>;

// Per-contact constants: effective properties (CONTACT.md) and pair-table values.
template <class S>
struct ContactConstantsOf {
  S youngs_star = 0;       // E*, Pa
  S shear_star = 0;        // G*, Pa
  S radius_star = 0;       // R*, m
  S mass_star = 0;         // m*, kg
  S inertia_star = 0;      // effective moment of inertia, I1 I2 / (I1 + I2), kg m^2
  S beta = 0;              // damping factor from restitution, 1
  S sliding_friction = 0;  // mu_s, 1
  S rolling_friction = 0;  // mu_r, 1
  // Material-pair ratios, precomputed once (with_stiffness_ratios): S_t / S_n = 4 G* / E*
  // and its square root, which turns the normal damping coefficient into the tangential one.
  S tangential_stiffness_ratio = 0;
  S sqrt_tangential_stiffness_ratio = 0;
};
using ContactConstants = ContactConstantsOf<double>;

// Fills the two ratios from E* and G*.
inline ContactConstants with_stiffness_ratios(ContactConstants c) {
  c.tangential_stiffness_ratio = 4.0 * c.shear_star / c.youngs_star;
  c.sqrt_tangential_stiffness_ratio = std::sqrt(c.tangential_stiffness_ratio);
  return c;
}

}  // namespace tumble

#pragma once
// What a contact law sees of one contact at one instant. Bodies 1 and 2; body 1 is always a
// bead, body 2 a bead or a wall.
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

#include <cmath>

// The contact laws are small functions composed into one per-contact pipeline that runs
// millions of times a second; this makes sure the compiler inlines them into the force loop.
#if defined(__GNUC__)
#define TUMBLE_INLINE inline __attribute__((always_inline))
#else
#define TUMBLE_INLINE inline
#endif

namespace tumble {

struct ContactGeometry {
  Eigen::Vector3d normal;   // unit, points from body 2 towards body 1
  double overlap = 0;       // delta_n, m, > 0 when touching
  double arm1 = 0;          // distance from the centre of body 1 to the contact point, m
  double arm2 = 0;          // same for body 2 (a bead), m; 0 for a wall
};

struct RelativeMotion {
  Eigen::Vector3d velocity;  // velocity of body 1's contact point minus body 2's, m/s
  Eigen::Vector3d spin;      // w1 - w2, rad/s
};

// Per-contact constants: effective properties (CONTACT.md) and pair-table values.
struct ContactConstants {
  double youngs_star = 0;       // E*, Pa
  double shear_star = 0;        // G*, Pa
  double radius_star = 0;       // R*, m
  double mass_star = 0;         // m*, kg
  double inertia_star = 0;      // effective moment of inertia, I1 I2 / (I1 + I2), kg m^2
  double beta = 0;              // damping factor from restitution, 1
  double sliding_friction = 0;  // mu_s, 1
  double rolling_friction = 0;  // mu_r, 1
  // Material-pair ratios, precomputed once (with_stiffness_ratios): S_t / S_n = 4 G* / E*
  // and its square root, which turns the normal damping coefficient into the tangential one.
  double tangential_stiffness_ratio = 0;
  double sqrt_tangential_stiffness_ratio = 0;
};

// Fills the two ratios from E* and G*.
inline ContactConstants with_stiffness_ratios(ContactConstants c) {
  c.tangential_stiffness_ratio = 4.0 * c.shear_star / c.youngs_star;
  c.sqrt_tangential_stiffness_ratio = std::sqrt(c.tangential_stiffness_ratio);
  return c;
}

}  // namespace tumble

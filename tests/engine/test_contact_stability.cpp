// The stability bound of the step against the stiffness of the present contacts
// (engine/ContactStability.hpp), checked against the Hertz-Mindlin stiffnesses by hand.
#include "TestWorlds.hpp"

#include <gtest/gtest.h>

using namespace tumble;
using namespace tumble::test;

namespace {
// S_n + S_t (1 + m r^2 / I) for a solid sphere of radius R, lever arm r.
double contact_share(double youngs_star, double shear_star, double radius_star, double overlap, double R, double arm) {
  const double normal = 2.0 * youngs_star * std::sqrt(radius_star * overlap);
  const double tangential = 4.0 * shear_star / youngs_star * normal;
  return normal + tangential * (1.0 + 2.5 * arm * arm / (R * R));
}
}  // namespace

TEST(ContactStability, TwoPressedBeadsMatchTheHandComputedBound) {
  const double dt = 4e-5, R = 1e-3, overlap = 2e-5;
  World w = make_world(dt, {0.3, 0.3, 0}, {0.3, 0.3, 0}, {}, Eigen::Vector3d::Zero());
  w.add_bead(bead(7, R, {0, 0, 0}));
  w.add_bead(bead(8, R, {2 * R - overlap, 0, 0}));
  w.detect();
  const ContactStability s = w.contact_stability();
  const Material m = ca();
  const double youngs_star = m.youngs_modulus_pa / (2 * (1 - m.poisson_ratio * m.poisson_ratio));
  const double shear_star = m.shear_modulus_pa / (2 * (2 - m.poisson_ratio));
  const double mass = 1280 * 4.0 / 3.0 * M_PI * R * R * R;
  const double S = contact_share(youngs_star, shear_star, R / 2, overlap, R, R - overlap / 2);
  const double omega = std::sqrt(2 * S / mass);
  EXPECT_NEAR(s.bound, dt * omega / 2, 1e-9 * s.bound);
  EXPECT_NEAR(s.step_limit_s, 2 / omega, 1e-9 * s.step_limit_s);
  EXPECT_TRUE(s.bead_id == 7 || s.bead_id == 8);
  // About 0.42 for one contact at the paper's step, 2 mm CA beads pressed by 1 % of a
  // diameter; a bead with five such contacts is at the limit (sqrt(5) * 0.42 = 0.94).
  EXPECT_GT(s.bound, 0.3);
  EXPECT_LT(s.bound, 0.6);
}

TEST(ContactStability, ABeadOnAWallAddsTheWallContactAndNothingTouchingGivesZero) {
  const double dt = 4e-5, R = 1e-3, overlap = 1e-5;
  World w = make_world(dt, {0.3, 0.3, 0}, {0.3, 0.3, 0}, {}, Eigen::Vector3d::Zero());
  WallBody plane;
  plane.name = "plane";
  plane.material = 1;
  w.add_wall(plane, plane_mesh(0.01));
  w.add_bead(bead(1, R, {0, R - overlap, 0}));
  w.add_bead(bead(2, R, {0.005, R + 1e-4, 0}));  // 0.1 mm above the plane: no contact
  w.detect();
  w.update_contacts_and_forces();  // the wall candidates need their triangles
  const ContactStability s = w.contact_stability();
  const Material b = ca(), st = steel();
  const double youngs_star = 1 / ((1 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus_pa +
                                  (1 - st.poisson_ratio * st.poisson_ratio) / st.youngs_modulus_pa);
  const double shear_steel = st.youngs_modulus_pa / (2 * (1 + st.poisson_ratio));
  const double shear_star = 1 / ((2 - b.poisson_ratio) / b.shear_modulus_pa + (2 - st.poisson_ratio) / shear_steel);
  const double mass = 1280 * 4.0 / 3.0 * M_PI * R * R * R;
  const double omega = std::sqrt(2 * contact_share(youngs_star, shear_star, R, overlap, R, R - overlap) / mass);
  EXPECT_EQ(s.bead_id, 1);
  EXPECT_NEAR(s.bound, dt * omega / 2, 1e-3 * s.bound);

  World apart = make_world(dt, {0.3, 0.3, 0}, {0.3, 0.3, 0}, {}, Eigen::Vector3d::Zero());
  apart.add_bead(bead(1, R, {0, 0, 0}));
  apart.add_bead(bead(2, R, {2 * R + 1e-4, 0, 0}));
  apart.detect();
  EXPECT_EQ(apart.contact_stability().bound, 0.0);
  EXPECT_EQ(apart.contact_stability().bead_id, -1);
}

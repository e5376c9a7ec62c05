// A bead on an inclined steel plane: stick and slip, rolling without slipping, rolling
// resistance. The plane is y = 0; the incline is made by tilting gravity by theta about z,
// so "down the slope" is -x.
#include "TestWorlds.hpp"

#include <gtest/gtest.h>

#include <cstdio>

using namespace tumble;
using namespace tumble::test;

namespace {

const double kG = 9.81, kR = 1e-3, kMu = 0.3;

struct Trial {
  double displacement;  // m, along -x (down the slope), after settle + t
  double acceleration;  // m/s^2, fitted from the velocity change over the measuring time
  double slip_speed;    // m/s, speed of the bead's contact point at the end
};

Trial incline(double theta_deg, double mu_r, bool lock_spin, ContactModel model = {}, double t = 0.1) {
  const double th = theta_deg * M_PI / 180;
  World w = make_world(5e-6, {kMu, 0.5, mu_r}, {kMu, 0.5, mu_r}, model, {-kG * std::sin(th), -kG * std::cos(th), 0});
  w.add_wall({"plane", 1, false, WallShape::TriangleMesh}, plane_mesh(0.5));
  BeadSpec b = bead(0, kR, {0, kR, 0});
  b.spin_locked = lock_spin;
  w.add_bead(b);
  // Let the normal contact settle for 5 ms, then measure.
  for (int s = 0; s < 1000; ++s) w.step();
  const double x0 = w.beads().x[0].x(), v0 = w.beads().v[0].x();
  const int steps = static_cast<int>(t / w.settings().time_step_s);
  for (int s = 0; s < steps; ++s) EXPECT_FALSE(w.step());
  const auto& bs = w.beads();
  const Eigen::Vector3d contact_velocity = bs.v[0] + bs.w[0].cross(Eigen::Vector3d(0, -kR, 0));
  const Trial out{x0 - bs.x[0].x(), -(bs.v[0].x() - v0) / t, contact_velocity.norm()};
  std::printf("measured: incline %.3f deg, mu_r %.3f, spin %s: displacement %.3g m, acceleration %.5g m/s^2, slip %.3g m/s\n",
              theta_deg, mu_r, lock_spin ? "locked" : "free", out.displacement, out.acceleration, out.slip_speed);
  return out;
}

ContactModel no_rolling() {
  ContactModel m;
  m.rolling = NoRollingResistance{};
  return m;
}

}  // namespace

TEST(Incline, LockedSpinSticksBelowFrictionAngle) {
  const double angle = std::atan(kMu) * 180 / M_PI;  // 16.7 degrees
  const Trial r = incline(angle - 1.0, 0, true, no_rolling());
  EXPECT_LT(std::abs(r.displacement), 1e-6);
  EXPECT_LT(std::abs(r.acceleration), 1e-3);
}

TEST(Incline, LockedSpinSlidesAboveFrictionAngle) {
  const double angle = std::atan(kMu) * 180 / M_PI + 1.0, th = angle * M_PI / 180;
  const Trial r = incline(angle, 0, true, no_rolling());
  EXPECT_NEAR(r.acceleration, kG * (std::sin(th) - kMu * std::cos(th)), 0.02 * kG * std::sin(th));
}

TEST(Incline, FreeBeadRollsWithoutSlippingBelowSevenHalvesMu) {
  // tan(theta) < 7 mu / 2 = 1.05: rolling, a = 5/7 g sin(theta), contact point at rest.
  for (double angle : {10.0, 30.0, 45.0}) {
    const double th = angle * M_PI / 180;
    const Trial r = incline(angle, 0, false, no_rolling());
    EXPECT_NEAR(r.acceleration, 5.0 / 7.0 * kG * std::sin(th), 0.01 * kG * std::sin(th)) << angle;
    EXPECT_LT(r.slip_speed, 1e-3 * 5.0 / 7.0 * kG * std::sin(th)) << angle;
  }
}

TEST(Incline, FreeBeadSlipsAboveSevenHalvesMu) {
  const double angle = 50.0, th = angle * M_PI / 180;  // tan 50 = 1.19 > 1.05
  const Trial r = incline(angle, 0, false, no_rolling());
  EXPECT_NEAR(r.acceleration, kG * (std::sin(th) - kMu * std::cos(th)), 0.02 * kG * std::sin(th));
  EXPECT_GT(r.slip_speed, 0.01);
}

TEST(Incline, ConstantDirectionalTorqueHoldsBeadBelowRollingFriction) {
  const double mu_r = 0.05;
  const double below = std::atan(0.8 * mu_r) * 180 / M_PI;
  const Trial r = incline(below, mu_r, false);
  EXPECT_LT(std::abs(r.displacement), 1e-5);
  const double above = std::atan(1.5 * mu_r) * 180 / M_PI, th = above * M_PI / 180;
  const Trial s = incline(above, mu_r, false);
  // Rolling against a torque mu_r m g cos(theta) R: a = 5/7 g (sin theta - mu_r cos theta).
  EXPECT_NEAR(s.acceleration, 5.0 / 7.0 * kG * (std::sin(th) - mu_r * std::cos(th)),
              0.03 * 5.0 / 7.0 * kG * (std::sin(th) - mu_r * std::cos(th)));
}

TEST(RollingResistance, BeadRollingOnFlatPlaneDeceleratesAsTheLawSays) {
  // Constant directional torque mu_r F_n R: a = -5/7 mu_r g.
  const double mu_r = 0.05, v0 = 0.2;
  World w = make_world(2e-6, {kMu, 0.5, mu_r}, {kMu, 0.5, mu_r}, {}, {0, -kG, 0});
  w.add_wall({"plane", 1, false, WallShape::TriangleMesh}, plane_mesh(0.5));
  BeadSpec b = bead(0, kR, {0, kR, 0}, {v0, 0, 0});
  b.spin = {0, 0, -v0 / kR};  // rolling: v = -w_z R
  w.add_bead(b);
  for (int s = 0; s < 2500; ++s) w.step();
  const double va = w.beads().v[0].x();
  const double t = 0.05;
  for (int s = 0; s < static_cast<int>(t / 2e-6); ++s) w.step();
  const double decel = (va - w.beads().v[0].x()) / t;
  std::printf("measured: rolling deceleration %.5g m/s^2, law 5/7 mu_r g = %.5g\n", decel, 5.0 / 7.0 * mu_r * kG);
  EXPECT_NEAR(decel, 5.0 / 7.0 * mu_r * kG, 0.03 * 5.0 / 7.0 * mu_r * kG);
}

TEST(RollingResistance, ElasticPlasticSpringDashpotHoldsBeadBelowRollingFriction) {
  ContactModel model;
  model.rolling = ElasticPlasticSpringDashpot{};
  const double mu_r = 0.05;
  const Trial r = incline(std::atan(0.5 * mu_r) * 180 / M_PI, mu_r, false, model);
  EXPECT_LT(std::abs(r.displacement), 1e-5);
}

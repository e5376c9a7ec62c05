// The constant-directional-torque law and its LIGGGHTS variant (bench/peers/README.md,
// difference 4): the torque on each body against its lever and normal force, by hand.
#include "contact/ContactModel.hpp"
#include "contact/HertzNormal.hpp"

#include <gtest/gtest.h>

using namespace tumble;

namespace {

struct Case {
  ContactConstants c;
  ContactGeometry g;
  RelativeMotion m;
};

// Two CA beads of radii 1 and 1.5 mm overlapping by 10 um, approaching at 0.05 m/s (so the
// damping part of F_n is not zero), spinning relative to each other about z.
Case bead_pair() {
  Case k;
  k.c.youngs_star = 1.7e6;
  k.c.shear_star = 0.6e6;
  k.c.radius_star = 1e-3 * 1.5e-3 / 2.5e-3;
  k.c.mass_star = 2e-6;
  k.c.beta = -0.35;
  k.c.sliding_friction = 0.3;
  k.c.rolling_friction = 0.01;
  k.c = with_stiffness_ratios(k.c);
  k.g.normal = Eigen::Vector3d::UnitY();
  k.g.overlap = 1e-5;
  k.g.arm1 = 1e-3 - 0.5e-5;
  k.g.arm2 = 1.5e-3 - 0.5e-5;
  k.m.velocity = Eigen::Vector3d(0, -0.05, 0);
  k.m.spin = Eigen::Vector3d(0, 0, 3.0);
  return k;
}

RollingTorque torque_of(const ConstantDirectionalTorque& law, const Case& k, double* fn_total = nullptr,
                        double* fn_elastic = nullptr) {
  ContactModel model;
  model.rolling = law;
  ContactHistory h;
  const BodyInertia inertia{1.0, 1.0};  // large enough that the clamp never acts here
  const ContactForces f = evaluate_contact(model, k.c, k.g, k.m, inertia, 1e-6, h);
  const HertzNormal hz = hertz_normal(k.c, k.g.overlap);
  if (fn_total) *fn_total = f.normal_force;
  if (fn_elastic) *fn_elastic = hz.force;
  RollingInput in{k.c, k.g, k.m, f.normal_force, hz.force, hz.stiffness, 1.0, 1.0, 1e-6, Eigen::Vector3d::Zero()};
  return rolling_torque(law, in);
}

}  // namespace

TEST(CdtVariants, ContactArmAndTotalNormalForceByDefault) {
  const Case k = bead_pair();
  double fn = 0, fe = 0;
  const RollingTorque t = torque_of(ConstantDirectionalTorque{}, k, &fn, &fe);
  ASSERT_GT(fn, fe);  // approaching: the damping part adds to the elastic one
  EXPECT_NEAR(t.on_1.z(), -0.01 * fn * k.g.arm1, 1e-15);
  EXPECT_NEAR(t.on_2.z(), 0.01 * fn * k.g.arm2, 1e-15);
  EXPECT_EQ(t.on_1.x(), 0.0);
}

TEST(CdtVariants, LiggghtsVariantUsesEffectiveRadiusAndElasticForceOnBoth) {
  const Case k = bead_pair();
  ConstantDirectionalTorque law;
  law.lever = CdtLever::EffectiveRadius;
  law.elastic_normal_force = true;
  law.clamp = false;
  double fn = 0, fe = 0;
  const RollingTorque t = torque_of(law, k, &fn, &fe);
  EXPECT_NEAR(t.on_1.z(), -0.01 * fe * k.c.radius_star, 1e-15);
  EXPECT_NEAR(t.on_2.z(), 0.01 * fe * k.c.radius_star, 1e-15);
  // For these two beads the variant's torque on bead 1 is R* F_el / (R_1 F_n) of the default:
  // about 0.6 of the lever, and less force.
  const RollingTorque d = torque_of(ConstantDirectionalTorque{}, k);
  EXPECT_NEAR(t.on_1.z() / d.on_1.z(), (k.c.radius_star * fe) / (k.g.arm1 * fn), 1e-12);
  EXPECT_LT(std::abs(t.on_1.z()), 0.7 * std::abs(d.on_1.z()));
}

TEST(CdtVariants, AgainstAWallTheEffectiveRadiusIsTheBeadsAndTheWallGetsNothing) {
  Case k = bead_pair();
  k.c.radius_star = 1e-3;  // a wall: R* = R_1
  k.g.arm2 = 0;
  ConstantDirectionalTorque law;
  law.lever = CdtLever::EffectiveRadius;
  double fn = 0;
  const RollingTorque t = torque_of(law, k, &fn);
  EXPECT_NEAR(t.on_1.z(), -0.01 * fn * 1e-3, 1e-15);
  EXPECT_EQ(t.on_2.z(), 0.0);
}

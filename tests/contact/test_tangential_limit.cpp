// The tangential slot's two Coulomb rules (contact.tangential_limit): CONTACT.md's, which caps
// spring + dashpot at mu_s F_n, and LIGGGHTS 3.8's `tangential history`, which tests the spring
// force alone, drops the dashpot while sliding and projects the advanced spring without keeping
// its length (bench/peers/README.md). By hand, on one contact.
#include "contact/ContactModel.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace tumble;

namespace {

ContactConstants constants() {
  ContactConstants c;
  c.youngs_star = 1.7e6;
  c.shear_star = 0.6e6;
  c.sliding_friction = 0.3;
  return with_stiffness_ratios(c);
}

const MindlinSpringOf<double> kSpring{100.0, -0.02};  // S_t N/m, dashpot N s/m
const Eigen::Vector3d kNormal = Eigen::Vector3d::UnitY();
constexpr double kDt = 1e-5;

}  // namespace

TEST(TangentialLimit, SlidingLiggghtsDropsTheDashpotAndKeepsTheSpringAtTheLimit) {
  // Spring well past the limit (F_n 0.01 N: limit 3 mN), sliding along x, dashpot across z.
  const Eigen::Vector3d before(-1e-4, 0, 0), v_t(0, 0, 0.1);
  const double f_n = 0.01, limit = 0.3 * f_n;
  const MindlinTangential l = mindlin_tangential_spring_limit<double>(constants(), kSpring, f_n, kNormal, v_t, kDt, before);
  ASSERT_TRUE(l.sliding);
  EXPECT_NEAR(l.force.norm(), limit, 1e-15);
  const Eigen::Vector3d spring_force = -kSpring.stiffness * (before + v_t * kDt);
  EXPECT_NEAR((l.force - spring_force * (limit / spring_force.norm())).norm(), 0, 1e-16);  // along the spring, no dashpot
  EXPECT_NEAR((l.spring + l.force / kSpring.stiffness).norm(), 0, 1e-18);
  // CONTACT.md's rule caps spring + dashpot: the same size, turned towards the dashpot.
  const MindlinTangential d = mindlin_tangential<double>(constants(), kSpring, f_n, kNormal, v_t, kDt, before);
  ASSERT_TRUE(d.sliding);
  EXPECT_NEAR(d.force.norm(), limit, 1e-15);
  EXPECT_LT(d.force.z(), -5e-4);  // the dashpot's share (-2 mN along z before the cap)
  EXPECT_GT(l.force.z(), -5e-5);  // only the spring's own tilt (-30 uN)
}

TEST(TangentialLimit, LiggghtsStickingAddsTheDashpotUncapped) {
  // Spring force 2 mN (below the 3 mN limit), dashpot 4 mN across it: CONTACT.md slides at
  // 3 mN, LIGGGHTS sticks at 4.5 mN.
  const Eigen::Vector3d before(-2e-5, 0, 0), v_t(0, 0, 0.2);
  const double f_n = 0.01, limit = 0.3 * f_n;
  const MindlinTangential l = mindlin_tangential_spring_limit<double>(constants(), kSpring, f_n, kNormal, v_t, kDt, before);
  EXPECT_FALSE(l.sliding);
  const Eigen::Vector3d xi = before + v_t * kDt;
  EXPECT_NEAR((l.force - (-kSpring.stiffness * xi + kSpring.damping * v_t)).norm(), 0, 1e-18);
  EXPECT_GT(l.force.norm(), limit);  // 2.0 mN spring and 4 mN dashpot: 4.5 mN
  const MindlinTangential d = mindlin_tangential<double>(constants(), kSpring, f_n, kNormal, v_t, kDt, before);
  EXPECT_TRUE(d.sliding);
  EXPECT_NEAR(d.force.norm(), limit, 1e-15);
}

TEST(TangentialLimit, LiggghtsProjectsTheSpringWithoutKeepingItsLength) {
  // A spring tilted out of the tangent plane by 30 degrees (the normal turned), no motion.
  const Eigen::Vector3d before(1e-6 * std::cos(M_PI / 6), 1e-6 * std::sin(M_PI / 6), 0), v_t = Eigen::Vector3d::Zero();
  const MindlinTangential l = mindlin_tangential_spring_limit<double>(constants(), kSpring, 1.0, kNormal, v_t, kDt, before);
  const MindlinTangential d = mindlin_tangential<double>(constants(), kSpring, 1.0, kNormal, v_t, kDt, before);
  EXPECT_NEAR(l.spring.norm(), 1e-6 * std::cos(M_PI / 6), 1e-21);
  EXPECT_NEAR(d.spring.norm(), 1e-6, 1e-21);
  EXPECT_NEAR(l.spring.y(), 0, 1e-21);
  EXPECT_NEAR(d.spring.y(), 0, 1e-21);
}

TEST(TangentialLimit, LiggghtsTakesTheSizeOfANegativeNormalForce) {
  // The unclamped dashpot can pull (F_n < 0) at the end of a contact: LIGGGHTS's limit is
  // mu_s |F_n|, CONTACT.md's allows no friction then.
  const Eigen::Vector3d before(-1e-4, 0, 0), v_t = Eigen::Vector3d::Zero();
  const MindlinTangential l = mindlin_tangential_spring_limit<double>(constants(), kSpring, -0.01, kNormal, v_t, kDt, before);
  const MindlinTangential d = mindlin_tangential<double>(constants(), kSpring, -0.01, kNormal, v_t, kDt, before);
  EXPECT_NEAR(l.force.norm(), 0.003, 1e-15);
  EXPECT_EQ(d.force.norm(), 0.0);
}

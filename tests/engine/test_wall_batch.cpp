// The force stage runs a block's bead-wall contacts through the laws kLanes at a time
// (engine/WallBatch.hpp). Each contact must get the bits it gets on its own from the scalar
// laws: its force and torque on the bead, and its history written back into its own slot, for
// every rolling and cohesion law, both Coulomb limits, full and partial batches, and batches
// whose lanes hold different material pairs; a partial batch must not write past its contacts.
#include "TestWorlds.hpp"
#include "contact/EffectiveProperties.hpp"
#include "engine/WallBatch.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace tumble;
using namespace tumble::test;

namespace {

void expect_same(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const char* what, int k) {
  for (int d = 0; d < 3; ++d) EXPECT_EQ(a[d], b[d]) << what << ", contact " << k << ", component " << d;
}

ContactConstants wall_constants(const Material& bead, const Material& wall, double mu_s, double mu_r) {
  ContactConstants c;
  c.youngs_star = effective_youngs(bead, wall);
  c.shear_star = effective_shear(bead, wall);
  c.beta = damping_beta(0.3);
  c.sliding_friction = mu_s;
  c.rolling_friction = mu_r;
  return with_stiffness_ratios(c);
}

Eigen::Vector3d random_vector(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-1, 1);
  return scale * Eigen::Vector3d(u(rng), u(rng), u(rng));
}

// Random wall contacts of 1 and 1.5 mm beads on glass and steel: overlaps up to 2 % of the
// radius, speeds up to 0.5 m/s, spins up to 50 rad/s, springs from none to far past Coulomb.
struct Contact {
  const ContactConstants* constants;
  double radius_star, mass_star, inv_inertia;
  ContactGeometry geometry;
  RelativeMotion motion;
  ContactHistory history;
};

std::vector<Contact> random_contacts(int count, const ContactConstants* constants, int kinds, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Contact> c(count);
  for (int k = 0; k < count; ++k) {
    Contact& w = c[k];
    const double r = u(rng) < 0.5 ? 1e-3 : 1.5e-3;
    w.constants = &constants[k % kinds];
    w.radius_star = r;
    w.mass_star = 1280 * 4.0 / 3.0 * M_PI * r * r * r;
    w.inv_inertia = 1.0 / (0.4 * w.mass_star * r * r);
    w.geometry.normal = random_vector(rng, 1).normalized();
    w.geometry.overlap = 0.02 * r * u(rng);
    w.geometry.arm1 = r - w.geometry.overlap;
    w.geometry.arm2 = 0;
    // (every third contact slow and without a spring: one that sticks)
    w.motion.velocity = random_vector(rng, k % 3 == 0 ? 1e-5 : 0.5);
    w.motion.spin = random_vector(rng, k % 3 == 0 ? 1e-3 : 50);
    w.history.tangential_spring = random_vector(rng, k % 3 == 0 ? 0.0 : 1e-5 * (k % 3));
    w.history.rolling_spring = random_vector(rng, k % 2 == 0 ? 0.0 : 1e-7);
  }
  return c;
}

template <class Rolling, class Cohesion>
void check_batches(const Rolling& rolling, const Cohesion& cohesion, const LawOptions& options) {
  const ContactConstants constants[] = {wall_constants(ca(), ca(), 0.2, 0.01), wall_constants(ca(), steel(), 0.3, 0.02)};
  const double dt = 4.77e-5;
  for (const int kinds : {1, 2}) {
    for (int count = 1; count <= 3 * kLanes + 1; ++count) {
      SCOPED_TRACE(std::to_string(count) + " contacts, " + std::to_string(kinds) + " material pairs");
      std::vector<Contact> batched = random_contacts(count, constants, kinds, 7u + count);
      std::vector<Contact> single = batched;
      WallLawQueue queue;
      queue.clear(count);
      for (Contact& w : batched)
        queue.push(w.constants, w.radius_star, w.mass_star, w.inv_inertia, w.geometry, w.motion, &w.history);
      ASSERT_EQ(queue.size(), count);
      // Room past the last contact, which a partial batch must leave as it was.
      const Eigen::Vector3d untouched(7, 8, 9);
      std::vector<Eigen::Vector3d> force(count + kLanes, untouched), torque(count + kLanes, untouched);
      for (int k = 0; k < count; k += kLanes)
        evaluate_wall_batch(rolling, cohesion, options, dt, queue, k, std::min(kLanes, count - k), force.data() + k,
                            torque.data() + k);
      int sliding = 0;
      for (int k = 0; k < count; ++k) {
        Contact& w = single[k];
        ContactConstants c = *w.constants;
        c.radius_star = w.radius_star;
        c.mass_star = w.mass_star;
        const ContactForces f = evaluate_contact_laws<double>(rolling, cohesion, options, c, w.geometry, w.motion,
                                                              {w.inv_inertia, 0.0}, dt, w.history);
        sliding += f.sliding;
        expect_same(force[k], f.force_on_1, "force", k);
        expect_same(torque[k], f.torque_on_1, "torque", k);
        expect_same(batched[k].history.tangential_spring, w.history.tangential_spring, "tangential spring", k);
        expect_same(batched[k].history.rolling_spring, w.history.rolling_spring, "rolling spring", k);
      }
      for (int k = count; k < count + kLanes; ++k) {
        expect_same(force[k], untouched, "force past the batch", k);
        expect_same(torque[k], untouched, "torque past the batch", k);
      }
      if (count > 6) {
        EXPECT_GT(sliding, 0) << "the springs past Coulomb must slide";
        EXPECT_LT(sliding, count) << "the contacts without a spring must stick";
      }
    }
  }
}

}  // namespace

TEST(WallBatch, EveryContactGetsTheBitsOfTheScalarLawsCdt) {
  check_batches(ConstantDirectionalTorque{}, NoCohesion{}, LawOptions{});
}

TEST(WallBatch, EveryContactGetsTheBitsOfTheScalarLawsEpsd) {
  check_batches(ElasticPlasticSpringDashpot{}, NoCohesion{}, LawOptions{});
}

TEST(WallBatch, EveryContactGetsTheBitsOfTheScalarLawsWithoutRollingResistance) {
  check_batches(NoRollingResistance{}, NoCohesion{}, LawOptions{});
}

TEST(WallBatch, CohesionSpringLimitAndClampedNormalForceKeepTheBits) {
  LawOptions options;
  options.clamp_normal_force = true;
  options.tangential_limit = TangentialLimit::SpringForce;
  check_batches(ConstantDirectionalTorque{}, SimplifiedJkrCohesion{2e4}, options);
  check_batches(ElasticPlasticSpringDashpot{}, SimplifiedJkrCohesion{2e4}, LawOptions{});
}

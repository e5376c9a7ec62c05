// Frictionless elastic beads in a closed box keep their energy.
#include "TestWorlds.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

using namespace tumble;
using namespace tumble::test;

TEST(EnergyConservation, FrictionlessElasticBeadsInClosedBoxOver1e5Steps) {
  const double a = 0.006;
  ContactModel model;
  model.rolling = NoRollingResistance{};
  World w = make_world(2e-5, {0.0, 1.0, 0.0}, {0.0, 1.0, 0.0}, model, Eigen::Vector3d::Zero());
  w.add_wall({"box", 1, false, WallShape::TriangleMesh}, box_mesh(a));
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  int id = 0;
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j)
      for (int k = -1; k <= 1; ++k)
        w.add_bead(bead(id++, 1e-3, {i * 3.5e-3, j * 3.5e-3, k * 3.5e-3}, {0.3 * u(rng), 0.3 * u(rng), 0.3 * u(rng)}));
  const double e0 = w.diagnostics().kinetic_energy_j;
  std::int64_t contacts_seen = 0;
  for (int s = 0; s < 100000; ++s) {
    ASSERT_FALSE(w.step()) << "step " << s;
    if (s % 100 == 0) {
      const auto d = w.diagnostics();
      contacts_seen += d.bead_contacts + d.wall_contacts;
    }
  }
  // Compare at an instant with no contact, so no energy sits in the springs.
  int extra = 0;
  while (extra < 20000 && (w.diagnostics().bead_contacts + w.diagnostics().wall_contacts) > 0) {
    ASSERT_FALSE(w.step());
    ++extra;
  }
  ASSERT_LT(extra, 20000);
  const double e1 = w.diagnostics().kinetic_energy_j;
  EXPECT_GT(contacts_seen, 50);  // the beads did collide, with each other and the walls
  std::printf("measured: energy after 1e5 steps over initial: %.6f\n", e1 / e0);
  EXPECT_NEAR(e1 / e0, 1.0, 0.005);
}

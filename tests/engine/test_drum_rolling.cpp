// A single bead inside a drum turning at 3 rpm (mu = 0.3) settles into steady rolling with
// no sliding at its contact: the contact point moves with the wall.
#include "TestWorlds.hpp"

#include <gtest/gtest.h>

#include <cstdio>

using namespace tumble;
using namespace tumble::test;

TEST(DrumRolling, SingleBeadRollsWithoutSlidingAtThreeRpm) {
  const double R = 0.05, r = 1e-3;
  World w = make_world(2e-5, {0.3, 0.3, 0.01}, {0.3, 0.3, 0.01}, {}, {0, -9.81, 0});
  w.add_wall({"shell", 1, true, WallShape::TriangleMesh}, cylinder_mesh(R, 0.02, 128));
  w.add_bead(bead(0, r, {0, -R + r, 0}));
  DrumMotion m;
  m.speed_rpm = 3;
  w.set_drum_motion(m);
  for (int s = 0; s < 100000; ++s) ASSERT_FALSE(w.step());  // 2 s
  const auto& b = w.beads();
  const Eigen::Vector3d x = b.x[0];
  // The facet under the bead (the shell is a 128-gon turned by the drum angle), its outward
  // normal and the true contact point, at the bead's arm r - overlap from its centre.
  const int facets = 128;
  const double step = 2 * M_PI / facets;
  const double local = std::atan2(x.y(), x.x()) - w.drum_angle();
  const double facet_mid = (std::floor(local / step) + 0.5) * step + w.drum_angle();
  const Eigen::Vector3d out_n(std::cos(facet_mid), std::sin(facet_mid), 0);
  const double plane = R * std::cos(M_PI / facets);
  const double arm = plane - x.dot(out_n);            // centre to the facet plane
  ASSERT_LT(arm, r);                                    // touching
  const Eigen::Vector3d p = x + arm * out_n;
  const Eigen::Vector3d bead_point_velocity = b.v[0] + b.w[0].cross(p - x);
  const Eigen::Vector3d wall_velocity = Eigen::Vector3d(0, 0, w.drum_omega()).cross(p);
  ASSERT_GT(wall_velocity.norm(), 0.015);
  std::printf("measured: contact-point slip %.3g m/s at wall speed %.4g m/s (%.3f %%)\n",
              (bead_point_velocity - wall_velocity).norm(), wall_velocity.norm(),
              100 * (bead_point_velocity - wall_velocity).norm() / wall_velocity.norm());
  EXPECT_LT((bead_point_velocity - wall_velocity).norm(), 0.01 * wall_velocity.norm());
  EXPECT_EQ(w.diagnostics().wall_contacts, 1);
}

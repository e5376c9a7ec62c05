// A single bead inside a drum turning at 3 rpm (mu = 0.3) settles into steady rolling with
// no sliding at its contact: the contact point moves with the wall.
#include "TestWorlds.hpp"

#include <gtest/gtest.h>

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
  const Eigen::Vector3d n = -x.normalized();          // from the wall towards the bead
  const Eigen::Vector3d p = x - (r - 0.0) * n;        // contact point (to within the overlap)
  const Eigen::Vector3d bead_point_velocity = b.v[0] + b.w[0].cross(p - x);
  const Eigen::Vector3d wall_velocity = Eigen::Vector3d(0, 0, w.drum_omega()).cross(p);
  ASSERT_GT(wall_velocity.norm(), 0.015);
  EXPECT_LT((bead_point_velocity - wall_velocity).norm(), 0.01 * wall_velocity.norm());
  EXPECT_EQ(w.diagnostics().wall_contacts, 1);
}

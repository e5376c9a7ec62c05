// Contacts with triangle meshes: one contact per face, edge or vertex region.
#include "TestWorlds.hpp"

#include <gtest/gtest.h>

using namespace tumble;
using namespace tumble::test;

namespace {

Eigen::Vector3d resting_force(const TriangleMesh& mesh, const Eigen::Vector3d& centre, int* contacts = nullptr) {
  World w = make_world(1e-5, {0.3, 0.5, 0.0}, {0.3, 0.5, 0.0}, {}, Eigen::Vector3d::Zero());
  w.add_wall({"mesh", 1, false, WallShape::TriangleMesh}, mesh);
  w.add_bead(bead(0, 1e-3, centre));
  w.detect();
  w.update_contacts_and_forces();
  w.accumulate_forces();
  if (contacts) *contacts = static_cast<int>(w.diagnostics().wall_contacts);
  return w.beads().force[0];
}

TriangleMesh big_triangle() {
  TriangleMesh m;
  m.vertices = {{-1, 0, -1}, {-1, 0, 1}, {1, 0, 0}};
  m.triangles = {{0, 1, 2}};
  return m;
}

}  // namespace

TEST(MeshContacts, BeadOnSharedEdgeFeelsSameForceAsOnOneTriangle) {
  // plane_mesh's diagonal runs from (-h, 0, -h) to (h, 0, h): put the bead on it.
  const Eigen::Vector3d c(0.0021, 0.99e-3, 0.0021);
  const Eigen::Vector3d on_edge = resting_force(plane_mesh(0.01), c);
  const Eigen::Vector3d on_face = resting_force(big_triangle(), c);
  ASSERT_GT(on_face.y(), 0);
  EXPECT_LT((on_edge - on_face).norm(), 1e-9 * on_face.norm());
}

TEST(MeshContacts, BeadOnSharedVertexOfFanGetsOneContact) {
  TriangleMesh fan;
  const int n = 128;
  fan.vertices.emplace_back(0, 0, 0);
  for (int k = 0; k < n; ++k) fan.vertices.emplace_back(0.01 * std::cos(2 * M_PI * k / n), 0, 0.01 * std::sin(2 * M_PI * k / n));
  for (int k = 0; k < n; ++k) fan.triangles.push_back({0, 1 + (k + 1) % n, 1 + k});
  int contacts = 0;
  const Eigen::Vector3d f = resting_force(fan, {0, 0.99e-3, 0}, &contacts);
  const Eigen::Vector3d g = resting_force(big_triangle(), {0, 0.99e-3, 0});
  EXPECT_EQ(contacts, 1);
  EXPECT_LT((f - g).norm(), 1e-9 * g.norm());
}

TEST(MeshContacts, BeadInBoxCornerGetsThreeContacts) {
  const double a = 0.01;
  World w = make_world(1e-5, {0.3, 0.5, 0.0}, {0.3, 0.5, 0.0}, {}, Eigen::Vector3d::Zero());
  w.add_wall({"box", 1, false, WallShape::TriangleMesh}, box_mesh(a));
  w.add_bead(bead(0, 1e-3, {a - 0.99e-3, a - 0.99e-3, a - 0.99e-3}));
  w.detect();
  w.update_contacts_and_forces();
  w.accumulate_forces();
  int slots = 0;
  for (const auto& s : w.wall_candidates().slots[0]) slots += s.active;
  EXPECT_EQ(slots, 3);
  EXPECT_EQ(w.wall_candidates().touching[0], 3);  // the count of its active slots
  const Eigen::Vector3d f = w.beads().force[0];
  EXPECT_LT(f.x(), 0);
  EXPECT_NEAR(f.x(), f.y(), 1e-12);
  EXPECT_NEAR(f.y(), f.z(), 1e-12);
}

TEST(MeshContacts, ConvexHullBaffleIsExactAtMillimetreScale) {
  // A 2 mm thick plate x in [-1, 1] mm, as a convex hull through Bullet's GJK, margin 0.
  TriangleMesh plate;
  for (int k = 0; k < 8; ++k) plate.vertices.emplace_back(k & 1 ? 1e-3 : -1e-3, k & 2 ? 0.02 : -0.02, k & 4 ? 0.02 : -0.02);
  plate.triangles = box_mesh(1).triangles;
  for (double overlap : {1e-5, 5e-5, 2e-4}) {
    World w = make_world(1e-5, {0.3, 0.5, 0.0}, {0.3, 0.5, 0.0}, {}, Eigen::Vector3d::Zero());
    w.add_wall({"baffle", 1, false, WallShape::ConvexHull}, plate);
    w.add_bead(bead(0, 1e-3, {1e-3 + 1e-3 - overlap, 0.001, 0.0}));
    w.detect();
    w.update_contacts_and_forces();
    w.accumulate_forces();
    // Hertz against steel: F = 4/3 E* sqrt(R) delta^1.5
    const double estar = 1.0 / ((1 - 0.16) / 2.8e6 + (1 - 0.09) / 182e9);
    const double expected = 4.0 / 3.0 * estar * std::sqrt(1e-3) * std::pow(overlap, 1.5);
    EXPECT_NEAR(w.beads().force[0].x(), expected, 1e-4 * expected) << overlap;
    EXPECT_NEAR(w.beads().force[0].y(), 0, 1e-6 * expected);
  }
}

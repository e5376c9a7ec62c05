// Reordering the beads in memory (World::reorder_beads, done by the engine by grid cell every
// reorder_every_rebuilds list builds) changes nothing but the order of sums: every contact
// and its history follow their beads, with the spring negated when the two beads swap roles.
#include "TestWorlds.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <random>

using namespace tumble;
using namespace tumble::test;

namespace {

World make_bed() {
  World w = make_world(2e-5, {0.3, 0.5, 0.01}, {0.3, 0.5, 0.01}, {}, {0, -9.81, 0});
  w.add_wall({"shell", 1, true, WallShape::TriangleMesh}, cylinder_mesh(0.02, 0.01, 64));
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  int id = 0;
  for (double x = -0.016; x < 0.016; x += 2.05e-3)
    for (double y = -0.016; y < 0.004; y += 2.05e-3)
      for (double z = -0.0035; z < 0.004; z += 2.05e-3)
        if (x * x + y * y < 0.017 * 0.017) w.add_bead(bead(id++, 1e-3 * (1 + 0.02 * u(rng)), {x, y, z}, {0.2 * u(rng), -0.3, 0.1 * u(rng)}));
  DrumMotion m;
  m.speed_rpm = 30;
  w.set_drum_motion(m);
  return w;
}

std::map<std::int64_t, std::pair<Eigen::Vector3d, Eigen::Vector3d>> by_id(const World& w) {
  std::map<std::int64_t, std::pair<Eigen::Vector3d, Eigen::Vector3d>> out;
  const BeadState& b = w.beads();
  for (std::size_t i = 0; i < b.size(); ++i) out[b.id[i]] = {b.x[i], b.w[i]};
  return out;
}

}  // namespace

TEST(BeadOrder, ARandomReorderMidRunChangesOnlyRounding) {
  omp_set_num_threads(1);
  World a = make_bed(), b = make_bed();
  for (int s = 0; s < 600; ++s) {
    ASSERT_FALSE(a.step());
    ASSERT_FALSE(b.step());
  }
  ASSERT_GT(b.diagnostics().bead_contacts, 50);
  // Reverse then shuffle: many pairs swap their first and second bead.
  std::vector<int> order(b.beads().size());
  std::iota(order.rbegin(), order.rend(), 0);
  std::shuffle(order.begin() + order.size() / 2, order.end(), std::mt19937(9));
  b.reorder_beads(order);
  for (int s = 0; s < 40; ++s) {
    ASSERT_FALSE(a.step());
    ASSERT_FALSE(b.step());
  }
  const auto pa = by_id(a), pb = by_id(b);
  ASSERT_EQ(pa.size(), pb.size());
  double dx = 0, dw = 0;
  for (const auto& [id, s] : pa) {
    dx = std::max(dx, (s.first - pb.at(id).first).norm());
    dw = std::max(dw, (s.second - pb.at(id).second).norm());
  }
  // A lost or sign-flipped spring moves beads by micrometres within 40 steps; rounding by
  // about 1e-15 m.
  EXPECT_LT(dx, 1e-11);
  EXPECT_LT(dw, 1e-6);
  EXPECT_EQ(a.diagnostics().bead_contacts, b.diagnostics().bead_contacts);
}

TEST(BeadOrder, CellOrderIsAPermutationAndReorderRejectsOthers) {
  World w = make_bed();
  for (int s = 0; s < 50; ++s) ASSERT_FALSE(w.step());
  std::vector<int> order = w.cell_order();
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 0; k < sorted.size(); ++k) ASSERT_EQ(sorted[k], static_cast<int>(k));
  w.reorder_beads(order);
  EXPECT_FALSE(w.step());
  order[0] = order[1];
  EXPECT_THROW(w.reorder_beads(order), std::invalid_argument);
  EXPECT_THROW(w.reorder_beads({0, 1}), std::invalid_argument);
}

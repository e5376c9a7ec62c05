// Reordering the beads in memory (World::reorder_beads, done by the engine by grid cell every
// reorder_every_rebuilds list builds) changes nothing but the order of sums: every contact
// and its history follow their beads, with the spring negated when the two beads swap roles.
#include "TestWorlds.hpp"
#include "engine/CellGridPairFinder.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <numeric>
#include <random>

using namespace tumble;
using namespace tumble::test;

namespace {

World make_bed() { return drum_bed_world(5); }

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

TEST(BeadOrder, AfterACellReorderTheBeadsAreInCellOrderWithTheLongestExtentSlowest) {
  // Right after the engine's reorder the cell order is the identity (the sort is stable), the
  // beads run by CellLayout::order_cell, and its slowest axis is the bed's longest extent.
  World w = make_bed();
  for (int s = 0; s < 50; ++s) ASSERT_FALSE(w.step());
  std::vector<int> identity(w.beads().size());
  std::iota(identity.begin(), identity.end(), 0);
  ASSERT_NE(w.cell_order(), identity);  // the insertion order is not the cell order
  w.reorder_beads(w.cell_order());
  EXPECT_EQ(w.cell_order(), identity);
  const BeadState& b = w.beads();
  const CellLayout grid(b.x, b.radius, w.settings().finder.skin_m);
  for (std::size_t k = 1; k < b.size(); ++k) ASSERT_LE(grid.order_cell(b.x[k - 1]), grid.order_cell(b.x[k])) << k;
  Eigen::Vector3d lo = b.x[0], hi = b.x[0];
  for (const auto& x : b.x) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  const Eigen::Vector3d extent = hi - lo;
  Eigen::Index longest = 0, shortest = 0;
  extent.maxCoeff(&longest);
  extent.minCoeff(&shortest);
  EXPECT_EQ(grid.order_axis[0], longest) << extent.transpose();
  EXPECT_EQ(grid.order_axis[2], shortest) << extent.transpose();
  // So a bead's partners are near it in memory: touching beads are at most one slab of cells
  // apart across the longest extent, so at most the beads of two adjacent slabs lie between them.
  std::vector<std::size_t> per_slab(static_cast<std::size_t>(grid.order_size[0]), 0);
  for (const auto& x : b.x) ++per_slab[static_cast<std::size_t>(grid.order_coord(x, grid.order_axis[0]))];
  std::size_t two_slabs = 0;
  for (std::size_t s = 0; s + 1 < per_slab.size(); ++s) two_slabs = std::max(two_slabs, per_slab[s] + per_slab[s + 1]);
  std::map<std::int64_t, std::int64_t> index_of;  // bead id -> index
  for (std::size_t k = 0; k < b.size(); ++k) index_of[b.id[k]] = static_cast<std::int64_t>(k);
  std::size_t widest = 0;
  const auto touching = w.touching_bead_pairs();
  ASSERT_GT(touching.size(), 0u);
  for (const auto& [a, c] : touching)
    widest = std::max<std::size_t>(widest, static_cast<std::size_t>(std::llabs(index_of[a] - index_of[c])));
  EXPECT_LT(widest, two_slabs);
  EXPECT_GT(per_slab.size(), 2u);  // the bound says something: more than two slabs
}

TEST(BeadOrder, TheReorderIntervalIsSetBetweenSteps) {
  // Never (0): the beads stay in their insertion order through many list builds; every build
  // (1): the next build sorts them by cell. A negative interval is refused.
  World w = make_bed();
  w.set_reorder_every_rebuilds(0);
  std::vector<std::int64_t> ids0(w.beads().id.begin(), w.beads().id.end());
  const std::int64_t builds0 = w.diagnostics().rebuilds;
  for (int s = 0; s < 300; ++s) ASSERT_FALSE(w.step());
  ASSERT_GT(w.diagnostics().rebuilds - builds0, 2);
  EXPECT_EQ(std::vector<std::int64_t>(w.beads().id.begin(), w.beads().id.end()), ids0);
  std::vector<int> identity(w.beads().size());
  std::iota(identity.begin(), identity.end(), 0);
  ASSERT_NE(w.cell_order(), identity);
  w.set_reorder_every_rebuilds(1);
  for (const std::int64_t builds = w.diagnostics().rebuilds; w.diagnostics().rebuilds < builds + 2;)
    ASSERT_FALSE(w.step());
  EXPECT_NE(std::vector<std::int64_t>(w.beads().id.begin(), w.beads().id.end()), ids0);
  EXPECT_EQ(w.settings().reorder_every_rebuilds, 1);
  EXPECT_THROW(w.set_reorder_every_rebuilds(-1), std::invalid_argument);
  EXPECT_EQ(w.settings().reorder_every_rebuilds, 1);
}

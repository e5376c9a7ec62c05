// The cell grid's pair search (cells a quarter cutoff wide in x, rows scanned kLanes partners
// at a time) against brute force with the same distance expression, on a long box of mixed
// sizes with many pairs placed at the cutoff to the last bits.
#include "engine/CellGridPairFinder.hpp"

#include <gtest/gtest.h>

#include <random>

namespace tumble {
namespace {

std::vector<std::pair<int, int>> brute_force(const std::vector<Eigen::Vector3d>& x, const std::vector<double>& r,
                                             double skin) {
  std::vector<std::pair<int, int>> out;
  for (int i = 0; i < static_cast<int>(x.size()); ++i)
    for (int j = i + 1; j < static_cast<int>(x.size()); ++j) {
      const double reach = r[i] + r[j] + skin;
      if ((x[i] - x[j]).squaredNorm() < reach * reach) out.emplace_back(i, j);
    }
  return out;
}

TEST(CellGrid, EqualsBruteForceOnALongMixedBedWithPairsAtTheCutoff) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> ux(0.0, 0.2), uy(0.0, 0.03), uz(0.0, 0.015), size(0.5e-3, 2.5e-3),
      unit(-1.0, 1.0), tiny(-4e-16, 4e-16);
  const double skin = 3e-4;
  std::vector<Eigen::Vector3d> x;
  std::vector<double> r;
  for (int k = 0; k < 1500; ++k) {  // not a multiple of the lane count
    x.emplace_back(ux(rng), uy(rng), uz(rng));
    r.push_back(size(rng));
    if (k % 3 == 0) {  // a partner at the cutoff, give or take a few last bits
      Eigen::Vector3d dir(unit(rng), unit(rng), unit(rng));
      dir.normalize();
      const double rb = size(rng);
      x.push_back(x.back() + (r.back() + rb + skin) * (1.0 + tiny(rng)) * dir);
      r.push_back(rb);
    }
  }
  CellGridPairFinder grid;
  std::vector<std::pair<int, int>> found;
  for (int call = 0; call < 2; ++call) {  // the second call reuses every buffer
    grid.find(x, r, skin, found);
    EXPECT_EQ(found, brute_force(x, r, skin)) << "call " << call;
  }
  EXPECT_GT(found.size(), 500u);
}

TEST(CellGrid, OneBeadAndTwoCoincidentBeads) {
  CellGridPairFinder grid;
  std::vector<std::pair<int, int>> found;
  grid.find({Eigen::Vector3d(0, 0, 0)}, {1e-3}, 3e-4, found);
  EXPECT_TRUE(found.empty());
  grid.find({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, 0)}, {1e-3, 1e-3}, 3e-4, found);
  EXPECT_EQ(found, (std::vector<std::pair<int, int>>{{0, 1}}));
}

}  // namespace
}  // namespace tumble

// Eq. 4 (FACTS.md) under the documented empty-cell rule: split halves, empty front layer,
// random mix inside the binomial band, the rule's threshold, Lacey and FSB.
#include "analysis/IndexSet.hpp"
#include "analysis/SegregationIndex.hpp"
#include "SyntheticBed.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace tumble;
using namespace tumble::analysis;
using tumble::test::add_bead;
using tumble::test::empty_drum;

namespace {

// Fills grid cells [ix0, ix1) x [iy0, iy1) of the 20 x 20 frame with `per_side` x `per_side`
// beads per cell at every z of `zs`; class from `cls_of(ix)`.
template <class F>
void fill_cells(Snapshot& s, int ix0, int ix1, int iy0, int iy1, int per_side,
                const std::vector<double>& zs, F cls_of) {
  const double h = s.drum.inner_diameter_m / 20;
  for (int iy = iy0; iy < iy1; ++iy)
    for (int ix = ix0; ix < ix1; ++ix)
      for (int a = 0; a < per_side; ++a)
        for (int b = 0; b < per_side; ++b)
          for (double z : zs)
            add_bead(s, cls_of(ix), -0.15 + (ix + (a + 0.5) / per_side) * h,
                     -0.15 + (iy + (b + 0.5) / per_side) * h, z);
}

// Bi-density-like bed: both classes 2 mm, so bead volume is proportional to bead count.
void same_size(Snapshot& s) {
  for (auto& c : s.classes) c.diameter_m = 0.002;
  for (auto& r : s.radius) r = 0.001;
}

}  // namespace

TEST(SegregationIndex, SplitHalvesGiveHalfTimesSqrtKOverKMinus1) {
  Snapshot s = empty_drum();
  // 8 x 6 cells symmetric about x = 0, left half index class, right half the other: 50/50.
  fill_cells(s, 6, 14, 4, 10, 3, {-0.015, 0.0, 0.015}, [](int ix) { return ix < 10 ? 0 : 1; });
  same_size(s);
  const auto r = segregation_index(s, Layer::Whole, SegregationSettings{});
  ASSERT_EQ(r.cells_counted, 48);
  EXPECT_DOUBLE_EQ(r.mean_fraction, 0.5);
  EXPECT_NEAR(r.si, 0.5 * std::sqrt(48.0 / 47.0), 1e-12);
}

TEST(SegregationIndex, BiSizeBedSplitByVolumeGivesPaperBound057) {
  // Half the cells full of 2 mm beads (27 each), half full of 3 mm beads (8 each): the same
  // solid volume per cell, so every cell counts, and <C> = 27/35 = 0.77 by number.
  Snapshot s = empty_drum();
  fill_cells(s, 6, 10, 4, 10, 3, {-0.01, 0.0, 0.01}, [](int) { return 0; });
  fill_cells(s, 10, 14, 4, 10, 2, {-0.01, 0.01}, [](int) { return 1; });
  const auto r = segregation_index(s, Layer::Whole, SegregationSettings{});
  ASSERT_EQ(r.cells_counted, 48);
  const double p = 27.0 / 35.0, k = 48;
  EXPECT_NEAR(r.mean_fraction, p, 1e-15);
  const double expect = std::sqrt((0.5 * k * (1 - p) * (1 - p) + 0.5 * k * p * p) / (k - 1));
  EXPECT_NEAR(r.si, expect, 1e-12);
  EXPECT_NEAR(r.si, 0.57, 0.01);
}

TEST(SegregationIndex, SplitBedAtThreeQuartersByNumber) {
  // Same-size beads, 6 of 8 columns index class: p = 0.75.
  Snapshot s = empty_drum();
  fill_cells(s, 6, 14, 4, 10, 3, {0.0}, [](int ix) { return ix < 12 ? 0 : 1; });
  same_size(s);
  const auto r = segregation_index(s, Layer::Whole, SegregationSettings{});
  const double p = 0.75, k = 48;
  // K p cells at C = 1 and K (1-p) at C = 0: sum = K p (1-p), SI = sqrt(p(1-p) K/(K-1)).
  EXPECT_NEAR(r.si, std::sqrt(p * (1 - p) * k / (k - 1)), 1e-12);
}

TEST(SegregationIndex, PartFilledCellsBelowHalfOfFullVolumeAreNotCounted) {
  Snapshot s = empty_drum();
  fill_cells(s, 6, 14, 4, 10, 4, {0.0}, [](int ix) { return ix < 10 ? 0 : 1; });  // 16 per cell
  // Surface cells: one with 8 beads (= 0.5 * 16, counts), one with 7 (does not), one with 1.
  const double h = 0.015;
  for (int k = 0; k < 8; ++k) add_bead(s, 1, -0.15 + 6.5 * h, -0.15 + 10.1 * h + k * 1e-4, 0);
  for (int k = 0; k < 7; ++k) add_bead(s, 1, -0.15 + 7.5 * h, -0.15 + 10.1 * h + k * 1e-4, 0);
  add_bead(s, 0, -0.15 + 8.5 * h, -0.15 + 10.5 * h, 0);
  same_size(s);
  const auto r = segregation_index(s, Layer::Whole, SegregationSettings{});
  EXPECT_NEAR(r.threshold_volume_m3, 8 * 4.0 / 3.0 * M_PI * 1e-9, 1e-20);
  EXPECT_EQ(r.cells_occupied, 51);
  EXPECT_EQ(r.cells_counted, 49);
  // Eq. 4 by hand on the counted cells, <C> over all beads (including excluded cells).
  const double n = 48 * 16 + 16;
  const double p = (24 * 16 + 1) / n;
  const double sum = 24 * (1 - p) * (1 - p) + 25 * p * p;
  EXPECT_NEAR(r.si, std::sqrt(sum / 48), 1e-12);
  EXPECT_NEAR(r.mean_fraction, p, 1e-15);
}

TEST(SegregationIndex, FrontLayerWithoutIndexBeadsGivesWholeBedFractionBound) {
  Snapshot s = empty_drum();
  const double t = 0.003, h = 0.021;
  // Front layer: only large beads; deeper: small beads, so <C> = 3/4 over the whole bed.
  fill_cells(s, 5, 15, 3, 9, 3, {h - 0.5 * t}, [](int) { return 1; });
  fill_cells(s, 5, 15, 3, 9, 3, {-0.01, 0.0, 0.01}, [](int) { return 0; });
  const auto f = segregation_index(s, Layer::Front, SegregationSettings{});
  ASSERT_EQ(f.cells_counted, 60);
  EXPECT_DOUBLE_EQ(f.mean_fraction, 0.75);
  EXPECT_NEAR(f.si, 0.75 * std::sqrt(60.0 / 59.0), 1e-12);
  EXPECT_DOUBLE_EQ(layer_fraction(s, Layer::Front), 0.0);
  // Rear layer holds nothing: no cell, no index.
  const auto r = segregation_index(s, Layer::Rear, SegregationSettings{});
  EXPECT_EQ(r.cells_counted, 0);
  EXPECT_TRUE(std::isnan(r.si));
}

TEST(SegregationIndex, RandomMixLiesInsideBinomialNoiseBand) {
  Snapshot s = empty_drum();
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> u(-1, 1);
  std::bernoulli_distribution small(0.77);
  // A bed filling the lower part of the drum (y < -0.06), uniformly random.
  while (s.size() < 60000) {
    const double x = 0.15 * u(rng), y = 0.15 * u(rng), z = 0.0209 * u(rng);
    if (x * x + y * y > 0.148 * 0.148 || y > -0.06) continue;
    add_bead(s, small(rng) ? 0 : 1, x, y, z);
  }
  const SegregationSettings set{};
  const double p = whole_bed_fraction(s);
  for (Layer layer : {Layer::Whole, Layer::Front, Layer::Centre, Layer::Rear}) {
    const GridCounts g = grid_counts(s, layer, set.grid_cells);
    const auto use = counted_cells(g, set);
    double expect = 0;   // E[sum (C_i - p)^2] = sum p(1-p)/n_i
    int k = 0;
    for (std::size_t c = 0; c < use.size(); ++c)
      if (use[c]) { expect += p * (1 - p) / g.beads[c]; ++k; }
    const auto r = segregation_index(g, p, set);
    ASSERT_EQ(r.cells_counted, k);
    ASSERT_GT(k, 30) << layer_name(layer);
    const double ratio = r.si * r.si * (k - 1) / expect;   // ~ chi^2_K / K * K ... mean ~ 1
    const double band = 4 * std::sqrt(2.0 / k);
    EXPECT_GT(r.si, 0) << layer_name(layer);
    EXPECT_NEAR(ratio, 1.0, band) << layer_name(layer) << " SI " << r.si << " K " << k;
  }
  // Lacey near 1 for a random mix; GSI far below the split bound.
  const auto all = compute_indices(s);
  EXPECT_NEAR(all.lacey, 1.0, 0.1);
  EXPECT_LT(all.gsi.si, 0.05);
  EXPECT_NEAR(all.fsb_front, 0.77, 0.02);
}

TEST(SegregationIndex, LargeBeadCellsOfAFullySegregatedBedStillCount) {
  // Equal bead counts per cell: the 3 mm cells are 3.4 times fuller than the 2 mm ones, which
  // (at 30 % of V_max) then hold less than half the largest volume and drop out.
  Snapshot s = empty_drum();
  fill_cells(s, 6, 14, 4, 10, 3, {0.0}, [](int ix) { return ix < 10 ? 0 : 1; });
  EXPECT_EQ(segregation_index(s, Layer::Whole, SegregationSettings{}).cells_counted, 24);
  SegregationSettings loose;
  loose.min_fill_fraction = 0.25;
  EXPECT_EQ(segregation_index(s, Layer::Whole, loose).cells_counted, 48);
}

TEST(SegregationIndex, LaceyIsZeroForFullySegregatedCells) {
  Snapshot s = empty_drum();
  fill_cells(s, 6, 14, 4, 10, 3, {0.0}, [](int ix) { return ix < 10 ? 0 : 1; });
  same_size(s);
  const auto r = segregation_index(s, Layer::Whole, SegregationSettings{});
  // s^2 = K/(K-1) * p(1-p) is slightly above s0^2: Lacey just below 0.
  EXPECT_NEAR(lacey_index(r), 0.0, 0.03);
}

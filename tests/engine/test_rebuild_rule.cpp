// The rebuild rule (engine/LargestMoves.hpp): the lists are rebuilt when the two largest bead
// moves since the last build, or the largest bead move and the largest wall-point move, add
// up to the skin; never later (no contact is missed), and no earlier than that either.
#include "engine/LargestMoves.hpp"
#include "TestWorlds.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

using namespace tumble;
using namespace tumble::test;

TEST(LargestMoves, KeepsTheTwoLargestWhateverTheOrderAndMergesParts) {
  LargestMoves m;
  for (double d2 : {4.0, 1.0, 9.0, 9.0, 2.0, 16.0, 3.0}) m.add(d2);
  EXPECT_EQ(m.first2, 16.0);
  EXPECT_EQ(m.second2, 9.0);  // a tie counts twice: two beads moved that far
  LargestMoves a, b;
  for (double d2 : {1.0, 25.0, 2.0}) a.add(d2);
  for (double d2 : {7.0, 3.0, 8.0}) b.add(d2);
  a.merge(b);
  EXPECT_EQ(a.first2, 25.0);
  EXPECT_EQ(a.second2, 8.0);
  LargestMoves one;
  one.add(0.36);  // a single bead: the second move is none
  EXPECT_EQ(one.second2, 0.0);
}

TEST(LargestMoves, ExceedsWhenEitherSumReachesTheSkin) {
  LargestMoves m;
  m.add(0.6 * 0.6);
  m.add(0.3 * 0.3);
  EXPECT_FALSE(m.exceeds(1.0, 0.0));  // 0.6 + 0.3 < 1: no pair can have closed a gap of 1
  EXPECT_TRUE(m.exceeds(0.85, 0.0));  // 0.6 + 0.3 > 0.85
  EXPECT_TRUE(m.exceeds(1.0, 0.5));   // bead 0.6 + wall 0.5 > 1
  EXPECT_FALSE(m.exceeds(1.0, 0.35));
  EXPECT_TRUE(LargestMoves{}.exceeds(1.0, 1.01));  // the walls alone
}

TEST(RebuildRule, OneFastBeadAmongRestingOnesRebuildsOncePerSkinNotPerHalfSkin) {
  // No gravity, 20 resting beads far apart, one bead flying at 1 m/s through empty space:
  // 1,000 steps of 2e-5 s carry it 100 skins of 0.2 mm. Twice the largest move (the textbook
  // rule: a build once it has moved more than 0.1 mm, every 6th step) would rebuild about 167
  // times; the sum of the two largest moves, once it has moved more than 0.2 mm (every 10th or
  // 11th step, as the rounding falls), 91 to 100 times.
  World w = make_world(2e-5, {0.3, 0.5, 0.01}, {0.3, 0.5, 0.01}, {}, Eigen::Vector3d::Zero());
  for (int k = 0; k < 20; ++k) w.add_bead(bead(k, 1e-3, {0.01 * k, 0.02, 0}));
  w.add_bead(bead(20, 1e-3, {0, 0, 0}, {1.0, 0, 0}));
  ASSERT_FALSE(w.step());  // the first build
  const std::int64_t first = w.diagnostics().rebuilds;
  for (int s = 0; s < 1000; ++s) ASSERT_FALSE(w.step());
  const std::int64_t builds = w.diagnostics().rebuilds - first;
  EXPECT_GE(builds, 90);
  EXPECT_LE(builds, 101);
}

TEST(RebuildRule, TwoBeadsClosingAGapOfOneAndAHalfSkinsTouchAtTheFirstOverlappingStep) {
  // Head-on at 0.5 m/s each: each bead alone moves less than the gap, so only the sum of the
  // two moves says that they may touch. The contact must be there at the first step where
  // the centres are closer than the sum of the radii, and at every step after that.
  const double r = 1e-3, skin = 2e-4;
  for (double offset : {0.0, 0.31e-5, 0.77e-5, 1.3e-5}) {  // where the gap closes within a step
    World w = make_world(2e-5, {0.3, 0.5, 0.01}, {0.3, 0.5, 0.01}, {}, Eigen::Vector3d::Zero());
    const double half_gap = 0.75 * skin + offset;
    w.add_bead(bead(0, r, {-(r + half_gap), 0, 0}, {0.5, 0, 0}));
    w.add_bead(bead(1, r, {r + half_gap, 0, 0}, {-0.5, 0, 0}));
    int touched_steps = 0;
    for (int s = 0; s < 40; ++s) {
      ASSERT_FALSE(w.step());
      const BeadState& b = w.beads();
      const bool overlap = (b.x[0] - b.x[1]).norm() < b.radius[0] + b.radius[1];
      ASSERT_EQ(any_pair_touching(w), overlap) << "offset " << offset << ", step " << s;
      touched_steps += overlap;
    }
    EXPECT_GT(touched_steps, 0) << "the beads never met (offset " << offset << ")";
  }
}

namespace {
// Touching bead pairs by bead id (a rebuild may sort the beads in memory).
std::set<std::pair<std::int64_t, std::int64_t>> touching_pairs(const World& w) {
  std::set<std::pair<std::int64_t, std::int64_t>> out;
  const auto& pl = w.bead_pairs();
  const auto& id = w.beads().id;
  for (std::size_t k = 0; k < pl.size(); ++k)
    if (pl.touching[k]) out.insert(std::minmax(id[pl.pair[k].first], id[pl.pair[k].second]));
  return out;
}
}  // namespace

TEST(RebuildRule, ANewSkinChangesTheCandidatesButNotTheContacts) {
  World w = drum_bed_world(3);
  for (int s = 0; s < 600; ++s) ASSERT_FALSE(w.step());
  World twin = drum_bed_world(3);
  for (int s = 0; s < 600; ++s) ASSERT_FALSE(twin.step());
  const std::size_t candidates_before = w.bead_pairs().size();
  w.set_skin(6e-4);  // three times the test worlds' 0.2 mm
  const std::int64_t builds = w.diagnostics().rebuilds;
  ASSERT_FALSE(w.step());
  ASSERT_FALSE(twin.step());
  EXPECT_EQ(w.diagnostics().rebuilds, builds + 1);  // rebuilt at once with the new skin
  EXPECT_GT(w.bead_pairs().size(), candidates_before * 3 / 2);
  EXPECT_FALSE(touching_pairs(w).empty());
  EXPECT_EQ(touching_pairs(w), touching_pairs(twin));
  EXPECT_THROW(w.set_skin(0), std::invalid_argument);
  EXPECT_THROW(w.set_skin(-1e-4), std::invalid_argument);
  EXPECT_THROW(w.set_skin(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

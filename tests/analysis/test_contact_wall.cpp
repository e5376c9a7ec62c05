// Contact mixing index and wall-contact history on hand-built snapshots.
#include "analysis/ContactMixing.hpp"
#include "analysis/WallHistory.hpp"
#include "SyntheticBed.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace tumble;
using namespace tumble::analysis;

TEST(ContactMixing, ShareOfUnlikeContacts) {
  Snapshot s = test::empty_drum();
  for (int i = 0; i < 4; ++i) test::add_bead(s, i < 2 ? 0 : 1, 0.01 * i, -0.1, 0);
  s.contacts = {{1, 2}, {2, 3}, {3, 4}, {1, 4}, {1, 99}};   // 99 unknown: skipped
  const auto m = contact_mixing(s);
  EXPECT_EQ(m.contacts, 4);
  EXPECT_DOUBLE_EQ(m.unlike_share, 0.5);
  EXPECT_DOUBLE_EQ(m.random_share, 0.5);
  s.contacts.clear();
  EXPECT_TRUE(std::isnan(contact_mixing(s).unlike_share));
}

TEST(WallHistory, NeverTouchedShareUsesContactTimeUpToSnapshotTime) {
  Snapshot s = test::empty_drum();
  for (int i = 0; i < 6; ++i) test::add_bead(s, i < 4 ? 0 : 1, 0, -0.1, 0);
  s.time_s = 2.0;
  s.first_wall_contact_s = {0.5, 2.0, 2.5, Snapshot::kNone, 1.0, Snapshot::kNone};
  const auto w = never_wall_share(s);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_DOUBLE_EQ(w[0], 0.5);    // 2.5 is later than the snapshot, NaN never
  EXPECT_DOUBLE_EQ(w[1], 0.5);
}

TEST(WallHistory, EstimatedFromFramesByBeadId) {
  std::vector<Snapshot> f(3, test::empty_drum());
  for (int k = 0; k < 3; ++k) {
    f[k].time_s = k;
    test::add_bead(f[k], 0, 0, -0.1, 0);                      // never at the wall
    test::add_bead(f[k], 0, 0, k == 1 ? -0.149 : -0.1, 0);    // touches at t = 1, leaves
  }
  estimate_wall_contacts(f);
  EXPECT_TRUE(std::isnan(f[2].first_wall_contact_s[0]));
  EXPECT_TRUE(std::isnan(f[0].first_wall_contact_s[1]));
  EXPECT_DOUBLE_EQ(f[2].first_wall_contact_s[1], 1.0);
  EXPECT_DOUBLE_EQ(never_wall_share(f[2])[0], 0.5);
}

// The engine stores a rolling spring per contact only when the rolling law keeps one (EPSD);
// with CDT or none the list holds no such array, and the EPSD spring survives list builds.
#include "TestWorlds.hpp"

#include <gtest/gtest.h>

#include <map>

using namespace tumble;
using namespace tumble::test;

namespace {

// drum_bed_world in a World of the given rolling law and skin.
World bed_with(RollingResistanceLaw law, double skin_m = 2e-4) {
  return drum_bed_world(3, [&](WorldSettings& s) {
    s.model.rolling = law;
    s.finder.skin_m = skin_m;
    s.reorder_every_rebuilds = 0;  // a bead order by cell would change the order of the sums
  });
}

// A state's touching pairs by bead id (lower id first; the springs are body 1's, so a pair
// whose roles swap gets them negated), and its bead positions and spins by id: the engine
// sorts its beads by cell now and then, so indices differ between runs with other schedules.
struct ById {
  std::map<std::pair<std::int64_t, std::int64_t>, ContactHistory> contacts;
  std::map<std::int64_t, std::pair<Eigen::Vector3d, Eigen::Vector3d>> beads;
};

ById by_id(const WorldState& s) {
  ById out;
  for (std::size_t k = 0; k < s.pairs.size(); ++k) {
    std::int64_t a = s.beads.id[s.pairs[k].first], b = s.beads.id[s.pairs[k].second];
    ContactHistory h = s.pair_history[k];
    if (a > b) {
      std::swap(a, b);
      h.tangential_spring = -h.tangential_spring;
      h.rolling_spring = -h.rolling_spring;
    }
    out.contacts[{a, b}] = h;
  }
  for (std::size_t i = 0; i < s.beads.size(); ++i) out.beads[s.beads.id[i]] = {s.beads.x[i], s.beads.w[i]};
  return out;
}

void expect_same(const WorldState& p, const WorldState& q) {
  const ById a = by_id(p), b = by_id(q);
  ASSERT_EQ(a.contacts.size(), b.contacts.size());
  int nonzero = 0;
  for (const auto& [key, h] : a.contacts) {
    const auto it = b.contacts.find(key);
    ASSERT_NE(it, b.contacts.end()) << key.first << "-" << key.second;
    EXPECT_EQ(h.rolling_spring, it->second.rolling_spring) << key.first << "-" << key.second;
    EXPECT_EQ(h.tangential_spring, it->second.tangential_spring) << key.first << "-" << key.second;
    nonzero += h.rolling_spring.squaredNorm() > 0;
  }
  EXPECT_GT(nonzero, 50);
  for (const auto& [id, xw] : a.beads) {
    EXPECT_EQ(xw.first, b.beads.at(id).first) << "bead " << id;
    EXPECT_EQ(xw.second, b.beads.at(id).second) << "bead " << id;
  }
}

}  // namespace

TEST(HistoryStorage, RollingSpringIsStoredOnlyForALawThatKeepsOne) {
  static_assert(keeps_rolling_spring<ElasticPlasticSpringDashpot>);
  static_assert(!keeps_rolling_spring<ConstantDirectionalTorque>);
  static_assert(!keeps_rolling_spring<NoRollingResistance>);
  for (const RollingResistanceLaw& law :
       {RollingResistanceLaw{ConstantDirectionalTorque{}}, RollingResistanceLaw{NoRollingResistance{}},
        RollingResistanceLaw{ElasticPlasticSpringDashpot{}}}) {
    World w = bed_with(law);
    for (int s = 0; s < 1500; ++s) ASSERT_FALSE(w.step());
    const BeadPairList& p = w.bead_pairs();
    ASSERT_GT(p.size(), 100u);
    EXPECT_EQ(p.tangential_spring.size(), p.size());
    const bool epsd = std::holds_alternative<ElasticPlasticSpringDashpot>(law);
    EXPECT_EQ(p.keeps_rolling_spring, epsd);
    EXPECT_EQ(p.rolling_spring.size(), epsd ? p.size() : 0u);
  }
}

TEST(HistoryStorage, EpsdRollingSpringsCarryOverListBuildsAndCheckpoints) {
  // Two worlds that differ only in the Verlet skin build their lists at different steps; the
  // sums run over touching contacts in a fixed order, so if every build carries every
  // touching contact's springs over, the two stay bit-identical. A build that dropped or
  // mixed up a rolling spring would make them part.
  World a = bed_with(ElasticPlasticSpringDashpot{}, 2e-4);
  World b = bed_with(ElasticPlasticSpringDashpot{}, 4.5e-4);
  for (int s = 0; s < 2000; ++s) {
    ASSERT_FALSE(a.step());
    ASSERT_FALSE(b.step());
  }
  EXPECT_GT(a.diagnostics().rebuilds, b.diagnostics().rebuilds + 10);
  expect_same(a.export_state(), b.export_state());
  // A World restored from the state continues bit for bit, rolling springs included.
  World v = bed_with(ElasticPlasticSpringDashpot{}, 2e-4);
  v.import_state(a.export_state());
  for (int s = 0; s < 200; ++s) {
    ASSERT_FALSE(a.step());
    ASSERT_FALSE(v.step());
  }
  expect_same(a.export_state(), v.export_state());
}

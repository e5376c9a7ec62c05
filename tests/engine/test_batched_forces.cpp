// The force stage evaluates touching bead pairs kLanes at a time (engine/PairBatch.hpp). Here a
// colliding drum bed is stopped just before its force stage, and every touching pair is
// evaluated again on its own, from the state and history the stage saw: its new history must
// be the same bits, and so must each bead's total, its first sides and then its second sides
// summed in pair order, plus gravity (engine/SecondSideSink.hpp), on 1 and on 2 threads (where
// the beads near the threads' cut take their second sides from their slots). A lane that
// gathered the wrong bead, a partial batch that wrote its spare lanes, or a sum in another
// order would show here.
#include "TestWorlds.hpp"
#include "contact/EffectiveProperties.hpp"
#include "contact/SpherePair.hpp"

#include <gtest/gtest.h>
#include <omp.h>

using namespace tumble;
using namespace tumble::test;

namespace {

void expect_same(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const char* what, std::size_t k) {
  for (int d = 0; d < 3; ++d) EXPECT_EQ(a[d], b[d]) << what << ", pair " << k << ", component " << d;
}

// soft_every > 0 mixes in a second bead material, so that batches hold unlike pairs.
void check_force_stage(const RollingResistanceLaw& rolling, int soft_every = 0) {
  for (const int threads : {1, 2}) {
    SCOPED_TRACE(std::to_string(threads) + " threads");
    omp_set_num_threads(threads);
    World w = drum_bed_world(3, [&](WorldSettings& s) { s.model.rolling = rolling; }, soft_every);
    for (int s = 0; s < 800; ++s) ASSERT_FALSE(w.step());
    // One more step, by stages, up to the force stage.
    w.integrate_positions();
    w.move_kinematic_bodies();
    w.detect();
    const BeadPairList before = w.bead_pairs();
    w.update_contacts_and_forces();
    w.accumulate_forces();
    const BeadPairList& after = w.bead_pairs();
    const BeadState& b = w.beads();

    // The bead-bead constants as the World derives them (make_world: e = 0.5, mu_s = 0.3).
    const Material materials[] = {ca(), steel(), soft_ca()};
    const auto constants_of = [&](int a, int b) {
      ContactConstants c;
      c.youngs_star = effective_youngs(materials[a], materials[b]);
      c.shear_star = effective_shear(materials[a], materials[b]);
      c.beta = damping_beta(0.5);
      c.sliding_friction = 0.3;
      c.rolling_friction = 0.01;
      return with_stiffness_ratios(c);
    };
    ContactModel model;
    model.rolling = rolling;

    std::vector<Eigen::Vector3d> first_sum(b.size(), Eigen::Vector3d::Zero()),
        first_torque(b.size(), Eigen::Vector3d::Zero());
    std::vector<Eigen::Vector3d> second_sum(b.size(), Eigen::Vector3d::Zero()),
        second_torque(b.size(), Eigen::Vector3d::Zero());
    std::size_t touching = 0, sliding = 0, unlike = 0;
    for (std::size_t k = 0; k < after.size(); ++k) {
      if (!after.touching[k]) continue;
      ++touching;
      const auto [i, j] = after.pair[k];
      const ContactGeometry g = sphere_pair_geometry<double>(b.x[i], b.x[j], b.radius[i], b.radius[j]);
      const RelativeMotion m = sphere_pair_motion<double>(g, b.v[i], b.v[j], b.w[i], b.w[j]);
      ContactConstants ck = constants_of(b.material[i], b.material[j]);
      unlike += b.material[i] != b.material[j];
      ck.radius_star = effective_radius(b.radius[i], b.radius[j]);
      ck.mass_star = effective_mass(b.mass[i], b.mass[j]);
      ContactHistory h = before.history(k);
      const ContactForces f = evaluate_contact(model, ck, g, m, {b.inv_inertia[i], b.inv_inertia[j]}, 2e-5, h);
      sliding += f.sliding;
      expect_same(after.tangential_spring[k], h.tangential_spring, "tangential spring", k);
      if (after.keeps_rolling_spring) expect_same(after.rolling_spring[k], h.rolling_spring, "rolling spring", k);
      first_sum[i] += f.force_on_1;
      first_torque[i] += f.torque_on_1;
      second_sum[j] -= f.force_on_1;  // k in pair order: each bead's partners in order
      second_torque[j] += f.torque_on_2;
    }
    ASSERT_GT(touching, 100u);  // a colliding bed: full batches and a partial one per block
    EXPECT_GT(sliding, 0u);
    if (soft_every > 0) {
      EXPECT_GT(unlike, 20u);
    }
    // The totals of beads without wall candidates: first sides, then second sides, then gravity.
    const WallCandidateList& walls = w.wall_candidates();
    std::size_t summed = 0;
    for (std::size_t i = 0; i < b.size(); ++i) {
      if (walls.bead_start[i] != walls.bead_start[i + 1]) continue;
      ++summed;
      const Eigen::Vector3d total = (first_sum[i] + second_sum[i]) + b.mass[i] * w.settings().gravity_m_s2;
      expect_same(b.force[i], total, "force", i);
      expect_same(b.torque[i], first_torque[i] + second_torque[i], "torque", i);
    }
    EXPECT_GT(summed, b.size() / 2);
  }
}

}  // namespace

TEST(BatchedForces, EveryPairGetsTheBitsOfOneContactAtATimeCdt) { check_force_stage(ConstantDirectionalTorque{}); }

TEST(BatchedForces, EveryPairGetsTheBitsOfOneContactAtATimeEpsd) { check_force_stage(ElasticPlasticSpringDashpot{}); }

TEST(BatchedForces, MixedMaterialsGatherEachLanesOwnPairConstants) {
  check_force_stage(ConstantDirectionalTorque{}, 3);
}

#pragma once
// One batch of touching bead pairs through the contact laws at once (contact/Lanes.hpp): the
// kLanes pairs' state is gathered from the struct-of-arrays beads and the contact table into
// lanes, the laws run once on all of them, and each lane's results are scattered back: its
// history into the contact table, its second side to the sink (engine/SecondSideSink.hpp: the
// second bead's force and torque, or its slot), its force and torque on the first bead into
// the caller's arrays (which the caller sums per bead in pair order). A batch of fewer
// than kLanes pairs fills its spare lanes with its first pair and drops their results.
//
// Why: a contact is a chain of dependent square roots and divisions (distance, Hertz root,
// damping, spin norm); evaluated one at a time the core waits on each. Lanes run kLanes such
// chains side by side in SIMD registers.
#include "contact/ContactModel.hpp"
#include "contact/EffectiveProperties.hpp"
#include "contact/SpherePair.hpp"
#include "engine/BeadState.hpp"
#include "engine/ContactLists.hpp"
#include "engine/LaneConstants.hpp"
#include "engine/PackedPosition.hpp"
#include "engine/SecondSideSink.hpp"

#include <algorithm>

namespace tumble {

// packed: every bead's centre and radius (the force stage's copy of b.x and b.radius).
// ks: count (1..kLanes) indices into the pair list, all touching. coefficients(a, b): the
// material-pair constants. force_on_first, torque_on_first: count entries (N, N m) for the
// pairs' first beads. sink: where the second sides go. Returns the largest overlap over the
// smaller diameter.
template <class Rolling, class Cohesion, class Coefficients>
TUMBLE_INLINE double evaluate_pair_batch(const Rolling& rolling, const Cohesion& cohesion, const LawOptions& options,
                                         double dt, const BeadState& b, const PackedPosition* packed,
                                         BeadPairList& pairs, const SecondSideSink& sink,
                                         const Coefficients& coefficients, const int* ks, int count,
                                         Eigen::Vector3d* force_on_first, Eigen::Vector3d* torque_on_first) {
  int k[kLanes], i[kLanes], j[kLanes];
  for (int l = 0; l < kLanes; ++l) {
    k[l] = ks[l < count ? l : 0];
    i[l] = pairs.pair[k[l]].first;
    j[l] = pairs.pair[k[l]].second;
  }
  const auto lanes = [](auto&& value_of_lane) { return Lanes(value_of_lane); };
  const auto vec = [&](const std::vector<Eigen::Vector3d>& a, const int* at) {
    return Vec3<Lanes>{lanes([&](int l) { return a[at[l]].x(); }), lanes([&](int l) { return a[at[l]].y(); }),
                       lanes([&](int l) { return a[at[l]].z(); })};
  };
  // Centres and radii from the packed copy: one 32-byte record per bead.
  const auto centre = [&](const int* at) {
    return Vec3<Lanes>{lanes([&](int l) { return packed[at[l]].x; }), lanes([&](int l) { return packed[at[l]].y; }),
                       lanes([&](int l) { return packed[at[l]].z; })};
  };
  const Lanes r1 = lanes([&](int l) { return packed[i[l]].radius; });
  const Lanes r2 = lanes([&](int l) { return packed[j[l]].radius; });
  const ContactGeometryOf<Lanes> g = sphere_pair_geometry<Lanes>(centre(i), centre(j), r1, r2);
  const RelativeMotionOf<Lanes> m = sphere_pair_motion<Lanes>(g, vec(b.v, i), vec(b.v, j), vec(b.w, i), vec(b.w, j));

  // The material-pair constants (engine/LaneConstants.hpp).
  const ContactConstants* pc[kLanes];
  for (int l = 0; l < kLanes; ++l) pc[l] = &coefficients(b.material[i[l]], b.material[j[l]]);
  ContactConstantsOf<Lanes> c = lane_constants(pc);
  // R* and m* from the two beads (reduced, contact/EffectiveProperties.hpp; beads are never
  // infinite): two divisions on lanes cost less than streaming 16 bytes per candidate from a table
  // filled at each list build (the 113,021-bead bed 1.04x on 1 thread and 1.08x on 2,
  // drum100 unchanged; docs/performance.md, "Fewer bytes per bead-step").
  const Lanes m1 = lanes([&](int l) { return b.mass[i[l]]; });
  const Lanes m2 = lanes([&](int l) { return b.mass[j[l]]; });
  c.radius_star = reduced(r1, r2);
  c.mass_star = reduced(m1, m2);
  const BodyInertiaOf<Lanes> inertia{lanes([&](int l) { return b.inv_inertia[i[l]]; }),
                                     lanes([&](int l) { return b.inv_inertia[j[l]]; })};

  ContactHistoryOf<Lanes> history;
  history.tangential_spring = vec(pairs.tangential_spring, k);
  if constexpr (keeps_rolling_spring<Rolling>) history.rolling_spring = vec(pairs.rolling_spring, k);

  const ContactForcesOf<Lanes> f =
      evaluate_contact_laws<Lanes>(rolling, cohesion, options, c, g, m, inertia, dt, history);

  const Lanes ratio = g.overlap / (2.0 * lane_min(r1, r2));
  double worst = 0;
  const auto at = [](const Vec3<Lanes>& v, int l) { return Eigen::Vector3d(v.x[l], v.y[l], v.z[l]); };
  for (int l = 0; l < count; ++l) {
    const int kl = k[l];
    pairs.tangential_spring[kl] = at(history.tangential_spring, l);
    if constexpr (keeps_rolling_spring<Rolling>) pairs.rolling_spring[kl] = at(history.rolling_spring, l);
    pairs.touching[kl] = 1;
    // The force is written twice from registers: reading it back from the second-side slot
    // (a store to a random, often uncached, place) made the core wait for that store to reach
    // the cache (a wide store forwards badly to a narrower load). On an AMD EPYC those loads
    // held 31 % of the force function's perf samples; the step gained 3-4 % (drum200,
    // docs/performance.md, 17 December).
    const Eigen::Vector3d force_on_i = at(f.force_on_1, l), torque_on_j = at(f.torque_on_2, l);
    if (sink.direct(j[l])) {
      sink.add(j[l], force_on_i, torque_on_j);  // in lane order: pair order
    } else {
      auto& second = pairs.second_side[pairs.second_slot[kl]];
      second.force_on_i = force_on_i;
      second.torque_on_j = torque_on_j;
    }
    force_on_first[l] = force_on_i;
    torque_on_first[l] = at(f.torque_on_1, l);
    worst = std::max(worst, static_cast<double>(ratio[l]));
  }
  return worst;
}

}  // namespace tumble

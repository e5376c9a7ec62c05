// The contact laws on a batch of lanes (contact/Lanes.hpp) give, lane by lane, exactly the
// bits of the same laws on one contact: random contacts that reach every branch of every law
// (sticking and sliding, a spring turned by more or less than the series' range, idle and
// clamped rolling, the EPSD limit, cohesion, the clamp of the normal force), for each slot
// combination, batches filled partly with copies as the engine does.
#include "contact/ContactModel.hpp"
#include "contact/SpherePair.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

using namespace tumble;

namespace {

struct OneContact {
  ContactConstants c;
  Eigen::Vector3d x1, x2, v1, v2, w1, w2;
  double r1 = 0, r2 = 0;
  BodyInertia inertia;
  ContactHistory history;
};

std::vector<OneContact> random_contacts(int count, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1), pos(0, 1);
  std::vector<OneContact> out;
  for (int q = 0; q < count; ++q) {
    OneContact k;
    k.c.youngs_star = 1e6 + 3e6 * pos(rng);
    k.c.shear_star = 0.3e6 + 1e6 * pos(rng);
    k.r1 = 1e-3 + 0.5e-3 * pos(rng);
    k.r2 = 1e-3 + 0.5e-3 * pos(rng);
    k.c.radius_star = k.r1 * k.r2 / (k.r1 + k.r2);
    k.c.mass_star = 1e-6 + 5e-6 * pos(rng);
    k.c.beta = -0.5 * pos(rng);
    k.c.sliding_friction = q % 7 == 0 ? 0.0 : 0.5 * pos(rng);
    k.c.rolling_friction = 0.02 * pos(rng);
    k.c = with_stiffness_ratios(k.c);
    const Eigen::Vector3d dir = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const double overlap = 1e-7 + 5e-5 * pos(rng);
    k.x2 = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.1;
    k.x1 = k.x2 + dir * (k.r1 + k.r2 - overlap);
    const double speed = q % 5 == 0 ? 1e-6 : 0.3;  // slow contacts stick, fast ones slide
    k.v1 = Eigen::Vector3d(u(rng), u(rng), u(rng)) * speed;
    k.v2 = Eigen::Vector3d(u(rng), u(rng), u(rng)) * speed;
    const double spin = q % 11 == 0 ? 0.0 : (q % 3 == 0 ? 1e-4 : 30.0);  // idle, clamped, free
    k.w1 = Eigen::Vector3d(u(rng), u(rng), u(rng)) * spin;
    k.w2 = q % 11 == 0 ? k.w1 : Eigen::Vector3d(u(rng), u(rng), u(rng)) * spin;
    k.inertia = {1e-10 + 1e-9 * pos(rng), 1e-10 + 1e-9 * pos(rng)};
    if (q % 4 != 0) {  // a spring from an earlier step; its normal part sets the series' range
      const Eigen::Vector3d t = Eigen::Vector3d(u(rng), u(rng), u(rng)).cross(dir).normalized();
      const double tilt = q % 4 == 1 ? 1e-5 : 0.2;  // inside / outside r < 1e-6
      k.history.tangential_spring = (t + tilt * dir) * 1e-6 * pos(rng);
      k.history.rolling_spring = (t - tilt * dir) * 1e-7 * pos(rng);
    }
    out.push_back(k);
  }
  return out;
}

struct Outcome {
  ContactForces f;
  ContactHistory history;
};

template <class Rolling, class Cohesion>
Outcome one_at_a_time(const Rolling& rolling, const Cohesion& cohesion, const LawOptions& clamp, const OneContact& k) {
  const ContactGeometry g = sphere_pair_geometry<double>(k.x1, k.x2, k.r1, k.r2);
  const RelativeMotion m = sphere_pair_motion<double>(g, k.v1, k.v2, k.w1, k.w2);
  Outcome o;
  o.history = k.history;
  o.f = evaluate_contact_laws<double>(rolling, cohesion, clamp, k.c, g, m, k.inertia, 2e-5, o.history);
  return o;
}

// Lanes [first, first + count) of the contacts; the spare lanes repeat the first.
template <class Rolling, class Cohesion>
std::vector<Outcome> in_lanes(const Rolling& rolling, const Cohesion& cohesion, const LawOptions& clamp,
                              const std::vector<OneContact>& all, int first, int count) {
  const auto pick = [&](int l) -> const OneContact& { return all[first + (l < count ? l : 0)]; };
  const auto lanes = [&](auto&& value) { return Lanes([&](int l) { return value(pick(l)); }); };
  const auto vec = [&](auto&& value) {
    return Vec3<Lanes>{lanes([&](const OneContact& k) { return value(k).x(); }),
                       lanes([&](const OneContact& k) { return value(k).y(); }),
                       lanes([&](const OneContact& k) { return value(k).z(); })};
  };
  ContactConstantsOf<Lanes> c;
  c.youngs_star = lanes([](const OneContact& k) { return k.c.youngs_star; });
  c.shear_star = lanes([](const OneContact& k) { return k.c.shear_star; });
  c.radius_star = lanes([](const OneContact& k) { return k.c.radius_star; });
  c.mass_star = lanes([](const OneContact& k) { return k.c.mass_star; });
  c.beta = lanes([](const OneContact& k) { return k.c.beta; });
  c.sliding_friction = lanes([](const OneContact& k) { return k.c.sliding_friction; });
  c.rolling_friction = lanes([](const OneContact& k) { return k.c.rolling_friction; });
  c.tangential_stiffness_ratio = lanes([](const OneContact& k) { return k.c.tangential_stiffness_ratio; });
  c.sqrt_tangential_stiffness_ratio = lanes([](const OneContact& k) { return k.c.sqrt_tangential_stiffness_ratio; });
  const ContactGeometryOf<Lanes> g =
      sphere_pair_geometry<Lanes>(vec([](const OneContact& k) { return k.x1; }), vec([](const OneContact& k) { return k.x2; }),
                                  lanes([](const OneContact& k) { return k.r1; }),
                                  lanes([](const OneContact& k) { return k.r2; }));
  const RelativeMotionOf<Lanes> m = sphere_pair_motion<Lanes>(
      g, vec([](const OneContact& k) { return k.v1; }), vec([](const OneContact& k) { return k.v2; }),
      vec([](const OneContact& k) { return k.w1; }), vec([](const OneContact& k) { return k.w2; }));
  const BodyInertiaOf<Lanes> inertia{lanes([](const OneContact& k) { return k.inertia.inv_inertia_1; }),
                                     lanes([](const OneContact& k) { return k.inertia.inv_inertia_2; })};
  ContactHistoryOf<Lanes> h;
  h.tangential_spring = vec([](const OneContact& k) { return k.history.tangential_spring; });
  h.rolling_spring = vec([](const OneContact& k) { return k.history.rolling_spring; });
  const ContactForcesOf<Lanes> f = evaluate_contact_laws<Lanes>(rolling, cohesion, clamp, c, g, m, inertia, 2e-5, h);
  const auto at = [](const Vec3<Lanes>& v, int l) { return Eigen::Vector3d(v.x[l], v.y[l], v.z[l]); };
  std::vector<Outcome> out(count);
  for (int l = 0; l < count; ++l) {
    out[l].f.force_on_1 = at(f.force_on_1, l);
    out[l].f.torque_on_1 = at(f.torque_on_1, l);
    out[l].f.torque_on_2 = at(f.torque_on_2, l);
    out[l].f.normal_force = f.normal_force[l];
    out[l].f.sliding = f.sliding.bits[l] != 0;
    out[l].history.tangential_spring = at(h.tangential_spring, l);
    out[l].history.rolling_spring = at(h.rolling_spring, l);
  }
  return out;
}

// Bitwise: == on every component (a NaN would fail it too).
void expect_same(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const char* what, int q) {
  for (int d = 0; d < 3; ++d) EXPECT_EQ(a[d], b[d]) << what << " of contact " << q << ", component " << d;
}

template <class Rolling, class Cohesion>
void check_every_lane(const Rolling& rolling, const Cohesion& cohesion, const LawOptions& clamp, int* sliding_seen) {
  const std::vector<OneContact> all = random_contacts(203, 7);  // 203: the last batch is partial
  for (int first = 0; first < static_cast<int>(all.size()); first += kLanes) {
    const int count = std::min<int>(kLanes, all.size() - first);
    const std::vector<Outcome> batch = in_lanes(rolling, cohesion, clamp, all, first, count);
    for (int l = 0; l < count; ++l) {
      const Outcome one = one_at_a_time(rolling, cohesion, clamp, all[first + l]);
      const int q = first + l;
      expect_same(batch[l].f.force_on_1, one.f.force_on_1, "force on 1", q);
      expect_same(batch[l].f.torque_on_1, one.f.torque_on_1, "torque on 1", q);
      expect_same(batch[l].f.torque_on_2, one.f.torque_on_2, "torque on 2", q);
      EXPECT_EQ(batch[l].f.normal_force, one.f.normal_force) << q;
      EXPECT_EQ(batch[l].f.sliding, one.f.sliding) << q;
      expect_same(batch[l].history.tangential_spring, one.history.tangential_spring, "tangential spring", q);
      expect_same(batch[l].history.rolling_spring, one.history.rolling_spring, "rolling spring", q);
      *sliding_seen += one.f.sliding;
    }
  }
}

}  // namespace

TEST(Lanes, EveryLawCombinationGivesTheBitsOfOneContactAtATime) {
  int sliding = 0;
  const SimplifiedJkrCohesion sjkr{2e5};
  for (const LawOptions clamp : {LawOptions{false, TangentialLimit::TotalForce}, LawOptions{true, TangentialLimit::TotalForce},
                                 LawOptions{false, TangentialLimit::SpringForce}, LawOptions{true, TangentialLimit::SpringForce}}) {
    check_every_lane(NoRollingResistance{}, NoCohesion{}, clamp, &sliding);
    check_every_lane(ConstantDirectionalTorque{}, NoCohesion{}, clamp, &sliding);
    check_every_lane(ConstantDirectionalTorque{false, CdtLever::EffectiveRadius, true}, NoCohesion{}, clamp, &sliding);
    check_every_lane(ElasticPlasticSpringDashpot{}, NoCohesion{}, clamp, &sliding);
    check_every_lane(ConstantDirectionalTorque{}, sjkr, clamp, &sliding);
    check_every_lane(ElasticPlasticSpringDashpot{}, sjkr, clamp, &sliding);
  }
  // The random contacts reach both sides of the Coulomb limit.
  EXPECT_GT(sliding, 100);
  EXPECT_LT(sliding, 24 * 203 - 200);
}

TEST(Lanes, SelectAndAnyWorkLaneByLane) {
  const Lanes a([](int l) { return 1.0 + l; });
  const Lanes b(-1.0);
  const LaneMask odd = Lanes([](int l) { return double(l % 2); }) > 0.5;
  const Lanes s = select(odd, a, b);
  for (int l = 0; l < kLanes; ++l) EXPECT_EQ(s[l], l % 2 ? 1.0 + l : -1.0);
  EXPECT_TRUE(any(odd));
  EXPECT_FALSE(any(b > 0.0));
  const Lanes r = lane_sqrt(Lanes([](int l) { return double((l + 1) * (l + 1)); }));
  for (int l = 0; l < kLanes; ++l) EXPECT_EQ(r[l], l + 1.0);
  const Lanes mx = lane_max(Lanes([](int l) { return l - 1.0; }), Lanes(0.0));
  for (int l = 0; l < kLanes; ++l) EXPECT_EQ(mx[l], std::max(l - 1.0, 0.0));
}

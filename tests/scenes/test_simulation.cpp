// The quickstart scene through the Simulation API: counts, time step, a settled bed.
#include "contact/TimeStep.hpp"
#include "scenes/BeadInsertion.hpp"
#include "scenes/InputError.hpp"
#include "scenes/SceneReader.hpp"
#include "scenes/Simulation.hpp"
#include "scenes/SnapshotIO.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>

using namespace tumble;

namespace {
const std::string kScenes = std::string(TUMBLE_SOURCE_DIR) + "/scenes";
}

TEST(BeadCounts, HalfAndHalfBySolidVolumeMatchesBenchmarkBed) {
  // 100 mm x 15 mm, fill 1/4 at packing 0.6: 625 beads of 3 mm and 2,109 of 2 mm.
  Scene s = read_scene(kScenes + "/quickstart.yaml");
  s.fill.ratio = 0.25;
  const auto n = bead_counts(s);
  EXPECT_EQ(n[0], 2109);
  EXPECT_EQ(n[1], 625);
}

TEST(TimeStep, RayleighFractionOfSmallestBead) {
  const Scene s = read_scene(kScenes + "/quickstart.yaml");
  const TimeStepChoice c = choose_time_step(s);
  EXPECT_NEAR(c.rayleigh_s, 1.19e-4, 0.01e-4);  // CONTACT.md: about 1.19e-4 s for CA 2 mm
  EXPECT_NEAR(c.time_step_s, 0.4 * c.rayleigh_s, 1e-12);
}

TEST(TimeStep, FixedStepAboveRayleighIsRefusedUnlessForced) {
  Scene s = read_scene(kScenes + "/quickstart.yaml");
  s.time_step.fixed_s = 2e-4;
  EXPECT_THROW(choose_time_step(s), InputError);
  s.time_step.force = true;
  EXPECT_NO_THROW(choose_time_step(s));
}

TEST(TimeStep, AStepAboveOneTwentiethOfTheHertzTimeIsWarnedInTheSimulationsOneList) {
  // Below 1/20 of the Hertz time at the fall speed across the drum no warning; above it one,
  // and the Simulation's list of set-up warnings carries it.
  Scene s = read_scene(kScenes + "/quickstart.yaml");
  const double hertz = choose_time_step(s).hertz_time_s;
  s.time_step.fixed_s = hertz / 40;
  EXPECT_TRUE(choose_time_step(s).warnings.empty());
  s.time_step.fixed_s = hertz / 10;
  s.time_step.force = true;  // may be above the Rayleigh bound
  const TimeStepChoice c = choose_time_step(s);
  ASSERT_EQ(c.warnings.size(), 1u);
  EXPECT_NE(c.warnings[0].find("Hertz contact time"), std::string::npos) << c.warnings[0];
  s.fill.ratio = 0.02;  // few beads: only the set-up matters here
  const Simulation sim(s);
  ASSERT_EQ(sim.warnings().size(), 1u);
  EXPECT_EQ(sim.warnings()[0], c.warnings[0]);
}

TEST(Insertion, SameSeedSameBedOtherSeedOther) {
  const Scene s = read_scene(kScenes + "/quickstart.yaml");
  const auto a = insert_beads(s, {}), b = insert_beads(s, {});
  Scene t = s;
  t.seed = 2;
  const auto c = insert_beads(t, {});
  ASSERT_EQ(a.size(), b.size());
  bool same = true, differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    same = same && a[i].position == b[i].position && a[i].cls == b[i].cls;
    differs = differs || a[i].cls != c[i].cls;
  }
  EXPECT_TRUE(same);
  EXPECT_TRUE(differs);
}

TEST(Insertion, SideBySidePutsFirstClassOnTheLeft) {
  Scene s = read_scene(kScenes + "/quickstart.yaml");
  s.fill.initial = InitialState::SideBySide;
  const auto beads = insert_beads(s, {});
  double max_x0 = -1, min_x1 = 1;
  for (const auto& b : beads) {
    if (b.cls == 0) max_x0 = std::max(max_x0, b.position.x());
    else min_x1 = std::min(min_x1, b.position.x());
  }
  EXPECT_LT(max_x0, min_x1 + 0.003);  // split by a vertical plane (within the lattice jitter)
}

TEST(Insertion, DrumTooSmallIsRefused) {
  Scene s = read_scene(kScenes + "/quickstart.yaml");
  s.fill.ratio.reset();
  s.fill.counts = {100000, 100000};
  EXPECT_THROW(insert_beads(s, {}), InputError);
}

TEST(Settling, QuickstartBedSettlesWithSmallOverlapAndNoBeadOutside) {
  const Scene s = read_scene(kScenes + "/quickstart.yaml");
  Simulation sim(s);
  const auto r = sim.settle();
  ASSERT_FALSE(r.problem) << r.problem.message;
  EXPECT_TRUE(r.converged);
  const World& w = sim.world();
  // max_overlap_ratio is over the smaller bead's diameter; the small diameter is 2 mm.
  EXPECT_LT(w.diagnostics().max_overlap_ratio, 0.01);
  EXPECT_EQ(w.diagnostics().beads_lost, 0);
  const double R = 0.05, H = 0.0075;
  for (std::size_t i = 0; i < w.beads().size(); ++i) {
    const auto& x = w.beads().x[i];
    EXPECT_LT(std::hypot(x.x(), x.y()), R);
    EXPECT_LT(std::abs(x.z()), H);
  }
  EXPECT_TRUE(sim.rotating());
}

TEST(Settling, GravityRampGrowsGravityThenRestoresIt) {
  Scene s = read_scene(kScenes + "/quickstart.yaml");
  s.settling.gravity_ramp_s = 0.1;
  s.settling.min_time_s = 0.15;
  Simulation sim(s);
  for (int k = 0; k < 200; ++k) ASSERT_FALSE(sim.settle_step().result.problem);
  const double t = sim.world().time();
  EXPECT_NEAR(sim.world().settings().gravity_m_s2.y(), -9.81 * std::min(1.0, t / 0.1), 1e-12);
  EXPECT_LT(sim.world().settings().gravity_m_s2.y(), 0.0);
  const auto r = sim.settle();
  ASSERT_FALSE(r.problem) << r.problem.message;
  EXPECT_DOUBLE_EQ(sim.world().settings().gravity_m_s2.y(), -9.81);
}

// rotation.reset_wall_history: the bead-wall springs of the settled bed are dropped once, when
// the rotation starts (LIGGGHTS re-creating its wall fixes); the contacts themselves stay.
TEST(Rotation, ResetWallHistoryDropsTheWallSpringsAtTheStart) {
  const auto springs_at_start = [](bool reset, int* active) {
    Scene s = read_scene(kScenes + "/quickstart.yaml");
    s.rotation.reset_wall_history = reset;
    Simulation sim(s);
    for (int k = 0; k < 3000; ++k) EXPECT_FALSE(sim.settle_step().result.problem);
    sim.start_rotation();
    double sum = 0;
    *active = 0;
    for (const auto& slots : sim.world().wall_candidates().slots)
      for (const auto& slot : slots) {
        *active += slot.active;
        sum += slot.history.tangential_spring.norm() + slot.history.rolling_spring.norm();
      }
    return sum;
  };
  int kept_active = 0, reset_active = 0;
  EXPECT_GT(springs_at_start(false, &kept_active), 0.0);
  EXPECT_EQ(springs_at_start(true, &reset_active), 0.0);
  EXPECT_GT(reset_active, 100);
  EXPECT_EQ(reset_active, kept_active);
}

namespace {
// The quickstart's beads, few of them, in the shipped 300 mm drum with 8 long baffles, or with
// the baffle file replaced.
Scene shipped_8lb_scene(const std::string& baffles) {
  Scene s = read_scene(kScenes + "/quickstart.yaml");
  const std::string dir = std::string(TUMBLE_SOURCE_DIR) + "/assets/drum300/8LB/";
  s.drum.generate.reset();
  s.drum.files = DrumFiles{dir + "shell.stl", dir + "front.stl", dir + "rear.stl", baffles.empty() ? dir + "baffles.obj" : baffles, 0.001};
  s.fill.ratio.reset();
  s.fill.counts = {40, 20};
  return s;
}
}  // namespace

TEST(Baffles, ShippedBafflesAreExactHullsAndANonConvexOneIsNamedInAWarning) {
  {
    Simulation sim(shipped_8lb_scene(""));
    int hulls = 0;
    for (int b = 0; b < static_cast<int>(sim.world().wall_bodies().size()); ++b)
      if (sim.world().wall_bodies()[b].shape == WallShape::ConvexHull) {
        ++hulls;
        EXPECT_TRUE(sim.world().wall_exact_hull(b)) << sim.world().wall_bodies()[b].name;
      }
    EXPECT_EQ(hulls, 8);
    for (const auto& w : sim.warnings()) EXPECT_EQ(w.find("baffle"), std::string::npos) << w;
  }
  // An L-shaped baffle (two boxes side by side sharing a face, concave at the inner corner),
  // written as OBJ: loaded, taken through GJK, and named in the warning.
  const std::string path = std::string(::testing::TempDir()) + "/l_baffle.obj";
  {
    std::ofstream f(path);
    // Outline in x-y (mm): (140,-1) (150,-1) (150,1) (142,1) (142,10) (140,10), extruded over z in [-20, 20].
    const double xy[6][2] = {{140, -1}, {150, -1}, {150, 1}, {142, 1}, {142, 10}, {140, 10}};
    for (double z : {-20.0, 20.0})
      for (const auto& p : xy) f << "v " << p[0] << " " << p[1] << " " << z << "\n";
    f << "o l_baffle\n";
    for (int k = 0; k < 6; ++k) {  // side quads as two triangles; vertices 1-based
      const int a = k + 1, b = (k + 1) % 6 + 1, c = b + 6, d = a + 6;
      f << "f " << a << " " << b << " " << c << "\nf " << a << " " << c << " " << d << "\n";
    }
    f << "f 1 3 2\nf 1 4 3\nf 1 6 4\nf 4 6 5\n";        // bottom cap (z = -20)
    f << "f 7 8 9\nf 7 9 10\nf 7 10 12\nf 10 11 12\n";  // top cap (z = 20)
  }
  Simulation sim(shipped_8lb_scene(path));
  ASSERT_FALSE(sim.warnings().empty());
  const std::string& w = sim.warnings().back();  // the bodies' warnings come after the time step's
  EXPECT_NE(w.find("l_baffle"), std::string::npos) << w;
  EXPECT_NE(w.find("GJK"), std::string::npos) << w;
  int about_baffles = 0;
  for (const auto& x : sim.warnings()) about_baffles += x.find("baffle") != std::string::npos;
  EXPECT_EQ(about_baffles, 1);
  std::remove(path.c_str());
}

TEST(FromSnapshot, ARunStartsFromTheSnapshotsBeads) {
  // A bed settled for a while, written as a snapshot, is the start of a scene that names it:
  // the same classes, radii, places, velocities and spins (to the snapshot's printed digits).
  Scene s = read_scene(kScenes + "/quickstart.yaml");
  Simulation sim(s);
  for (int k = 0; k < 400; ++k) ASSERT_FALSE(sim.settle_step().result.problem);
  const Snapshot before = sim.snapshot(false);
  const std::string dir = std::string(::testing::TempDir());
  write_snapshot(before, dir + "/start.txt");
  std::string text;
  {
    std::ifstream in(kScenes + "/quickstart.yaml");
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  text.replace(text.find("include: paper-materials.yaml"), 29, "include: " + kScenes + "/paper-materials.yaml");
  const std::string fill = "fill: {ratio: 0.125, packing: 0.6, initial_state: mixed}";
  ASSERT_NE(text.find(fill), std::string::npos);
  text.replace(text.find(fill), fill.size(), "fill: {from_snapshot: start.txt}");
  {
    std::ofstream out(dir + "/from_snapshot.yaml");
    out << text;
  }
  const Scene t = read_scene(dir + "/from_snapshot.yaml");
  EXPECT_EQ(t.fill.counts, sim.counts());
  Simulation again(t);
  const BeadState& b = again.world().beads();
  ASSERT_EQ(b.size(), before.size());
  std::vector<std::int64_t> counted(t.classes.size(), 0);
  for (std::size_t n = 0; n < before.size(); ++n) {
    EXPECT_EQ(b.cls[n], before.cls[n]);
    EXPECT_EQ(b.radius[n], before.radius[n]);
    EXPECT_LT((b.x[n] - before.position[n]).norm(), 1e-12);
    EXPECT_LT((b.v[n] - before.velocity[n]).norm(), 2e-8 * (1e-3 + before.velocity[n].norm()));  // 9 digits
    EXPECT_LT((b.w[n] - before.spin[n]).norm(), 2e-8 * (1e-3 + before.spin[n].norm()));
    ++counted[b.cls[n]];
  }
  EXPECT_EQ(counted, sim.counts());
  EXPECT_GT(before.velocity[0].norm(), 0.0);  // the bed was still moving: velocities were carried
  std::remove((dir + "/start.txt").c_str());
  std::remove((dir + "/from_snapshot.yaml").c_str());
}

// The contact set found through Bullet equals a brute-force search at every step.
#include "TestWorlds.hpp"
#include "engine/CellGridPairFinder.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <random>
#include <set>

using namespace tumble;
using namespace tumble::test;

namespace {

// 3,000 beads of 1 to 1.5 mm radius in a 40 x 40 x 12 mm box (they may overlap).
void random_cloud(std::uint64_t seed, std::vector<Eigen::Vector3d>& x, std::vector<double>& r) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 3000; ++i) {
    x.emplace_back(0.02 * u(rng), 0.02 * u(rng), 0.006 * u(rng));
    r.push_back(1e-3 + 0.5e-3 * (0.5 + 0.5 * u(rng)));
  }
}

// A box of half-sizes hx, hy, hz (m) about the origin: a baffle plate.
TriangleMesh plate_mesh(double hx, double hy, double hz) {
  TriangleMesh plate;
  for (int k = 0; k < 8; ++k) plate.vertices.emplace_back(k & 1 ? hx : -hx, k & 2 ? hy : -hy, k & 4 ? hz : -hz);
  plate.triangles = box_mesh(1).triangles;
  return plate;
}

std::set<std::pair<int, int>> brute_force_pairs(const BeadState& b) {
  std::set<std::pair<int, int>> out;
  for (std::size_t i = 0; i < b.size(); ++i)
    for (std::size_t j = i + 1; j < b.size(); ++j) {
      const double r = b.radius[i] + b.radius[j];
      if ((b.x[i] - b.x[j]).squaredNorm() < r * r) out.emplace(static_cast<int>(i), static_cast<int>(j));
    }
  return out;
}

// Planes of the box [-a, a]^3 a bead touches, as (bead, face) pairs.
std::multiset<int> brute_force_box(const BeadState& b, double a) {
  std::multiset<int> out;
  for (std::size_t i = 0; i < b.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      if (b.x[i][k] + b.radius[i] > a) out.insert(static_cast<int>(i));
      if (b.x[i][k] - b.radius[i] < -a) out.insert(static_cast<int>(i));
    }
  return out;
}

}  // namespace

class ContactSet : public ::testing::TestWithParam<BeadPairMethod> {};

TEST_P(ContactSet, EqualsBruteForceOn2000MovingBeadsAtEveryStep) {
  const double a = 0.0135;  // box half-width: 2,000 beads of 1.8 to 2.0 mm on a jittered 2 mm lattice
  World w = make_world(2e-5, {0.3, 0.5, 0.01}, {0.3, 0.5, 0.01}, {}, {0, -9.81, 0}, GetParam());
  w.add_wall({"box", 1, false, WallShape::TriangleMesh}, box_mesh(a));
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1, 1);
  const double spacing = 2.0e-3;
  int id = 0;
  for (double x = -a + 1.3e-3; x < a - 1.3e-3 && id < 2000; x += spacing)
    for (double y = -a + 1.3e-3; y < a - 1.3e-3 && id < 2000; y += spacing)
      for (double z = -a + 1.3e-3; z < a - 1.3e-3 && id < 2000; z += spacing) {
        const double r = 0.9e-3 + 0.1e-3 * (0.5 + 0.5 * u(rng));  // 1.8 to 2.0 mm
        w.add_bead(bead(id++, r, {x + 2e-5 * u(rng), y + 2e-5 * u(rng), z + 2e-5 * u(rng)},
                        {0.3 * u(rng), 0.3 * u(rng), 0.3 * u(rng)}));
      }
  ASSERT_EQ(id, 2000);
  std::int64_t checked_pairs = 0, checked_walls = 0;
  for (int s = 0; s < 200; ++s) {
    const StepProblem p = w.step();
    ASSERT_FALSE(p) << p.message;
    const BeadState& b = w.beads();
    std::set<std::pair<int, int>> found;
    const auto& pl = w.bead_pairs();
    for (std::size_t k = 0; k < pl.size(); ++k)
      if (pl.touching[k]) found.insert(pl.pair[k]);
    const auto expected = brute_force_pairs(b);
    ASSERT_EQ(found, expected) << "step " << s;
    std::multiset<int> found_walls;
    const auto& wl = w.wall_candidates();
    for (std::size_t k = 0; k < wl.size(); ++k) {
      int active = 0;
      for (int u = 0; u < WallCandidateList::kSlots; ++u)
        if (wl.slots[k][u].active) {
          found_walls.insert(wl.pair[k].first);
          // the force stage reads only the first touching[k] slots: the active ones are those
          ASSERT_EQ(u, active) << "step " << s << ", candidate " << k;
          ++active;
        }
      ASSERT_EQ(wl.touching[k], active) << "step " << s << ", candidate " << k;
    }
    ASSERT_EQ(found_walls, brute_force_box(b, a)) << "step " << s;
    checked_pairs += static_cast<std::int64_t>(expected.size());
    checked_walls += static_cast<std::int64_t>(found_walls.size());
  }
  EXPECT_GT(checked_pairs, 200 * 100);  // the test saw many contacts
  EXPECT_GT(checked_walls, 200 * 10);
  EXPECT_GT(w.diagnostics().rebuilds, 3);  // and the lists were rebuilt during the run
}

INSTANTIATE_TEST_SUITE_P(BothPairFinders, ContactSet,
                         ::testing::Values(BeadPairMethod::BulletBroadphase, BeadPairMethod::CellGrid));

TEST(PairFinders, CellGridAndBulletBroadphaseGiveIdenticalCandidateLists) {
  std::vector<Eigen::Vector3d> x;
  std::vector<double> r;
  random_cloud(11, x, r);
  std::vector<std::pair<int, int>> pairs[2];
  WallCandidates walls[2];
  const BeadPairMethod methods[2] = {BeadPairMethod::BulletBroadphase, BeadPairMethod::CellGrid};
  for (int m = 0; m < 2; ++m) {
    ContactFinderSettings s;
    s.bead_pairs = methods[m];
    s.skin_m = 3e-4;
    BulletContactFinder f(s);
    f.add_wall(cylinder_mesh(0.021, 0.012, 64), WallShape::TriangleMesh);
    f.add_wall(box_mesh(0.0065), WallShape::TriangleMesh);
    f.rebuild(x, r, pairs[m], walls[m]);
  }
  EXPECT_GT(pairs[0].size(), 2000u);
  EXPECT_EQ(pairs[0], pairs[1]);
  EXPECT_EQ(walls[0].pair, walls[1].pair);
  EXPECT_EQ(walls[0].triangles, walls[1].triangles);
  EXPECT_EQ(walls[0].triangle_start, walls[1].triangle_start);
}

// The pair scan's grid takes its directions from the bed (engine/CellGridPairFinder.hpp,
// ScanLayout): its row along the shortest extent, its slowest direction along the longest,
// the directions of the beads' memory order. On beds long along each axis in turn, and on 1
// and 2 threads, the scan finds exactly the pairs of a brute-force search, in (i, j) order.
TEST(PairFinders, TheCellGridFindsEveryPairWhicheverWayTheBedLies) {
  const double extent[3][3] = {{0.04, 0.016, 0.006}, {0.006, 0.04, 0.016}, {0.016, 0.006, 0.04}};
  for (int shape = 0; shape < 3; ++shape) {
    std::mt19937_64 rng(40 + shape);
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    BeadState b;
    for (int i = 0; i < 1500; ++i) {
      b.x.emplace_back(extent[shape][0] * u(rng), extent[shape][1] * u(rng), extent[shape][2] * u(rng));
      b.radius.push_back(0.8e-3 + 0.4e-3 * (u(rng) + 0.5));
    }
    const double skin = 2e-4;
    const CellLayout order(b.x, b.radius, skin);
    const ScanLayout scan(order);
    const int longest = shape == 0 ? 0 : shape == 1 ? 1 : 2, shortest = shape == 0 ? 2 : shape == 1 ? 0 : 1;
    EXPECT_EQ(scan.axis[2], longest) << shape;
    EXPECT_EQ(scan.axis[0], shortest) << shape;
    EXPECT_EQ(order.order_axis[0], longest) << shape;
    // Brute force with the skin: every pair within r_i + r_j + skin.
    std::vector<std::pair<int, int>> expected;
    for (std::size_t i = 0; i < b.size(); ++i)
      for (std::size_t j = i + 1; j < b.size(); ++j) {
        const double reach = b.radius[i] + b.radius[j] + skin;
        if ((b.x[i] - b.x[j]).squaredNorm() < reach * reach) expected.emplace_back(static_cast<int>(i), static_cast<int>(j));
      }
    ASSERT_GT(expected.size(), 1000u) << shape;
    for (const int threads : {1, 2}) {
      omp_set_num_threads(threads);
      CellGridPairFinder grid;
      std::vector<std::pair<int, int>> found;
      grid.find(b.x, b.radius, skin, found);
      EXPECT_EQ(found, expected) << "bed " << shape << ", " << threads << " threads";
    }
  }
  omp_set_num_threads(2);
}

TEST(ContactSet, RotatingConvexBaffleContactsEqualExactDistanceAtEveryStep) {
  // A 2 mm x 40 mm x 40 mm plate through Bullet's GJK, turning at 60 rpm about z, in a cloud of
  // moving beads: the beads touching it at every step are exactly those whose centre is
  // within a radius of the plate (exact box distance in the plate's frame).
  const double hx = 1e-3, hy = 0.02, hz = 0.02;
  const TriangleMesh plate = plate_mesh(hx, hy, hz);
  World w = make_world(2e-5, {0.3, 0.5, 0.01}, {0.3, 0.5, 0.01}, {}, Eigen::Vector3d::Zero());
  w.add_wall({"baffle", 1, false, WallShape::ConvexHull}, plate);
  DrumMotion motion;
  motion.speed_rpm = 60;
  w.set_drum_motion(motion);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  int id = 0;
  for (double x = -0.012; x <= 0.012; x += 2.4e-3)
    for (double y = -0.018; y <= 0.018; y += 2.4e-3)
      for (double z = -0.018; z <= 0.018; z += 6e-3) {
        if (std::abs(x) < 2.3e-3) continue;  // start clear of the plate
        w.add_bead(bead(id++, 1e-3, {x, y, z}, {-0.4 * x / std::abs(x) * (0.5 + 0.5 * u(rng)), 0.1 * u(rng), 0.1 * u(rng)}));
      }
  std::int64_t touching = 0;
  for (int s = 0; s < 300; ++s) {
    const StepProblem p = w.step();
    ASSERT_FALSE(p) << p.message;
    const Eigen::Isometry3d to_body = motion.transform(w.time()).inverse();
    std::set<int> expected, found;
    const BeadState& b = w.beads();
    for (std::size_t i = 0; i < b.size(); ++i) {
      const Eigen::Vector3d q = to_body * b.x[i];
      const Eigen::Vector3d d(std::max(std::abs(q.x()) - hx, 0.0), std::max(std::abs(q.y()) - hy, 0.0),
                              std::max(std::abs(q.z()) - hz, 0.0));
      if (d.norm() < b.radius[i]) expected.insert(static_cast<int>(i));
    }
    const auto& wl = w.wall_candidates();
    for (std::size_t k = 0; k < wl.size(); ++k)
      if (wl.touching[k]) found.insert(wl.pair[k].first);
    ASSERT_EQ(found, expected) << "step " << s;
    touching += static_cast<std::int64_t>(found.size());
  }
  EXPECT_GT(touching, 300);  // beads did hit the plate
  EXPECT_GT(w.diagnostics().rebuilds, 5);
}

TEST(PairFinders, WallCandidatesAndTheirTrianglesDoNotDependOnTheThreadCount) {
  // The wall candidates are narrowed by threads into their own buffers and joined in
  // candidate order: the lists must not depend on how many threads split them. 3,000 beads
  // against a shell, a box and a convex plate (GJK): about 9,000 candidates.
  std::vector<Eigen::Vector3d> x;
  std::vector<double> r;
  random_cloud(12, x, r);
  const TriangleMesh plate = plate_mesh(1e-3, 0.015, 0.005);
  const int threads_before = omp_get_max_threads();
  std::vector<std::pair<int, int>> pairs[3];
  WallCandidates walls[3];
  const int threads[3] = {1, 2, 3};
  for (int t = 0; t < 3; ++t) {
    omp_set_num_threads(threads[t]);
    ContactFinderSettings s;
    s.bead_pairs = BeadPairMethod::CellGrid;
    s.skin_m = 3e-4;
    BulletContactFinder f(s);
    f.add_wall(cylinder_mesh(0.021, 0.012, 64), WallShape::TriangleMesh);
    f.add_wall(box_mesh(0.0065), WallShape::TriangleMesh);
    f.add_wall(plate, WallShape::ConvexHull);
    for (int rebuild = 0; rebuild < 2; ++rebuild) f.rebuild(x, r, pairs[t], walls[t]);  // the second uses the clearances
  }
  omp_set_num_threads(threads_before);
  EXPECT_GT(walls[0].pair.size(), 1000u);
  EXPECT_GT(walls[0].triangles.size(), 1000u);
  for (int t = 1; t < 3; ++t) {
    EXPECT_EQ(walls[t].pair, walls[0].pair) << threads[t] << " threads";
    EXPECT_EQ(walls[t].triangles, walls[0].triangles) << threads[t] << " threads";
    EXPECT_EQ(walls[t].triangle_start, walls[0].triangle_start) << threads[t] << " threads";
  }
}

// Rebuilds `kept` at these positions with every wall at pose, and checks its lists against
// those of a fresh finder (no clearance known); returns the fresh finder's wall candidates.
template <class AddWalls>
WallCandidates expect_lists_of_a_fresh_finder(BulletContactFinder& kept, const ContactFinderSettings& s,
                                              AddWalls&& add_walls, const Eigen::Isometry3d& pose,
                                              const std::vector<Eigen::Vector3d>& x, const std::vector<double>& r,
                                              int build) {
  BulletContactFinder fresh(s);
  add_walls(fresh);
  for (int b = 0; b < kept.wall_count(); ++b) {
    kept.set_wall_transform(b, pose);
    fresh.set_wall_transform(b, pose);
  }
  std::vector<std::pair<int, int>> pairs_kept, pairs_fresh;
  WallCandidates walls_kept, walls_fresh;
  kept.rebuild(x, r, pairs_kept, walls_kept);
  fresh.rebuild(x, r, pairs_fresh, walls_fresh);
  EXPECT_EQ(fresh.last_wall_queries().skipped, 0u);
  EXPECT_EQ(walls_kept.pair, walls_fresh.pair) << "build " << build;
  EXPECT_EQ(walls_kept.triangles, walls_fresh.triangles) << "build " << build;
  EXPECT_EQ(walls_kept.triangle_start, walls_fresh.triangle_start) << "build " << build;
  EXPECT_EQ(pairs_kept, pairs_fresh) << "build " << build;
  return walls_fresh;
}

TEST(PairFinders, BeadsCarriedRoundWithTheWallsAreNotQueriedAgain) {
  // A clearance holds in the wall body's own frame: a bead turning with the drum keeps its
  // distance to the shell and the baffle, however far both travel in the lab. So after the
  // first build only the beads within the look-ahead of a wall are queried again, even at
  // 0.3 rad (6 mm at the shell) a build; a bound counted in the lab (the bead's path plus the
  // most any wall point moved) would query every bead in every build. The lists still equal
  // a fresh finder's, and beads that then move in the drum's frame are queried again.
  std::vector<Eigen::Vector3d> x0;
  std::vector<double> r;
  random_cloud(13, x0, r);
  ContactFinderSettings s;
  s.bead_pairs = BeadPairMethod::CellGrid;
  s.skin_m = 3e-4;
  const TriangleMesh shell = cylinder_mesh(0.03, 0.012, 64), plate = plate_mesh(1e-3, 0.015, 0.005);
  const auto add_walls = [&](BulletContactFinder& f) {
    f.add_wall(shell, WallShape::TriangleMesh);
    f.add_wall(plate, WallShape::ConvexHull);
  };
  BulletContactFinder kept(s);
  add_walls(kept);
  std::vector<BulletContactFinder::WallQueries> queries;
  for (int build = 0; build < 6; ++build) {
    // (from build 4 on, every bead also moves 3 mm along z in the drum's frame: beyond the
    // look-ahead of 8 skins)
    const Eigen::Isometry3d pose(Eigen::AngleAxisd(0.3 * build, Eigen::Vector3d::UnitZ()));
    std::vector<Eigen::Vector3d> x = x0;
    for (auto& p : x) p = pose * (p + Eigen::Vector3d(0, 0, build >= 4 ? 3e-3 : 0));
    const WallCandidates walls = expect_lists_of_a_fresh_finder(kept, s, add_walls, pose, x, r, build);
    queries.push_back(kept.last_wall_queries());
    ASSERT_GT(walls.pair.size(), 50u);
  }
  EXPECT_EQ(queries[0].skipped, 0u);  // nothing known yet
  EXPECT_GT(queries[0].run, 3000u);   // every bead against the shell, and those near the plate
  for (int build = 1; build < 4; ++build) {
    SCOPED_TRACE("build " + std::to_string(build));
    EXPECT_GT(queries[build].skipped, 5 * queries[build].run);
    EXPECT_EQ(queries[build].run, queries[1].run);  // the same beads near the walls every build
  }
  EXPECT_GT(queries[4].run, 2 * queries[3].run);  // moved 3 mm (10 skins) in the drum's frame
}

TEST(PairFinders, WallClearancesGiveTheListsOfAFreshFinderWhileBeadsAndWallsMoveFar) {
  // A finder kept over many list builds skips the wall queries that its clearances rule out.
  // The skip must never change the lists: after each build they equal those of a fresh
  // finder (no clearance known) at the same positions. Beads drift by up to 3 skins between
  // builds (more than the rebuild rule allows, so a bound counted in builds would miss
  // contacts), a few jump across the cloud, the walls turn about an axis off their centre, and
  // the beads are put in a new order halfway through.
  std::vector<Eigen::Vector3d> x;
  std::vector<double> r;
  random_cloud(5, x, r);
  const double skin = 3e-4;
  ContactFinderSettings s;
  s.bead_pairs = BeadPairMethod::CellGrid;
  s.skin_m = skin;
  const TriangleMesh shell = cylinder_mesh(0.021, 0.012, 64), box = box_mesh(0.0065);
  const TriangleMesh plate = plate_mesh(1e-3, 0.015, 0.005);
  const auto add_walls = [&](BulletContactFinder& f) {
    f.add_wall(shell, WallShape::TriangleMesh);
    f.add_wall(box, WallShape::TriangleMesh);
    f.add_wall(plate, WallShape::ConvexHull);
  };
  BulletContactFinder kept(s);
  add_walls(kept);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1, 1);
  std::size_t skipped_builds_with_contacts = 0;
  for (int build = 0; build < 40; ++build) {
    const double angle = 0.02 * build;  // the walls turn about the z axis through (4, 0) mm
    Eigen::Isometry3d pose = Eigen::Translation3d(0.004, 0, 0) * Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()) *
                             Eigen::Translation3d(-0.004, 0, 0);
    if (build == 20) {  // a new bead order: reversed
      std::vector<int> order(x.size());
      for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(order.size() - 1 - k);
      std::reverse(x.begin(), x.end());
      std::reverse(r.begin(), r.end());
      kept.permute_beads(order);
    }
    const WallCandidates walls = expect_lists_of_a_fresh_finder(kept, s, add_walls, pose, x, r, build);
    if (::testing::Test::HasFailure()) return;
    if (!walls.pair.empty()) ++skipped_builds_with_contacts;
    // Drift: every bead up to 3 skins toward the axis's outside (toward the shell), 1 in 100
    // jumps anywhere in the cloud.
    for (std::size_t i = 0; i < x.size(); ++i) {
      const Eigen::Vector3d radial(x[i].x(), x[i].y(), 0);
      const double step = 3 * skin * (0.5 + 0.5 * u(rng));
      if (radial.norm() > 1e-9) x[i] += step * radial.normalized();
      x[i].z() += skin * u(rng);
      if (x[i].head<2>().norm() > 0.019) x[i].head<2>() *= 0.5;  // back inside the shell
      if (rng() % 100 == 0) x[i] = Eigen::Vector3d(0.02 * u(rng), 0.02 * u(rng), 0.006 * u(rng));
    }
  }
  EXPECT_EQ(skipped_builds_with_contacts, 40u);
}

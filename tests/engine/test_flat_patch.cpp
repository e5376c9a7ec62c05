// Flat patches of wall meshes (engine/FlatPatch.hpp): which edges are open, when the triangles
// near a bead are one plane, and that the plane gives the contacts the triangles give.
#include "TestWorlds.hpp"

#include "engine/BulletContactFinder.hpp"
#include "engine/FlatPatch.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace tumble;
using namespace tumble::test;

namespace {

// A drum end panel as the generator makes it: a fan of n triangles about a centre vertex
// (index n) in the plane z = z0, rim vertices 0 .. n-1 on the circle of radius r.
TriangleMesh fan_panel(double r, double z0, int n) {
  TriangleMesh m;
  m.name = "panel";
  for (int k = 0; k < n; ++k) m.vertices.emplace_back(r * std::cos(2 * M_PI * k / n), r * std::sin(2 * M_PI * k / n), z0);
  m.vertices.emplace_back(0, 0, z0);
  for (int k = 0; k < n; ++k) m.triangles.push_back({n, k, (k + 1) % n});
  return m;
}

// A square plate of side 2h, k x k cells of two triangles each, in a plane turned by `pose`
// (not aligned with any axis: its normal and offset carry rounding).
TriangleMesh tilted_plate(double h, int k, const Eigen::Isometry3d& pose) {
  TriangleMesh m;
  m.name = "plate";
  for (int j = 0; j <= k; ++j)
    for (int i = 0; i <= k; ++i) m.vertices.push_back(pose * Eigen::Vector3d(-h + 2 * h * i / k, -h + 2 * h * j / k, 0));
  for (int j = 0; j < k; ++j)
    for (int i = 0; i < k; ++i) {
      const int a = j * (k + 1) + i, b = a + 1, c = a + k + 1, d = c + 1;
      m.triangles.push_back({a, b, d});
      m.triangles.push_back({a, d, c});
    }
  return m;
}

std::vector<TrianglePrism> prisms_of(const TriangleMesh& m) {
  std::vector<TrianglePrism> p;
  for (const auto& t : m.triangles) p.push_back(triangle_prism(m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]));
  return p;
}

// Turned, and 0.1 m away from the drum (panel and shell) of the test below.
Eigen::Isometry3d some_pose() {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  pose.pretranslate(Eigen::Vector3d(0.101, -0.002, 0.0005));
  return pose;
}

}  // namespace

TEST(FlatPatch, PanelSpokesAreFlatAndItsRimIsOpen) {
  const int n = 128;
  const TriangleMesh panel = fan_panel(0.05, 0.0075, n);
  const std::vector<std::uint8_t> open = open_edge_masks(panel, prisms_of(panel));
  ASSERT_EQ(open.size(), static_cast<std::size_t>(n));
  // Triangle {centre, k, k+1}: edge 0 and edge 2 are spokes shared with a neighbour, edge 1 the rim.
  for (int k = 0; k < n; ++k) EXPECT_EQ(open[k], 0b010) << "triangle " << k;
}

TEST(FlatPatch, CreasesBoundariesAndFoldsAreOpen) {
  // A closed box: every cube edge is a crease, and each face's diagonal is flat.
  const TriangleMesh box = box_mesh(0.01);
  const std::vector<std::uint8_t> open = open_edge_masks(box, prisms_of(box));
  int open_count = 0;
  for (auto mask : open) open_count += (mask & 1) + (mask >> 1 & 1) + (mask >> 2 & 1);
  EXPECT_EQ(open_count, 24);  // 12 cube edges, two triangles each; the 6 diagonals flat
  // The shell: the diagonal of each facet is flat, the facets' seams and the rings are open.
  const TriangleMesh shell = cylinder_mesh(0.05, 0.015, 16);
  const std::vector<std::uint8_t> shell_open = open_edge_masks(shell, prisms_of(shell));
  for (std::size_t t = 0; t < shell_open.size(); ++t) EXPECT_EQ(__builtin_popcount(shell_open[t]), 2) << t;
  // Two coplanar triangles on the same side of their shared edge, one wound the other way (a
  // fold), and a shared edge whose neighbour bends out of the plane by 1 nm: both open.
  TriangleMesh fold;
  fold.vertices = {{0, 0, 0}, {1e-2, 0, 0}, {0, 1e-2, 0}, {5e-3, 5e-3, 0}};
  fold.triangles = {{0, 1, 2}, {1, 0, 3}};
  EXPECT_EQ(open_edge_masks(fold, prisms_of(fold)), (std::vector<std::uint8_t>{0b111, 0b111}));
  TriangleMesh bent = fold;
  bent.vertices[3] = {5e-3, -5e-3, 1e-9};
  EXPECT_EQ(open_edge_masks(bent, prisms_of(bent)), (std::vector<std::uint8_t>{0b111, 0b111}));
  bent.vertices[3] = {5e-3, -5e-3, 0};  // flat again: edge 0 of the first, edge 0 of the second
  EXPECT_EQ(open_edge_masks(bent, prisms_of(bent)), (std::vector<std::uint8_t>{0b110, 0b110}));
}

TEST(FlatPatch, APanelIsFlatAroundABeadUnlessItsRimIsWithinReach) {
  const TriangleMesh panel = fan_panel(0.05, 0.0, 128);
  const std::vector<TrianglePrism> prisms = prisms_of(panel);
  const std::vector<std::uint8_t> open = open_edge_masks(panel, prisms);
  const auto flat_at = [&](const Eigen::Vector3d& p, double reach) {
    std::vector<int> near;  // every triangle within reach, as the list build gives them
    for (int t = 0; t < static_cast<int>(panel.triangles.size()); ++t) {
      ClosestPoint cp;
      double d2;
      if (near_point(prisms[t], panel.vertices.data(), panel.triangles[t], p, reach, cp, d2) && d2 < reach * reach)
        near.push_back(t);
    }
    EXPECT_FALSE(near.empty());
    return flat_patch_around(panel, prisms, open, near.data(), static_cast<int>(near.size()), p, reach);
  };
  EXPECT_TRUE(flat_at({0.03, 0.004, 1e-3}, 1.5e-3));
  EXPECT_TRUE(flat_at({0.0, 0.0, 1e-3}, 1.5e-3));          // over the centre: 128 triangles, one plane
  // 2.5 mm in from rim vertex 0 and 1 mm off the plane: the rim 2.69 mm away.
  EXPECT_TRUE(flat_at({0.0475, 0.0, 1e-3}, 2.6e-3));
  EXPECT_FALSE(flat_at({0.0475, 0.0, 1e-3}, 2.8e-3));
  EXPECT_FALSE(flat_at({0.0, 0.0495, -1e-3}, 1.5e-3));      // by the rim, on the other side
}

TEST(FlatPatch, ThePlaneGivesTheTrianglesContactsToBeadsMovedWithinTheSkin) {
  // Two finders, with and without flat patches, over 4,000 beads near a panel, a tilted
  // plate and a shell; then each bead moved by up to the skin in a random direction. The
  // contacts (count, normal, point, overlap) must agree: to the bit over the panel, whose plane
  // is exact; within 1e-15 m over the tilted plate, whose triangles' planes differ in their last
  // bits. Overlaps up to 0.5 % of the radius plus the skin, as in a bed (the test below shows
  // where deeper ones part).
  const double skin = 1e-5;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const Eigen::Isometry3d pose = some_pose();
  const TriangleMesh panel = fan_panel(0.02, -0.006, 128);
  const TriangleMesh plate = tilted_plate(0.02, 9, pose);
  const TriangleMesh shell = cylinder_mesh(0.02, 0.012, 64);
  std::vector<Eigen::Vector3d> x;
  std::vector<double> r;
  for (int i = 0; i < 4000; ++i) {
    const double radius = 1e-3 + 0.5e-3 * (0.5 + 0.5 * u(rng));
    const double off = (u(rng) < 0 ? -1 : 1) * (0.995 * radius + (0.005 * radius + skin) * (0.5 + 0.5 * u(rng)));
    const Eigen::Vector3d p(0.021 * u(rng), 0.021 * u(rng), off);  // off the plane z = 0
    // Even beads by the panel's plane, odd ones by the plate's (z = 0 in the plate's own frame).
    x.push_back(i % 2 ? Eigen::Vector3d(pose * p) : Eigen::Vector3d(p + Eigen::Vector3d(0, 0, -0.006)));
    r.push_back(radius);
  }
  WallCandidates lists[2];
  std::vector<std::pair<int, int>> pairs;
  std::vector<std::unique_ptr<BulletContactFinder>> finders;
  for (int k = 0; k < 2; ++k) {
    ContactFinderSettings s;
    s.skin_m = skin;
    s.flat_patches = k == 0;
    finders.push_back(std::make_unique<BulletContactFinder>(s));
    for (const TriangleMesh* m : {&panel, &plate, &shell}) finders[k]->add_wall(*m, WallShape::TriangleMesh);
    finders[k]->rebuild(x, r, pairs, lists[k]);
  }
  ASSERT_EQ(lists[0].pair, lists[1].pair);
  int flat[3] = {0, 0, 0};  // per body
  for (std::size_t c = 0; c < lists[0].pair.size(); ++c) {
    const int first = lists[0].triangle_start[c], count = lists[0].triangle_start[c + 1] - first;
    if (count == 1 && is_flat_patch_entry(lists[0].triangles[first])) ++flat[lists[0].pair[c].second];
  }
  for (int e : lists[1].triangles) ASSERT_FALSE(is_flat_patch_entry(e));
  EXPECT_GT(flat[0], 1000) << "panel candidates kept as a plane";
  EXPECT_GT(flat[1], 1000) << "plate candidates kept as a plane";

  int touching[2] = {0, 0}, bit_equal = 0;
  for (int trial = 0; trial < 3; ++trial)
    for (std::size_t c = 0; c < lists[0].pair.size(); ++c) {
      const auto [bead, body] = lists[0].pair[c];
      Eigen::Vector3d step(u(rng), u(rng), u(rng));
      const Eigen::Vector3d moved = x[bead] + (0.999 * skin * std::abs(u(rng)) / step.norm()) * step;
      WallHits hits[2];
      for (int k = 0; k < 2; ++k) {
        const int first = lists[k].triangle_start[c];
        finders[k]->wall_contacts(body, moved, r[bead], lists[k].triangles.data() + first,
                                  lists[k].triangle_start[c + 1] - first, hits[k]);
      }
      ASSERT_EQ(hits[0].count, hits[1].count) << "bead " << bead << " body " << body;
      for (int h = 0; h < hits[0].count; ++h) {
        const WallHit &a = hits[0].hit[h], &b = hits[1].hit[h];
        ++touching[body == 0 ? 0 : 1];
        if (body == 0) {
          bit_equal += a.normal == b.normal && a.point == b.point && a.overlap == b.overlap;
        } else {
          EXPECT_LT((a.normal - b.normal).norm(), 1e-12);
          EXPECT_LT((a.point - b.point).norm(), 1e-15);
          EXPECT_NEAR(a.overlap, b.overlap, 1e-15);
        }
      }
    }
  EXPECT_GT(touching[0], 1000);
  EXPECT_GT(touching[1], 1000);
  EXPECT_EQ(bit_equal, touching[0]) << "panel contacts equal to the bit";
}

TEST(FlatPatch, ABeadPressedDeepIntoAPanelGetsOneContactEitherWay) {
  // 40 % of its radius into the panel at 5 mm from the axis, where the fan's triangles are
  // 0.25 mm wide. The closest points of the triangles further along the fan lie on their flat
  // spokes and tilt by more than the merge angle (15 deg): kept, they were extra contacts of
  // one flat surface (until 20 December). The plane gives the one contact, and so do the
  // triangles, which now drop a closest point on flat edges that the centre does not project onto.
  const TriangleMesh panel = fan_panel(0.05, 0.0, 128);
  const double radius = 1e-3;
  const std::vector<Eigen::Vector3d> x = {{0.005, 0.0004, 0.6 * radius}};
  const std::vector<double> r = {radius};
  for (int k = 0; k < 2; ++k) {
    ContactFinderSettings s;
    s.skin_m = 1e-4;
    s.flat_patches = k == 0;
    BulletContactFinder f(s);
    f.add_wall(panel, WallShape::TriangleMesh);
    std::vector<std::pair<int, int>> pairs;
    WallCandidates lists;
    f.rebuild(x, r, pairs, lists);
    ASSERT_EQ(lists.pair.size(), 1u);
    EXPECT_EQ(lists.triangles.size() == 1 && is_flat_patch_entry(lists.triangles[0]), k == 0);
    for (const bool cached : {true, false}) {  // the list's triangles, and a search of the whole body
      WallHits hits;
      if (cached)
        f.wall_contacts(0, x[0], radius, lists.triangles.data(), static_cast<int>(lists.triangles.size()), hits);
      else
        f.wall_contacts(0, x[0], radius, 0.0, hits);
      ASSERT_EQ(hits.count, 1) << (k == 0 ? "plane" : "triangles") << (cached ? ", cached" : ", whole body");
      EXPECT_EQ(hits.hit[0].normal, Eigen::Vector3d(0, 0, 1));
      EXPECT_DOUBLE_EQ(hits.hit[0].overlap, 0.4 * radius);
    }
  }
}

TEST(FlatPatch, ContactsAtABoundaryOfAFlatPlateAreKept) {
  // A flat square plate of 4 x 4 cells (every inner edge flat): a bead beyond its corner
  // touches the corner vertex, one beyond a side touches that open edge, each once, along the
  // line from the point to the centre; one over the middle of a cell touches the face.
  const double h = 0.01;
  const TriangleMesh plate = tilted_plate(h, 4, Eigen::Isometry3d::Identity());
  ContactFinderSettings s;
  s.flat_patches = false;  // the triangles' own path
  BulletContactFinder f(s);
  f.add_wall(plate, WallShape::TriangleMesh);
  const double radius = 1e-3;
  struct Case {
    Eigen::Vector3d centre, point;
  } cases[] = {{{h + 3e-4, h + 3e-4, 5e-4}, {h, h, 0}},             // beyond the corner
               {{0.003, -h - 4e-4, 6e-4}, {0.003, -h, 0}},          // beyond a side
               {{0.0013, 0.0012, 9e-4}, {0.0013, 0.0012, 0}},       // over a cell
               {{0.0, 0.0, -8e-4}, {0.0, 0.0, 0}},                  // over an inner vertex, below
               {{0.005, 0.0025, 7e-4}, {0.005, 0.0025, 0}}};        // over an inner edge
  for (const Case& c : cases) {
    WallHits hits;
    f.wall_contacts(0, c.centre, radius, 0.0, hits);
    ASSERT_EQ(hits.count, 1) << c.centre.transpose();
    EXPECT_LT((hits.hit[0].point - c.point).norm(), 1e-15) << c.centre.transpose();
    EXPECT_NEAR(hits.hit[0].overlap, radius - (c.centre - c.point).norm(), 1e-15);
    EXPECT_LT((hits.hit[0].normal - (c.centre - c.point).normalized()).norm(), 1e-12);
  }
  // Over the inner edges of a tilted plate, where rounding can put a point outside both
  // triangles' prisms: each of 2,000 centres along them still gets its one contact.
  const Eigen::Isometry3d pose = some_pose();
  const TriangleMesh tilted = tilted_plate(h, 4, pose);
  BulletContactFinder g(s);
  g.add_wall(tilted, WallShape::TriangleMesh);
  const Eigen::Vector3d n = pose.linear() * Eigen::Vector3d::UnitZ();
  for (int k = 0; k < 2000; ++k) {
    const double t = (k + 0.5) / 2000;
    // Alternately along the middle cell row's diagonal and along the shared side x = 0.
    const Eigen::Vector3d on_edge = k % 2 ? pose * Eigen::Vector3d(-0.005 + 0.005 * t, -0.005 + 0.005 * t, 0)
                                          : pose * Eigen::Vector3d(0.0, -h + 2 * h * t, 0);
    WallHits hits;
    g.wall_contacts(0, on_edge + 9e-4 * n, radius, 0.0, hits);
    ASSERT_EQ(hits.count, 1) << "centre " << k;
    EXPECT_NEAR(hits.hit[0].overlap, 1e-4, 1e-15) << "centre " << k;
  }
}

TEST(FlatPatch, ACentreOnTheNormalThroughAnEdgePointIsOnItDespiteRounding) {
  // The rule that drops a closest point on flat edges when the centre does not project onto
  // it (off_the_normal) must keep the point when the centre does: on a tilted plate's inner
  // edges neither triangle need find the point inside its face. 20,000 centres on the normals
  // through points of the edges of turned plates, at 0.05 to 0.95 mm: none is off; centres
  // 1e-6 of the distance aside (a millionth of a radian) all are. (Found as d2 - along^2,
  // the offset was rounding of d2's last bits: 7,358 of the 20,000 were off.)
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int off = 0, aside_kept = 0;
  for (int k = 0; k < 20000; ++k) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.rotate(Eigen::AngleAxisd(3 * u(rng), Eigen::Vector3d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5).normalized()));
    pose.pretranslate(Eigen::Vector3d(0.3 * u(rng) - 0.15, 0.3 * u(rng) - 0.15, 0.05 * u(rng)));
    const TriangleMesh plate = tilted_plate(0.01, 2, pose);
    const std::vector<TrianglePrism> prisms = prisms_of(plate);
    const int tri = static_cast<int>(u(rng) * 7.999);
    const TrianglePrism& prism = prisms[tri];
    const auto& t = plate.triangles[tri];
    const double s = u(rng);
    const Eigen::Vector3d point = plate.vertices[t[0]] + s * (plate.vertices[t[1]] - plate.vertices[t[0]]);
    const double height = 5e-5 + 9e-4 * u(rng);
    const Eigen::Vector3d centre = point + height * prism.normal;
    const Eigen::Vector3d v = centre - point;
    off += off_the_normal(v, prism.normal, v.squaredNorm());
    const Eigen::Vector3d in_plane = (plate.vertices[t[1]] - plate.vertices[t[0]]).normalized();
    const Eigen::Vector3d w = v + 1e-6 * height * in_plane;
    aside_kept += !off_the_normal(w, prism.normal, w.squaredNorm());
  }
  EXPECT_EQ(off, 0);
  EXPECT_EQ(aside_kept, 0);
}

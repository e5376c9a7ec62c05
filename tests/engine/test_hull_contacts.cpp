// Convex hull bodies (baffles): the exact closest point over the hull's faces
// (contact/ConvexHull.hpp) against Bullet's GJK/EPA, bead-sized spheres around and inside
// plates, a tilted box and an octahedron; and the hulls that must fall back to GJK.
#include "TestWorlds.hpp"
#include "contact/ConvexHull.hpp"
#include "engine/BulletContactFinder.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <random>

using namespace tumble;
using namespace tumble::test;

namespace {

// A plate like a baffle: half-sizes hx, hy, hz (m), box_mesh's triangles.
TriangleMesh plate(double hx, double hy, double hz) {
  TriangleMesh m = box_mesh(1);
  for (auto& v : m.vertices) v = Eigen::Vector3d(v.x() * hx, v.y() * hy, v.z() * hz);
  return m;
}

TriangleMesh tilted_box() {
  TriangleMesh m = plate(4e-3, 1.5e-3, 6e-3);
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized())).toRotationMatrix();
  for (auto& v : m.vertices) v = r * v + Eigen::Vector3d(1e-3, -2e-3, 0.5e-3);
  return m;
}

TriangleMesh octahedron(double a) {
  TriangleMesh m;
  m.name = "octahedron";
  m.vertices = {{a, 0, 0}, {-a, 0, 0}, {0, a, 0}, {0, -a, 0}, {0, 0, a}, {0, 0, -a}};
  m.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  return m;
}

std::vector<TrianglePrism> prisms_of(const TriangleMesh& m) {
  std::vector<TrianglePrism> p;
  for (const auto& t : m.triangles) p.push_back(triangle_prism(m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]));
  return p;
}

struct Finders {
  BulletContactFinder exact{ContactFinderSettings{}};
  BulletContactFinder gjk{[] {
    ContactFinderSettings s;
    s.exact_hulls = false;
    return s;
  }()};
  explicit Finders(const TriangleMesh& m, const Eigen::Isometry3d& pose) {
    for (auto* f : {&exact, &gjk}) {
      f->add_wall(m, WallShape::ConvexHull);
      f->set_wall_transform(0, pose);
    }
  }
};

// Spheres of 1 to 1.5 mm radius at random centres in the body's box grown by 2.5 mm; every
// contact (gap below max_gap) found by one must be found by the other, with the same overlap,
// normal and point. Returns how many touched.
int compare_with_gjk(const TriangleMesh& m, const Eigen::Isometry3d& pose, unsigned seed) {
  Finders f(m, pose);
  Eigen::Vector3d lo = m.vertices[0], hi = m.vertices[0];
  for (const auto& v : m.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1), rad(1e-3, 1.5e-3);
  const double max_gap = 3e-4;
  int touching = 0, inside = 0;
  struct Worst {
    double overlap = 0, point = 0, angle = 0;
  } worst_outside, worst_inside;
  for (int k = 0; k < 4000; ++k) {
    Eigen::Vector3d c;
    for (int a = 0; a < 3; ++a) c[a] = lo[a] - 2.5e-3 + u(rng) * (hi[a] - lo[a] + 5e-3);
    const Eigen::Vector3d centre = pose * c;
    const double r = rad(rng);
    WallHits e, g;
    f.exact.wall_contacts(0, centre, r, max_gap, e);
    f.gjk.wall_contacts(0, centre, r, max_gap, g);
    if (e.count != g.count) {
      // Only at the edge of the gap band may the two disagree.
      const double overlap = e.count ? e.hit[0].overlap : g.hit[0].overlap;
      EXPECT_NEAR(overlap, -max_gap, 1e-9) << "sample " << k;
      continue;
    }
    if (e.count == 0) continue;
    EXPECT_EQ(e.count, 1);
    EXPECT_NEAR(e.hit[0].normal.norm(), 1, 1e-12);
    const bool in = e.hit[0].overlap > r;
    Worst& w = in ? worst_inside : worst_outside;
    w.overlap = std::max(w.overlap, std::abs(e.hit[0].overlap - g.hit[0].overlap));
    w.point = std::max(w.point, (e.hit[0].point - g.hit[0].point).norm());
    w.angle = std::max(w.angle, std::acos(std::min(1.0, e.hit[0].normal.dot(g.hit[0].normal))));
    touching += e.hit[0].overlap > 0;
    inside += in;
  }
  for (const Worst* w : {&worst_outside, &worst_inside})
    std::printf("%s: overlap %.3g m, point %.3g m, normal %.3g rad\n", w == &worst_inside ? "inside" : "outside",
                w->overlap, w->point, w->angle);
  EXPECT_GT(inside, 0) << "no centre inside the body: EPA's side untested";
  // What GJK and EPA reach with their tolerances (the exact side is exact): outside, the
  // same point to the last bits and GJK's normal within 3.4e-7 rad; inside, EPA's depth within
  // 2e-10 m and its point within 5.4e-7 m (measured on these bodies, 16 December).
  EXPECT_LT(worst_outside.overlap, 1e-12);
  EXPECT_LT(worst_outside.point, 1e-12);
  EXPECT_LT(worst_outside.angle, 1e-6);
  EXPECT_LT(worst_inside.overlap, 1e-9);
  EXPECT_LT(worst_inside.point, 2e-6);
  EXPECT_LT(worst_inside.angle, 1e-6);
  return touching;
}

}  // namespace

TEST(HullContacts, ExactClosestPointAgreesWithGjkAroundABafflePlate) {
  const TriangleMesh m = plate(1e-3, 20e-3, 21e-3);  // 2 mm thick, like the paper drum's baffles
  const Eigen::Isometry3d pose(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) * Eigen::Translation3d(0.1, 0.02, 0));
  EXPECT_GT(compare_with_gjk(m, pose, 1), 300);
}

TEST(HullContacts, ExactClosestPointAgreesWithGjkAroundATiltedBoxAndAnOctahedron) {
  EXPECT_GT(compare_with_gjk(tilted_box(), Eigen::Isometry3d::Identity(), 2), 300);
  EXPECT_GT(compare_with_gjk(octahedron(5e-3), Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.01)), 3), 300);
}

TEST(HullContacts, PerStepQueryIsTheExactOne) {
  Finders f(plate(1e-3, 20e-3, 21e-3), Eigen::Isometry3d::Identity());
  for (double x : {1.9e-3, 1.5e-3, 0.5e-3}) {
    WallHits a, b;
    f.exact.wall_contacts(0, {x, 0.003, 0.0}, 1e-3, 0.0, a);
    f.exact.wall_contacts(0, {x, 0.003, 0.0}, 1e-3, nullptr, 0, b);
    ASSERT_EQ(a.count, 1);
    ASSERT_EQ(b.count, 1);
    EXPECT_EQ(a.hit[0].overlap, b.hit[0].overlap);
    EXPECT_NEAR(a.hit[0].overlap, 1e-3 - (x - 1e-3), 1e-15);
    EXPECT_EQ(a.hit[0].normal, Eigen::Vector3d(1, 0, 0));
  }
}

TEST(HullContacts, OnlyClosedConvexHullsAreTakenExactly) {
  TriangleMesh box = plate(1e-3, 2e-3, 3e-3);
  std::vector<TrianglePrism> p = prisms_of(box);
  EXPECT_TRUE(orient_closed_convex(box.vertices, box.triangles, p));
  for (std::size_t f = 0; f < p.size(); ++f)  // outwards: the centre is behind every face
    EXPECT_LT(p[f].normal.dot(Eigen::Vector3d::Zero()) - p[f].offset, 0) << f;

  TriangleMesh dented = box;  // one corner pushed inwards: not convex
  dented.vertices[0] *= 0.5;
  p = prisms_of(dented);
  EXPECT_FALSE(orient_closed_convex(dented.vertices, dented.triangles, p));

  TriangleMesh open = box;  // two triangles missing: not closed
  open.triangles.resize(10);
  p = prisms_of(open);
  EXPECT_FALSE(orient_closed_convex(open.vertices, open.triangles, p));

  TriangleMesh flat = plate(1e-3, 2e-3, 0);  // no volume
  p = prisms_of(flat);
  EXPECT_FALSE(orient_closed_convex(flat.vertices, flat.triangles, p));

  // A dented hull goes through GJK in both finders: the same bits.
  Finders f(dented, Eigen::Isometry3d::Identity());
  int found = 0;
  for (double x = -3e-3; x <= 3e-3; x += 2.5e-4) {
    WallHits a, b;
    f.exact.wall_contacts(0, {x, 1e-3, 0.5e-3}, 1.2e-3, 2e-4, a);
    f.gjk.wall_contacts(0, {x, 1e-3, 0.5e-3}, 1.2e-3, 2e-4, b);
    ASSERT_EQ(a.count, b.count);
    for (int h = 0; h < a.count; ++h) EXPECT_EQ(a.hit[h].overlap, b.hit[h].overlap);
    found += a.count;
  }
  EXPECT_GT(found, 5);
}

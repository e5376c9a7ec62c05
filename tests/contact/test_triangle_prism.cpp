// The prism test (TriangleGeometry.hpp) lets the wall search skip Ericson's closest point: it
// must decide "out of reach" only where Ericson's distance is at least the reach, bound the
// distance from below, and over the face give Ericson's point.
#include "contact/TriangleGeometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace tumble;

namespace {

struct Counts {
  int out = 0, face = 0, edge = 0;
};

// Triangles like a drum's: long thin fan triangles of an end panel and shell facets, some
// 0.05-0.15 m from the origin, with points a few millimetres around them.
Counts check_many(std::uint32_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Counts counts;
  for (int tri = 0; tri < 400; ++tri) {
    const double scale = tri % 2 ? 0.15 : 0.004;
    const Eigen::Vector3d centre = 0.1 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const Eigen::Vector3d a = centre + scale * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const Eigen::Vector3d b = centre + scale * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const Eigen::Vector3d c = a + 0.02 * (b - a) + 0.003 * Eigen::Vector3d(u(rng), u(rng), u(rng));  // thin
    const TrianglePrism prism = triangle_prism(a, b, c);
    EXPECT_TRUE(prism.valid);
    for (int k = 0; k < 200; ++k) {
      const double reach = 0.0005 + 0.001 * (u(rng) + 1);
      // A point near the triangle; every fourth one at the reach from it, to the last bits.
      Eigen::Vector3d p = (a + b + c) / 3 + 0.5 * (b - a) * u(rng) + 0.5 * (c - a) * u(rng) +
                          0.003 * Eigen::Vector3d(u(rng), u(rng), u(rng));
      if (k % 4 == 0) {
        const ClosestPoint on = closest_point_on_triangle(p, a, b, c);
        const Eigen::Vector3d dir = (p - on.point).normalized();
        if (dir.allFinite()) p = on.point + reach * (1 + 1e-15 * u(rng)) * dir;
      }
      const ClosestPoint ericson = closest_point_on_triangle(p, a, b, c);
      const double d2 = (p - ericson.point).squaredNorm();
      const PrismSide side = prism_side(prism, p, reach);
      // (Ericson's point itself is off by 1e-13 m on the thin triangles, see below.)
      EXPECT_LE(std::sqrt(side.bound2), std::sqrt(d2) + 1e-12) << "the bound is above the distance";
      switch (side.kind) {
        case PrismSide::Kind::OutOfReach:
          ++counts.out;
          EXPECT_GE(d2, reach * reach) << "ruled out a triangle within reach";
          break;
        case PrismSide::Kind::OverFace: {
          ++counts.face;
          const Eigen::Vector3d projection = p - side.plane_distance * prism.normal;
          // Ericson's barycentric weights lose a few bits on thin triangles 0.15 m long
          // (above 1e-13 m seen); the projection does not. 1 pm is far below any overlap.
          EXPECT_LT((projection - ericson.point).norm(), 1e-12) << "over the face, not Ericson's point";
          EXPECT_NEAR(std::abs(side.plane_distance), std::sqrt(d2), 1e-12);
          break;
        }
        case PrismSide::Kind::NearEdge:
          ++counts.edge;
          EXPECT_NE(ericson.feature, TriangleFeature::Face) << "near an edge, but Ericson finds the face";
          break;
      }
    }
  }
  return counts;
}

}  // namespace

TEST(TrianglePrism, DecidesAsEricsonAndBoundsTheDistanceOnDrumLikeTriangles) {
  const Counts c = check_many(7);
  // Each outcome occurs often, so every branch above was checked.
  EXPECT_GT(c.out, 5000);
  EXPECT_GT(c.face, 5000);
  EXPECT_GT(c.edge, 5000);
}

TEST(TrianglePrism, ADegenerateTriangleRulesNothingOutAndHasNoFace) {
  const Eigen::Vector3d a(0, 0, 0), b(1e-3, 0, 0), c(2e-3, 0, 0);  // collinear
  const TrianglePrism prism = triangle_prism(a, b, c);
  EXPECT_FALSE(prism.valid);
  const PrismSide far = prism_side(prism, Eigen::Vector3d(0, 1.0, 0), 1e-3);
  EXPECT_EQ(far.kind, PrismSide::Kind::NearEdge);
  EXPECT_EQ(far.bound2, 0.0);
}

TEST(TrianglePrism, EdgeNormalsPointOutOfTheTriangle) {
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  const TrianglePrism prism = triangle_prism(a, b, c);
  const Eigen::Vector3d inside(0.2, 0.2, 0.5);
  for (int e = 0; e < 3; ++e) EXPECT_LT(prism.edge_normal[e].dot(inside) - prism.edge_offset[e], 0) << "edge " << e;
  EXPECT_EQ(prism_side(prism, inside, 1.0).kind, PrismSide::Kind::OverFace);
  EXPECT_NEAR(prism_side(prism, inside, 1.0).plane_distance, 0.5, 1e-15);
  EXPECT_EQ(prism_side(prism, Eigen::Vector3d(0.5, -0.1, 0.0), 1.0).kind, PrismSide::Kind::NearEdge);
  EXPECT_EQ(prism_side(prism, Eigen::Vector3d(0.5, -2.0, 0.0), 1.0).kind, PrismSide::Kind::OutOfReach);
}

#pragma once
// Closest point on a triangle to a point, with the feature (face, edge, vertex) it lies on.
// Ericson, Real-Time Collision Detection, 5.1.5 (Voronoi regions of a triangle).
// And a triangle's prism (its plane and the three planes through its edges, perpendicular to
// it), found once per mesh: four dot products tell whether a point is certainly out of reach,
// over the face (closest point: its projection), or near an edge or vertex (Ericson).
#include "contact/Lanes.hpp"  // TUMBLE_INLINE

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>

namespace tumble {

enum class TriangleFeature { Face, Edge01, Edge12, Edge20, Vertex0, Vertex1, Vertex2 };

struct ClosestPoint {
  Eigen::Vector3d point;
  TriangleFeature feature;
};

// Forced inline: a step runs it for every cached triangle of every wall candidate.
TUMBLE_INLINE ClosestPoint closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                                     const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return {a, TriangleFeature::Vertex0};
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return {b, TriangleFeature::Vertex1};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return {a + ab * (d1 / (d1 - d3)), TriangleFeature::Edge01};
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return {c, TriangleFeature::Vertex2};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return {a + ac * (d2 / (d2 - d6)), TriangleFeature::Edge20};
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return {b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))), TriangleFeature::Edge12};
  const double denom = 1.0 / (va + vb + vc);
  return {a + ab * (vb * denom) + ac * (vc * denom), TriangleFeature::Face};
}

// A triangle's plane (unit normal n, offset: n . x = offset on it) and its edge planes (unit
// in-plane normals pointing out of the triangle; edge 0 is v0 v1, 1 is v1 v2, 2 is v2 v0). A
// degenerate triangle (no area) is not `valid`: it rules nothing out and has no face.
struct TrianglePrism {
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  double offset = 0;  // m
  Eigen::Vector3d edge_normal[3] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  double edge_offset[3] = {0, 0, 0};  // m
  bool valid = false;
};

inline TrianglePrism triangle_prism(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  TrianglePrism t;
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double len = n.norm();
  if (!(len > 0)) return t;
  t.normal = n / len;
  t.offset = t.normal.dot(a);
  const Eigen::Vector3d* v[3] = {&a, &b, &c};
  for (int e = 0; e < 3; ++e) {
    const Eigen::Vector3d m = (*v[(e + 1) % 3] - *v[e]).cross(t.normal);
    const double m_len = m.norm();
    if (!(m_len > 0)) return TrianglePrism{};
    t.edge_normal[e] = m / m_len;
    t.edge_offset[e] = t.edge_normal[e].dot(*v[e]);
  }
  t.valid = true;
  return t;
}

// Where a point stands against a prism, for a reach (m).
struct PrismSide {
  enum class Kind { OutOfReach, OverFace, NearEdge };
  Kind kind;
  double plane_distance;  // m, signed, along the normal (OverFace: the closest point is p - d n)
  double bound2;          // m^2, a lower bound of the squared distance to the triangle
};

// OutOfReach: p is certainly further than reach from the triangle (the bound, with a margin of
// 1e-8 of the reach plus 1 pm for the rounding of both this and closest_point_on_triangle, whose
// barycentric weights are off by 1e-13 m on thin 0.15 m triangles; so a caller that skips these
// decides as one that tests them all). OverFace: p projects inside
// the triangle. NearEdge: anything else, including a degenerate triangle (use Ericson).
// The same, with p's signed distance d from the (valid) triangle's plane already known.
TUMBLE_INLINE PrismSide prism_side_at(const TrianglePrism& t, const Eigen::Vector3d& p, double d, double reach) {
  double out = 0;  // the furthest distance outside an edge plane, 0 inside all three
  for (int e = 0; e < 3; ++e) out = std::max(out, t.edge_normal[e].dot(p) - t.edge_offset[e]);
  const double bound2 = d * d + out * out;
  const double limit = reach * (1 + 1e-8) + 1e-12;
  if (bound2 > limit * limit) return {PrismSide::Kind::OutOfReach, d, bound2};
  return {out > 0 ? PrismSide::Kind::NearEdge : PrismSide::Kind::OverFace, d, bound2};
}
TUMBLE_INLINE PrismSide prism_side(const TrianglePrism& t, const Eigen::Vector3d& p, double reach) {
  if (!t.valid) return {PrismSide::Kind::NearEdge, 0.0, 0.0};
  return prism_side_at(t, p, t.normal.dot(p) - t.offset, reach);
}

// The closest point of a triangle (vertex indices tri into vertices, its prism t) to p, unless
// it is certainly out of reach: over the face it is the projection on the plane, near an edge or
// vertex Ericson's. Returns false when out of reach; d2 is then a lower bound of the squared
// distance.
TUMBLE_INLINE bool near_point(const PrismSide& side, const TrianglePrism& t, const Eigen::Vector3d* vertices,
                              const std::array<int, 3>& tri, const Eigen::Vector3d& p, ClosestPoint& cp, double& d2) {
  switch (side.kind) {
    case PrismSide::Kind::OutOfReach: d2 = side.bound2; return false;
    case PrismSide::Kind::OverFace:
      cp = {p - side.plane_distance * t.normal, TriangleFeature::Face};
      d2 = side.plane_distance * side.plane_distance;
      return true;
    case PrismSide::Kind::NearEdge: break;
  }
  cp = closest_point_on_triangle(p, vertices[tri[0]], vertices[tri[1]], vertices[tri[2]]);
  d2 = (p - cp.point).squaredNorm();
  return true;
}
TUMBLE_INLINE bool near_point(const TrianglePrism& t, const Eigen::Vector3d* vertices, const std::array<int, 3>& tri,
                              const Eigen::Vector3d& p, double reach, ClosestPoint& cp, double& d2) {
  return near_point(prism_side(t, p, reach), t, vertices, tri, p, cp, d2);
}

}  // namespace tumble

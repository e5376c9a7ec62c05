#pragma once
// A point against a closed convex polyhedron given by its triangles (a baffle), exactly and in
// double precision, from the triangles' prisms (TriangleGeometry.hpp):
// - outside, the closest boundary point is the nearest point over the faces whose plane has the
//   point on its outer side (a convex body's nearest face always does);
// - inside (or on it), it is the projection on the nearest face plane, the penetration a
//   sphere's EPA would find.
// This is what Bullet's GJK (and EPA) compute for a sphere and a convex hull of margin 0, up to
// their iteration tolerances. The engine uses Bullet's for candidates at list builds and this
// one for the contact geometry of every step.
#include "contact/TriangleGeometry.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <utility>
#include <vector>

namespace tumble {

// Whether the triangles bound a closed convex polyhedron: every edge is shared by exactly two
// triangles, and every vertex lies on the inner side of every face's plane (within 1e-9 of
// the body's size). When they do, turns each prism's plane outwards (its normal and offset
// negated where the vertices' centroid was on its outer side); otherwise leaves them as they
// were. A degenerate (not valid) triangle makes the answer false.
inline bool orient_closed_convex(const std::vector<Eigen::Vector3d>& vertices,
                                 const std::vector<std::array<int, 3>>& triangles, std::vector<TrianglePrism>& prisms) {
  if (triangles.size() < 4 || prisms.size() != triangles.size() || vertices.empty()) return false;
  std::map<std::pair<int, int>, int> edge_uses;
  for (const auto& t : triangles)
    for (int e = 0; e < 3; ++e) ++edge_uses[{std::min(t[e], t[(e + 1) % 3]), std::max(t[e], t[(e + 1) % 3])}];
  for (const auto& [edge, uses] : edge_uses)
    if (uses != 2) return false;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& v : vertices) centroid += v;
  centroid /= static_cast<double>(vertices.size());
  double size = 0;
  for (const auto& v : vertices) size = std::max(size, (v - centroid).norm());
  const double tolerance = 1e-9 * size;
  std::vector<TrianglePrism> oriented = prisms;
  for (auto& f : oriented) {
    if (!f.valid) return false;
    if (f.normal.dot(centroid) - f.offset > 0) {
      f.normal = -f.normal;
      f.offset = -f.offset;
    }
    if (!(f.normal.dot(centroid) - f.offset < -tolerance)) return false;  // flat: no inside
    for (const auto& v : vertices)
      if (f.normal.dot(v) - f.offset > tolerance) return false;
  }
  prisms.swap(oriented);
  return true;
}

// The closest boundary point of a closed convex polyhedron to p, within reach.
struct HullPoint {
  bool found = false;     // false: further than reach (outside)
  Eigen::Vector3d point;  // on the boundary, m
  Eigen::Vector3d normal; // unit, outwards from the body towards p (inside: the face's normal)
  double distance = 0;    // m, signed: negative when p is inside
};

// prisms oriented outwards by orient_closed_convex.
inline HullPoint hull_closest(const std::vector<TrianglePrism>& prisms, const std::vector<Eigen::Vector3d>& vertices,
                              const std::vector<std::array<int, 3>>& triangles, const Eigen::Vector3d& p,
                              double reach) {
  HullPoint out;
  // One pass: the nearest face plane for inside, and (only for faces with p on their outer
  // side, so only when p is outside) the nearest face point, each plane distance computed once.
  double s_max = -std::numeric_limits<double>::infinity();
  std::size_t nearest_plane = 0;
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d q = Eigen::Vector3d::Zero();
  for (std::size_t f = 0; f < prisms.size(); ++f) {
    const double s = prisms[f].normal.dot(p) - prisms[f].offset;
    if (s > s_max) s_max = s, nearest_plane = f;
    if (!(s > 0)) continue;  // p behind it: not the nearest
    ClosestPoint cp;
    double d2;
    if (!near_point(prism_side_at(prisms[f], p, s, reach), prisms[f], vertices.data(), triangles[f], p, cp, d2) ||
        !(d2 < best))
      continue;
    best = d2;
    q = cp.point;
  }
  if (s_max <= 0) {  // inside or on the boundary
    const TrianglePrism& f = prisms[nearest_plane];
    out = {true, p - s_max * f.normal, f.normal, s_max};
    return out;
  }
  const double distance = std::sqrt(best);
  if (!(distance < reach) || !(distance > 0)) return out;
  out = {true, q, (p - q) / distance, distance};
  return out;
}

}  // namespace tumble

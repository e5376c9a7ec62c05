#pragma once
// A flat patch of a wall mesh around a bead: where every triangle within the bead's reach lies
// in one plane and none of their boundary or crease edges comes within the reach, the mesh near
// the bead is that plane, and the contact of every step until the next list build is the
// bead's projection on it (the drum's end panels: fans of 128 triangles in one plane, where a
// bead sees two to four of them, with their edges and vertices to de-duplicate).
//
// Why one plane is exact (body frame, where the mesh stands still). The list build keeps every
// triangle within the reach R of the centre p_b; the bead's centre p stays within R - r of p_b
// until the next build (r its radius). Let D be the disc of the plane within R of p_b. Some
// listed triangle covers a point of D; if a point of D were uncovered, the segment between the
// two (in D, a convex set) would leave the listed triangles across an edge within R of p_b.
// An edge shared with a coplanar neighbour of the same side (a flat edge) has that neighbour,
// listed as it is within R too, beyond it: so it would be an open edge within R, which the
// test rules out. So D is covered, and the ball of radius r about p lies in the ball of R
// about p_b: the only surface within r of p is D's plane, and p's projection on it is in D.
#include "contact/TriangleGeometry.hpp"
#include "engine/TriangleMesh.hpp"

#include <cstdint>
#include <vector>

namespace tumble {

// How far a vertex may stand off a neighbour's plane, m, for the two to count as one plane:
// 1 pm, a millionth of the overlaps of millimetre beads (the generated panels are exact:
// their vertices share one z, and their normals are exactly +-z).
constexpr double kFlatTolerance_m = 1e-12;

// Per triangle, bit e (1 << e) set when its edge e (vertices e and e + 1 mod 3) is open: a
// boundary edge, an edge of three or more triangles, or one whose neighbour is degenerate,
// bends away from its plane by more than kFlatTolerance_m, or winds the other way (a fold).
std::vector<std::uint8_t> open_edge_masks(const TriangleMesh& mesh, const std::vector<TrianglePrism>& prisms);

// Whether the triangles tris[0 .. count) (those within reach R of p, m, in the body frame;
// every triangle within R must be among them) are a flat patch around p: all valid, all with
// their vertices within kFlatTolerance_m of the plane of tris[0] and normals on its side, and
// no open edge of theirs within R of p (with the margin of prism_side, so that rounding
// answers "not flat").
bool flat_patch_around(const TriangleMesh& mesh, const std::vector<TrianglePrism>& prisms,
                       const std::vector<std::uint8_t>& open_edges, const int* tris, int count,
                       const Eigen::Vector3d& p, double reach_m);

// Whether a bead centre p lies off the normal through a closest point of a triangle, as the
// triangles' own contact path asks of a point found on flat edges only (BulletContactFinder):
// such a point is dropped when p does not project onto it (a coplanar neighbour beyond is
// nearer). v = p - point, d2 = |v|^2 (> 0), normal: the triangle's unit normal. Rounding
// leaves a point that p projects onto some ulps of the coordinates off the normal (about 1e-13
// rad of tilt for millimetre distances 0.15 m from the origin); an in-plane offset below 1e-9
// of the distance (1e-9 rad) counts as on it, so such a point is kept even where both
// triangles of an edge find it on their edge. The offset is the in-plane part of v itself:
// d2 - (v.n)^2 would cancel to rounding of d2's last bits, 1e-8 rad (it dropped 37 % of such
// points until 21 December; FlatPatch test ACentreOnTheNormal...).
inline bool off_the_normal(const Eigen::Vector3d& v, const Eigen::Vector3d& normal, double d2) {
  const Eigen::Vector3d across = v - v.dot(normal) * normal;  // the in-plane offset
  return across.squaredNorm() > 1e-18 * d2;
}

// A candidate's triangle list that stands for a flat patch holds one entry: flat_patch_entry(t),
// t being the patch's first listed triangle (its plane is the patch's). Mesh triangle indices
// are >= 0, so the entry (~t, < 0) cannot be taken for a triangle.
inline int flat_patch_entry(int triangle) { return ~triangle; }
inline bool is_flat_patch_entry(int entry) { return entry < 0; }
inline int flat_patch_triangle(int entry) { return ~entry; }

}  // namespace tumble

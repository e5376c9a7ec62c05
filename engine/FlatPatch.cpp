#include "engine/FlatPatch.hpp"

#include <algorithm>
#include <cmath>

namespace tumble {

namespace {

struct EdgeUse {
  int low, high;  // the edge's vertex indices, low < high
  int triangle;
  int edge;       // 0, 1, 2: vertices edge and edge + 1 mod 3
  bool forward;   // the triangle runs low -> high along it
};

bool on_plane(const TrianglePrism& t, const Eigen::Vector3d& v) {
  return std::abs(t.normal.dot(v) - t.offset) <= kFlatTolerance_m;
}

// Whether the edge that triangles a and b share (in opposite directions) is flat: both valid,
// normals on one side, each one's third vertex on the other's plane.
bool flat(const TriangleMesh& mesh, const std::vector<TrianglePrism>& prisms, const EdgeUse& a, const EdgeUse& b) {
  if (a.forward == b.forward) return false;  // the same direction: a fold, or a flipped winding
  const TrianglePrism &pa = prisms[a.triangle], &pb = prisms[b.triangle];
  if (!pa.valid || !pb.valid || !(pa.normal.dot(pb.normal) > 0)) return false;
  const auto& ta = mesh.triangles[a.triangle];
  const auto& tb = mesh.triangles[b.triangle];
  const Eigen::Vector3d& third_a = mesh.vertices[ta[(a.edge + 2) % 3]];
  const Eigen::Vector3d& third_b = mesh.vertices[tb[(b.edge + 2) % 3]];
  return on_plane(pb, third_a) && on_plane(pa, third_b);
}

double segment_distance2(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).squaredNorm();
}

}  // namespace

std::vector<std::uint8_t> open_edge_masks(const TriangleMesh& mesh, const std::vector<TrianglePrism>& prisms) {
  const std::size_t n = mesh.triangles.size();
  std::vector<EdgeUse> uses;
  uses.reserve(3 * n);
  for (std::size_t t = 0; t < n; ++t)
    for (int e = 0; e < 3; ++e) {
      const int u = mesh.triangles[t][e], v = mesh.triangles[t][(e + 1) % 3];
      uses.push_back({std::min(u, v), std::max(u, v), static_cast<int>(t), e, u < v});
    }
  std::sort(uses.begin(), uses.end(), [](const EdgeUse& a, const EdgeUse& b) {
    return a.low != b.low ? a.low < b.low : a.high != b.high ? a.high < b.high : a.triangle < b.triangle;
  });
  std::vector<std::uint8_t> open(n, 0b111);
  for (std::size_t k = 0; k < uses.size();) {
    std::size_t end = k + 1;
    while (end < uses.size() && uses[end].low == uses[k].low && uses[end].high == uses[k].high) ++end;
    if (end - k == 2 && flat(mesh, prisms, uses[k], uses[k + 1]))
      for (std::size_t s = k; s < end; ++s)
        open[uses[s].triangle] &= static_cast<std::uint8_t>(~(1u << uses[s].edge));
    k = end;
  }
  return open;
}

bool flat_patch_around(const TriangleMesh& mesh, const std::vector<TrianglePrism>& prisms,
                       const std::vector<std::uint8_t>& open_edges, const int* tris, int count,
                       const Eigen::Vector3d& p, double reach_m) {
  if (count < 1) return false;
  const TrianglePrism& base = prisms[tris[0]];
  if (!base.valid) return false;
  const double limit = reach_m * (1 + 1e-8) + 1e-12;  // prism_side's margin
  for (int k = 0; k < count; ++k) {
    const int t = tris[k];
    const TrianglePrism& prism = prisms[t];
    if (!prism.valid || !(prism.normal.dot(base.normal) > 0)) return false;
    const auto& tri = mesh.triangles[t];
    for (int v = 0; v < 3; ++v)
      if (!on_plane(base, mesh.vertices[tri[v]])) return false;
    for (int e = 0; e < 3; ++e)
      if ((open_edges[t] >> e & 1) &&
          segment_distance2(p, mesh.vertices[tri[e]], mesh.vertices[tri[(e + 1) % 3]]) <= limit * limit)
        return false;
  }
  return true;
}

}  // namespace tumble

#include "scenes/BeadInsertion.hpp"

#include "contact/TriangleGeometry.hpp"

#include <Eigen/Geometry>
#include "scenes/InputError.hpp"
#include "scenes/SnapshotIO.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <sstream>

namespace tumble {

std::vector<std::int64_t> bead_counts(const Scene& scene) {
  const std::size_t nc = scene.classes.size();
  if (!scene.fill.ratio) return scene.fill.counts;
  const double r = 0.5 * scene.drum.inner_diameter_m;
  const double solid = *scene.fill.ratio * scene.fill.packing * M_PI * r * r * scene.drum.depth_m;
  std::vector<std::int64_t> counts(nc);
  for (std::size_t c = 0; c < nc; ++c) {
    const double share = scene.fill.volume_shares.empty() ? 1.0 / nc : scene.fill.volume_shares[c];
    const double d = scene.classes[c].diameter_m;
    // mean volume of a bead with diameters uniform in d (1 +- s): E[d^3] = d^3 (1 + s^2)
    const double s = scene.classes[c].diameter_spread;
    const double v = M_PI / 6 * d * d * d * (1 + s * s);
    counts[c] = static_cast<std::int64_t>(std::llround(share * solid / v));
  }
  return counts;
}

namespace {

// Inside or within `clear` of a convex mesh (planes oriented away from its centroid).
bool near_convex(const TriangleMesh& m, const Eigen::Vector3d& p, double clear) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& v : m.vertices) c += v;
  c /= static_cast<double>(m.vertices.size());
  bool inside = true;
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d &a = m.vertices[t[0]], &b = m.vertices[t[1]], &d = m.vertices[t[2]];
    Eigen::Vector3d n = (b - a).cross(d - a);
    if (n.norm() == 0) continue;
    n.normalize();
    if (n.dot(c - a) > 0) n = -n;
    if (n.dot(p - a) > 0) inside = false;
    if ((closest_point_on_triangle(p, a, b, d).point - p).norm() < clear) return true;
  }
  return inside;
}

// The beads of the scene's fill.from_snapshot, checked against the scene: classes by name,
// radii within their class's range, every bead inside the drum (overlapping a wall by at most
// a tenth of its radius, as a settled bed may) and clear of the baffles' insides.
std::vector<BeadSpec> beads_from_snapshot(const Scene& scene, const std::vector<TriangleMesh>& baffles) {
  const std::string& path = scene.fill.from_snapshot;
  const Snapshot start = read_snapshot(path);
  const auto fail = [&](const std::string& msg) -> void { throw InputError(scene.file, 0, "fill.from_snapshot", path + ": " + msg); };
  const double R = 0.5 * scene.drum.inner_diameter_m, H = 0.5 * scene.drum.depth_m;
  const auto mm = [](double m) { std::ostringstream o; o << m * 1e3 << " mm"; return o.str(); };
  if (std::abs(start.drum.inner_diameter_m - scene.drum.inner_diameter_m) > 1e-6 * scene.drum.inner_diameter_m ||
      std::abs(start.drum.depth_m - scene.drum.depth_m) > 1e-6 * scene.drum.depth_m)
    fail("the snapshot's drum is " + mm(start.drum.inner_diameter_m) + " x " + mm(start.drum.depth_m) + ", the scene's " +
         mm(scene.drum.inner_diameter_m) + " x " + mm(scene.drum.depth_m));
  if (!baffles.empty()) {  // the baffles start at the drum's angle 0: the snapshot's must put them there too
    const double pitch = 2 * M_PI / static_cast<double>(baffles.size());
    const double off = std::remainder(start.drum.angle_rad, pitch);
    if (std::abs(off) > 1e-9)
      fail("the snapshot's drum angle (" + std::to_string(start.drum.angle_rad) +
           " rad) does not put the baffles where the scene starts them (a multiple of " + std::to_string(pitch) + " rad)");
  }
  std::vector<int> to_scene(start.classes.size(), -1);
  for (std::size_t k = 0; k < start.classes.size(); ++k) to_scene[k] = scene.class_index(start.classes[k].name);
  std::vector<BeadSpec> beads(start.size());
  for (std::size_t n = 0; n < start.size(); ++n) {
    const std::string which = "bead id " + std::to_string(start.id[n]) + " (bead row " + std::to_string(n + 1) + ")";
    if (to_scene[start.cls[n]] < 0) fail(which + ": its class '" + start.classes[start.cls[n]].name + "' is not a class of the scene");
    const BeadClass& bc = scene.classes[to_scene[start.cls[n]]];
    const double r = start.radius[n], lo = 0.5 * bc.diameter_m * (1 - bc.diameter_spread), hi = 0.5 * bc.diameter_m * (1 + bc.diameter_spread);
    if (r < lo * (1 - 1e-6) || r > hi * (1 + 1e-6))
      fail(which + ": radius " + mm(r) + " is outside class '" + bc.name + "' (" + mm(lo) + " to " + mm(hi) + "); is the file in metres?");
    const Eigen::Vector3d& p = start.position[n];
    const double wall_overlap = std::max(std::hypot(p.x(), p.y()) + r - R, std::abs(p.z()) + r - H);
    if (!(wall_overlap <= 0.1 * r))
      fail(which + " at (" + mm(p.x()) + ", " + mm(p.y()) + ", " + mm(p.z()) + ") overlaps the drum's wall by " + mm(wall_overlap) +
           ", more than a tenth of its radius: is the snapshot of this drum, in metres?");
    for (const auto& m : baffles)
      if (near_convex(m, p, 0.0))
        fail(which + " at (" + mm(p.x()) + ", " + mm(p.y()) + ", " + mm(p.z()) + ") has its centre inside baffle '" + m.name + "'");
    BeadSpec& b = beads[n];
    b.id = static_cast<std::int64_t>(n);
    b.cls = to_scene[start.cls[n]];
    b.material = scene.material_index(bc.material);
    b.density_kg_m3 = scene.materials[b.material].density_kg_m3;
    b.radius_m = r;
    b.position = p;
    b.velocity = start.velocity[n];
    b.spin = start.spin[n];
  }
  return beads;
}

}  // namespace

std::vector<BeadSpec> insert_beads(const Scene& scene, const std::vector<TriangleMesh>& baffles) {
  if (!scene.fill.from_snapshot.empty()) return beads_from_snapshot(scene, baffles);
  const std::vector<std::int64_t> counts = bead_counts(scene);
  const std::int64_t total = std::accumulate(counts.begin(), counts.end(), std::int64_t{0});
  if (total <= 0) throw InputError(scene.file, 0, "fill", "the fill gives no beads");
  double d_max = 0;
  for (const auto& c : scene.classes) d_max = std::max(d_max, c.diameter_m * (1 + c.diameter_spread));
  const double spacing = scene.fill.lattice_spacing * d_max;  // nearest-neighbour distance
  const double clear = 0.5 * d_max + 0.02 * d_max;            // centre to wall
  const double R = 0.5 * scene.drum.inner_diameter_m * std::cos(M_PI / 128) - clear;  // inside the facets
  const double H = 0.5 * scene.drum.depth_m - clear;
  if (R <= 0 || H < 0)
    throw InputError(scene.file, 0, "drum", "the drum is too small for beads of " + std::to_string(d_max * 1e3) + " mm");
  // FCC lattice: cubic cell a = spacing sqrt(2), four sites per cell.
  const double a = spacing * std::sqrt(2.0);
  const Eigen::Vector3d basis[4] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  std::vector<Eigen::Vector3d> sites;
  const int nxy = static_cast<int>(std::ceil(R / a)) + 1, nz = static_cast<int>(std::ceil(H / a)) + 1;
  for (int i = -nxy; i <= nxy; ++i)
    for (int j = -nxy; j <= nxy; ++j)
      for (int k = -nz; k <= nz; ++k)
        for (const auto& b : basis) {
          const Eigen::Vector3d p = a * (Eigen::Vector3d(i, j, k) + b);
          if (p.x() * p.x() + p.y() * p.y() > R * R || std::abs(p.z()) > H) continue;
          bool blocked = false;
          for (const auto& m : baffles)
            if (near_convex(m, p, clear)) { blocked = true; break; }
          if (!blocked) sites.push_back(p);
        }
  if (static_cast<std::int64_t>(sites.size()) < total)
    throw InputError(scene.file, 0, "fill",
                     "the drum cannot hold " + std::to_string(total) + " beads: its insertion lattice has " +
                         std::to_string(sites.size()) + " sites; lower the fill ratio or the counts");
  // Lowest sites first (ties broken by x then z, for a deterministic order).
  std::sort(sites.begin(), sites.end(), [](const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
    if (p.y() != q.y()) return p.y() < q.y();
    if (p.x() != q.x()) return p.x() < q.x();
    return p.z() < q.z();
  });
  sites.resize(static_cast<std::size_t>(total));
  std::mt19937_64 rng(scene.seed);
  std::vector<int> cls;
  for (std::size_t c = 0; c < counts.size(); ++c) cls.insert(cls.end(), static_cast<std::size_t>(counts[c]), static_cast<int>(c));
  if (scene.fill.initial == InitialState::Mixed) {
    std::shuffle(cls.begin(), cls.end(), rng);
  } else {
    // Side by side: class 0 on the left (x < 0 seen from the front), then class 1, ...
    std::stable_sort(sites.begin(), sites.end(), [](const Eigen::Vector3d& p, const Eigen::Vector3d& q) { return p.x() < q.x(); });
  }
  std::uniform_real_distribution<double> u(-1, 1);
  const double jitter = 0.5 * (spacing - d_max);
  std::vector<BeadSpec> beads(static_cast<std::size_t>(total));
  for (std::size_t n = 0; n < beads.size(); ++n) {
    const BeadClass& bc = scene.classes[cls[n]];
    BeadSpec& b = beads[n];
    b.id = static_cast<std::int64_t>(n);
    b.cls = cls[n];
    b.material = scene.material_index(bc.material);
    b.density_kg_m3 = scene.materials[b.material].density_kg_m3;
    b.radius_m = 0.5 * bc.diameter_m * (1 + bc.diameter_spread * u(rng));
    b.position = sites[n] + jitter * Eigen::Vector3d(u(rng), u(rng), u(rng)) / std::sqrt(3.0);
  }
  return beads;
}

}  // namespace tumble

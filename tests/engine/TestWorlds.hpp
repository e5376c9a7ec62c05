#pragma once
// Small worlds for engine tests: the paper's CA beads and steel, planes and boxes.
#include "engine/World.hpp"

#include <cmath>
#include <functional>
#include <random>

namespace tumble::test {

inline Material ca() { return {"CA", 1280, 2.8e6, 0.4, 1e6}; }
inline Material steel() { return {"steel", 7800, 182e9, 0.3, 0}; }
inline Material soft_ca() { return {"soft CA", 1280, 1.4e6, 0.4, 0.5e6}; }

// Three materials: 0 = CA (beads), 1 = steel (walls), 2 = a softer CA for mixed beds (its
// pairs with beads take bead_bead's values, with walls bead_wall's).
// tweak, if given, changes the settings last (skin, bead order, ...).
inline World make_world(double dt, PairProperties bead_bead, PairProperties bead_wall,
                        ContactModel model = {}, Eigen::Vector3d gravity = {0, -9.81, 0},
                        BeadPairMethod method = BeadPairMethod::CellGrid,
                        const std::function<void(WorldSettings&)>& tweak = {}) {
  WorldSettings s;
  s.finder.bead_pairs = method;
  s.time_step_s = dt;
  s.gravity_m_s2 = gravity;
  s.model = model;
  s.finder.skin_m = 2e-4;
  if (tweak) tweak(s);
  PairTable t(3);
  t.set(0, 0, bead_bead);
  t.set(0, 1, bead_wall);
  t.set(1, 1, bead_wall);
  t.set(0, 2, bead_bead);
  t.set(2, 2, bead_bead);
  t.set(1, 2, bead_wall);
  return World(s, {ca(), steel(), soft_ca()}, t);
}

// A square plane at y = 0 of half-width h, split into two triangles along its diagonal.
inline TriangleMesh plane_mesh(double h) {
  TriangleMesh m;
  m.name = "plane";
  m.vertices = {{-h, 0, -h}, {h, 0, -h}, {h, 0, h}, {-h, 0, h}};
  m.triangles = {{0, 2, 1}, {0, 3, 2}};
  return m;
}

// A closed box [-a, a]^3 (12 triangles), normals inwards.
inline TriangleMesh box_mesh(double a) {
  TriangleMesh m;
  m.name = "box";
  for (int k = 0; k < 8; ++k) m.vertices.emplace_back(k & 1 ? a : -a, k & 2 ? a : -a, k & 4 ? a : -a);
  const int q[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
  for (const auto& f : q) {
    m.triangles.push_back({f[0], f[1], f[2]});
    m.triangles.push_back({f[0], f[2], f[3]});
  }
  return m;
}

// An open cylinder of radius r along z, depth d, n facets (vertices on the circle).
inline TriangleMesh cylinder_mesh(double r, double d, int n) {
  TriangleMesh m;
  m.name = "shell";
  for (int k = 0; k < n; ++k) {
    const double a = 2 * M_PI * k / n;
    m.vertices.emplace_back(r * std::cos(a), r * std::sin(a), -d / 2);
    m.vertices.emplace_back(r * std::cos(a), r * std::sin(a), d / 2);
  }
  for (int k = 0; k < n; ++k) {
    const int a = 2 * k, b = 2 * ((k + 1) % n);
    m.triangles.push_back({a, b, b + 1});
    m.triangles.push_back({a, b + 1, a + 1});
  }
  return m;
}

inline BeadSpec bead(std::int64_t id, double radius, Eigen::Vector3d x, Eigen::Vector3d v = Eigen::Vector3d::Zero()) {
  BeadSpec b;
  b.id = id;
  b.radius_m = radius;
  b.density_kg_m3 = 1280;
  b.position = x;
  b.velocity = v;
  return b;
}

// Whether any listed bead pair is touching.
inline bool any_pair_touching(const World& w) {
  const auto& pl = w.bead_pairs();
  bool touching = false;
  for (std::size_t k = 0; k < pl.size(); ++k) touching |= pl.touching[k] != 0;
  return touching;
}

// A small rotating drum (r = 20 mm, 10 mm deep, 30 rpm) with a few hundred beads of about
// 1 mm radius thrown in from a jittered lattice: a dense, colliding bed within 1000 steps.
// soft_every > 0: every soft_every-th bead is of the softer CA (material 2).
inline World drum_bed_world(unsigned seed, const std::function<void(WorldSettings&)>& tweak = {}, int soft_every = 0) {
  World w = make_world(2e-5, {0.3, 0.5, 0.01}, {0.3, 0.5, 0.01}, {}, {0, -9.81, 0}, BeadPairMethod::CellGrid, tweak);
  w.add_wall({"shell", 1, true, WallShape::TriangleMesh}, cylinder_mesh(0.02, 0.01, 64));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  int id = 0;
  for (double x = -0.016; x < 0.016; x += 2.05e-3)
    for (double y = -0.016; y < 0.004; y += 2.05e-3)
      for (double z = -0.0035; z < 0.004; z += 2.05e-3)
        if (x * x + y * y < 0.017 * 0.017) {
          BeadSpec b = bead(id, 1e-3 * (1 + 0.02 * u(rng)), {x, y, z}, {0.2 * u(rng), -0.3, 0.1 * u(rng)});
          if (soft_every > 0 && id % soft_every == 0) b.material = 2;
          ++id;
          w.add_bead(b);
        }
  DrumMotion m;
  m.speed_rpm = 30;
  w.set_drum_motion(m);
  return w;
}

}  // namespace tumble::test

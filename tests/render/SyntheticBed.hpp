#pragma once
// The benchmark bed: bi-density 1/4 fill, 113,265 beads of 2 mm (half CA orange, half PP
// green) in a 300 mm x 42 mm drum. Positions: a cubic lattice at the number density of a random
// packing (0.64 solid fraction, spacing 1.87 mm), jittered by +-0.3 mm with a fixed seed,
// keeping the lowest 113,265 sites inside the drum (slight overlaps; fine for rendering).
#include "scenes/Layer.hpp"
#include "scenes/Snapshot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace tumble::render::test {

inline Snapshot bidensity_bed(std::size_t n = 113265) {
  Snapshot s;
  s.scene_name = "bidensity-quarter-synthetic";
  s.tumble_version = TUMBLE_VERSION;
  s.time_s = 60;
  s.rotation_time_s = 58;
  s.drum.inner_diameter_m = 0.300;
  s.drum.depth_m = 0.042;
  s.drum.speed_rpm = 3;
  s.classes = {{"CA", 0.002, "CA", kOrange}, {"PP", 0.002, "PP", kGreen}};
  const double r = 1.0, R = 150.0, h = 21.0;   // mm
  const double a = std::cbrt(M_PI / 6.0 * 8.0 / 0.64);   // lattice spacing for solid fraction 0.64
  std::mt19937_64 rng(20261212);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  struct Site { double x, y, z; };
  std::vector<Site> sites;
  for (double y = -R + r; y < 0; y += a)
    for (double x = -R + r; x < R - r; x += a)
      for (double z = -h + r + 0.3; z <= h - r - 0.3; z += a) {
        const Site q{x + jitter(rng), y + jitter(rng), z + jitter(rng)};
        if (std::hypot(q.x, q.y) < R - r) sites.push_back(q);
      }
  std::sort(sites.begin(), sites.end(), [](const Site& p, const Site& q) { return p.y < q.y; });
  sites.resize(std::min(n, sites.size()));
  s.resize(sites.size());
  for (std::size_t i = 0; i < sites.size(); ++i) {
    s.id[i] = static_cast<std::int64_t>(i);
    s.cls[i] = static_cast<int>(rng() & 1);
    s.radius[i] = 1e-3 * r;
    s.position[i] = Eigen::Vector3d(sites[i].x, sites[i].y, sites[i].z) * 1e-3;
    s.velocity[i].setZero();
    s.spin[i].setZero();
  }
  return s;
}

}  // namespace tumble::render::test

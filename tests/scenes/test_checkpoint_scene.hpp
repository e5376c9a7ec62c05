#pragma once
// A tiny scene for the checkpoint, kill and determinism tests: 100 beads of 2 mm in a
// generated 40 mm x 8 mm drum, short settling, a fraction of a second of rotation,
// checkpoints every 5 ms of simulated time. About 5,000 steps.
#include "tests/ScratchDirs.hpp"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

namespace tumble::test {

inline std::string tiny_scene_text(double rotation_s = 0.15, const std::string& name = "tiny") {
  return "name: " + name + R"(
materials:
  CA:    {density_kg_m3: 1280, youngs_modulus_pa: 2.8e6,  poisson_ratio: 0.4,  shear_modulus_pa: 1.0e6}
  steel: {density_kg_m3: 7800, youngs_modulus_pa: 182e9,  poisson_ratio: 0.3}
  glass: {density_kg_m3: 2500, youngs_modulus_pa: 94.3e9, poisson_ratio: 0.21}
pairs:
  - {materials: [CA, CA],    friction: 0.3, restitution: 0.3, rolling_friction: 0.01}
  - {materials: [CA, steel], friction: 0.3, restitution: 0.3, rolling_friction: 0.01}
  - {materials: [CA, glass], friction: 0.2, restitution: 0.3, rolling_friction: 0.01}
drum:
  generate: {diameter_mm: 40, depth_mm: 8, segments: 48}
  materials: {shell: steel, front: glass, rear: steel}
classes:
  - {name: small, diameter_mm: 2, material: CA}
  - {name: large, diameter_mm: 2.5, material: CA}
fill: {counts: {small: 60, large: 40}, initial_state: mixed}
settling: {max_time_s: 0.08, min_time_s: 0.05, kinetic_energy_per_bead_j: 1.0e-9}
rotation: {speed_rpm: 60, ramp_s: 0.02}
time_step: {rayleigh_fraction: 0.4}
duration: {seconds: )" + std::to_string(rotation_s) + R"(}
output: {snapshot_interval_s: 0.05, timeseries_interval_s: 0.005, vtk: false, checkpoint_interval_s: 0.005}
seed: 7
)";
}

// A fresh folder under the temporary directory (removed at exit when every test passed).
inline std::string fresh_dir(const std::string& name) { return scratch_dir("tumble_ckpt_" + name).string(); }

inline std::string write_text(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

// The last snapshot file of a run folder (snapshots/snap_NNNNNN.txt, by name).
inline std::string final_snapshot(const std::string& out) {
  std::string last;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(out) / "snapshots"))
    last = std::max(last, e.path().string());
  return last;
}

inline std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace tumble::test

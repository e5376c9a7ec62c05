#pragma once
// What the benchmark tools (bench_engine, bench_cases) change in a scene or a world from their
// command lines, in one place: the settling's length, and per-bead skins given in mm and ms.
#include "engine/BeadSkins.hpp"
#include "scenes/SceneSettings.hpp"

#include <algorithm>

namespace tumble {

// --settle S: the settling's maximum time (and its minimum, if longer), s; S < 0 leaves them.
inline void override_settling(Scene& scene, double max_s) {
  if (max_s < 0) return;
  scene.settling.max_time_s = max_s;
  scene.settling.min_time_s = std::min(scene.settling.min_time_s, max_s);
}

// --bead-skins MIN_MM,MAX_MM,LOOKAHEAD_MS: per-bead skins, checked (throws naming the setting
// out of range, engine/BeadSkins.hpp).
inline PerBeadSkinSettings per_bead_skins(double min_mm, double max_mm, double lookahead_ms, bool drum_frame = true) {
  PerBeadSkinSettings p;
  p.enabled = true;
  p.min_m = 1e-3 * min_mm;
  p.max_m = 1e-3 * max_mm;
  p.lookahead_s = 1e-3 * lookahead_ms;
  p.drum_frame = drum_frame;
  validate(p);
  return p;
}

}  // namespace tumble

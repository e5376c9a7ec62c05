#pragma once
// Per-bead Verlet skins: each bead gets its own skin at every list build, from its speed, so
// that the fast beads of a flowing layer carry wide skins and the slow beads of the bed's
// passive zone narrow ones (engine/LargestMoves.hpp gives the rebuild rule).
//
// A pair (i, j) is a candidate when its gap is below s_i + s_j; a bead-wall pair when its gap
// is below s_i + the walls' allowance (wall_m). No contact
// is missed while, for every pair, the two beads' moves since the build stay below s_i + s_j:
// the engine rebuilds once the two largest excesses (move - skin) add up to more than zero, or
// the largest excess plus the walls' move exceeds their allowance. Moves and speeds are
// measured in the drum's turning frame (MoveFrame), where the walls do not move, or the lab's.
//
// Why: one global skin must be wide enough for the fastest beads, and the fastest set how
// often the lists are built, while the slow majority pays for the wide skin in candidates. On
// the paper's flowing 36,088-bead bed (3 rpm) a skin of min + lookahead x speed gave 3.4 times
// fewer list builds at the same number of candidates (docs/performance.md, "Per-bead skins").
#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace tumble {

struct PerBeadSkinSettings {
  bool enabled = false;
  double min_m = 1.2e-4;      // m, every bead's least skin (> 0)
  double max_m = 6e-4;        // m, the most (>= min_m; the grid's cells grow with it)
  double lookahead_s = 3e-3;  // s: s_i = min_m + lookahead_s * |v_i| at the build, up to max_m
  double wall_m = 2.25e-4;    // m, the walls' allowance: their points' move between builds
                              // (the uniform rule's share of the walls is half its skin)
  bool drum_frame = true;     // moves and speeds measured in the drum's turning frame (MoveFrame)
};

// The frame in which the beads' moves since the build are measured. A rigid motion common to
// every bead changes no pair's gap, so a pair's gap has shrunk by at most the sum of the two
// beads' moves measured from their build positions carried along by any one rigid motion. The
// drum's rotation about z is the one that carries the bed's passive zone (most beads) and
// every wall: in its frame the slow beads barely move and the walls not at all.
struct MoveFrame {
  double cos_a = 1, sin_a = 0;  // the rotation about z since the build
  static MoveFrame turned(double angle_rad) { return {std::cos(angle_rad), std::sin(angle_rad)}; }
  // |now - at_build carried along by the rotation|, m, in scalars: an Eigen temporary for the carried point went
  // through the stack as two narrow stores and one wide load, which do not forward, and the
  // drift's loop took 2.3 times as long (drum100, 1 thread).
  double move(const Eigen::Vector3d& now, const Eigen::Vector3d& at_build) const {
    const double dx = now.x() - (cos_a * at_build.x() - sin_a * at_build.y());
    const double dy = now.y() - (sin_a * at_build.x() + cos_a * at_build.y());
    const double dz = now.z() - at_build.z();
    return std::sqrt(dx * dx + dy * dy + dz * dz);
  }
};

// Throws std::invalid_argument naming the setting that is out of range.
inline void validate(const PerBeadSkinSettings& s) {
  if (!s.enabled) return;
  const auto finite_positive = [](double x) { return x > 0 && x < 1e300; };
  if (!finite_positive(s.min_m)) throw std::invalid_argument("per-bead skin: min must be finite and > 0 m");
  if (!(s.max_m >= s.min_m) || !finite_positive(s.max_m))
    throw std::invalid_argument("per-bead skin: max must be finite and >= min");
  if (!(s.lookahead_s >= 0) || !(s.lookahead_s < 1e300))
    throw std::invalid_argument("per-bead skin: lookahead must be finite and >= 0 s");
  if (!finite_positive(s.wall_m)) throw std::invalid_argument("per-bead skin: the walls' allowance must be finite and > 0 m");
}

// Bead i's skin, m, from its velocity at the build (in the frame its moves are measured in).
inline double bead_skin(const PerBeadSkinSettings& s, const Eigen::Vector3d& velocity) {
  return std::min(s.max_m, s.min_m + s.lookahead_s * velocity.norm());
}

// Every bead's skin at a build; frame_omega_rad_s: the measuring frame's rate of turn about z
// (the drum's, or 0 for the lab), so that a bead turning with the drum counts as at rest.
inline void assign_bead_skins(const PerBeadSkinSettings& s, const std::vector<Eigen::Vector3d>& x,
                              const std::vector<Eigen::Vector3d>& v, double frame_omega_rad_s,
                              std::vector<double>& skin_m) {
  const std::size_t n = v.size();
  skin_m.resize(n);
  const Eigen::Vector3d omega(0, 0, frame_omega_rad_s);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) skin_m[i] = bead_skin(s, v[i] - omega.cross(x[i]));
}

}  // namespace tumble

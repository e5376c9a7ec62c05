#pragma once
// How close the explicit step is to its stability limit at the present contacts.
//
// The Rayleigh time step ignores the overlap, but a Hertz contact stiffens with it:
// S_n = 2 E* sqrt(R* delta), and the Mindlin tangential spring S_t = 8 G* sqrt(R* delta)
// acts on the contact point, which a bead moves by translation and by rotation. A
// solid sphere's contact point is 3.5 times as mobile as its centre (1/m + R^2/I =
// 3.5/m), so the tangential-rotational mode is the fastest. Leapfrog / velocity Verlet is
// stable when dt * omega_max < 2 for every mode. The bound used here is Gershgorin's on
// the mass-normalised stiffness, with each neighbour's share taken equal to the bead's own:
//   omega_max^2 <= max_i 2 S_i / m_i,   S_i = sum over contacts (S_n + S_t (1 + m_i r_i^2 / I_i)),
// r_i the lever arm. `bound` = dt * omega_max / 2: below 1 every mode is stable; above 1
// the stiffest beads (the bottom of a deep bed of soft beads) may jitter and spin, the
// energy the step puts in being taken out by sliding and damping (docs/performance.md,
// "The 113k bed"). An upper bound, not a prediction: a bed can be stable above 1.
#include <cstdint>
#include <limits>

namespace tumble {

struct ContactStability {
  double bound = 0;  // dt * omega_max / 2 (1: the guaranteed-stable limit)
  double step_limit_s = std::numeric_limits<double>::infinity();  // dt at which bound = 1, s
  std::int64_t bead_id = -1;  // the bead with the stiffest contacts (-1: no contact)
};

}  // namespace tumble

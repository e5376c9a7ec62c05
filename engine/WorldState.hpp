#pragma once
// Everything that makes a World continue exactly as it would have: bead state (forces and
// torques included: they feed the next half kick), contact history, prescribed motion, time,
// step counter and bookkeeping. Restoring it into a World built from the same scene gives a
// bit-identical continuation (the candidate lists are rebuilt; their content does not change
// any sum, which runs over touching contacts in sorted order).
#include "engine/BeadState.hpp"
#include "engine/ContactLists.hpp"
#include "engine/DrumMotion.hpp"

#include <cstdint>
#include <utility>
#include <vector>

namespace tumble {

struct WorldState {
  double time_s = 0;
  std::int64_t step = 0;
  double time_step_s = 0;  // s, the step in use (it may have been cut); 0: keep the World's
  DrumMotion motion;
  BeadState beads;
  // Touching bead pairs (bead indices, sorted) and their history.
  std::vector<std::pair<int, int>> pairs;
  std::vector<ContactHistory> pair_history;
  // Bead-wall candidates with at least one active slot, sorted by (bead, body).
  std::vector<std::pair<int, int>> walls;
  std::vector<std::array<WallContactSlot, WallCandidateList::kSlots>> wall_slots;
  std::vector<std::int64_t> lost_ids;
  double last_max_overlap = 0;
  std::int64_t rebuilds = 0;
  // Where the candidate lists were last built: bead positions and the drum angle. Restoring
  // them rebuilds the same lists and keeps the rebuild schedule (and counter) of the
  // uninterrupted run. Empty: the lists are rebuilt from the current positions.
  std::vector<Eigen::Vector3d> x_at_build;
  double angle_at_build = 0;
};

}  // namespace tumble

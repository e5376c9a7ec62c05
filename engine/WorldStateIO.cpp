// World::export_state / import_state (engine/WorldState.hpp).
#include "engine/World.hpp"

#include <stdexcept>

namespace tumble {

WorldState World::export_state() const {
  WorldState s;
  s.time_s = time_;
  s.step = step_;
  s.motion = motion_;
  s.beads = beads_;
  for (std::size_t k = 0; k < pairs_.size(); ++k)
    if (pairs_.touching[k]) {
      s.pairs.push_back(pairs_.pair[k]);
      s.pair_history.push_back(pairs_.history[k]);
    }
  for (std::size_t k = 0; k < walls_.size(); ++k)
    if (walls_.touching[k]) {
      s.walls.push_back(walls_.pair[k]);
      s.wall_slots.push_back(walls_.slots[k]);
    }
  s.lost_ids = lost_ids_;
  s.last_max_overlap = last_max_overlap_;
  s.rebuilds = rebuilds_;
  return s;
}

void World::import_state(const WorldState& s) {
  const std::size_t n = s.beads.size();
  for (const auto& [i, j] : s.pairs)
    if (i < 0 || j < 0 || static_cast<std::size_t>(i) >= n || static_cast<std::size_t>(j) >= n || i >= j)
      throw std::invalid_argument("checkpoint: contact pair refers to a bead that does not exist");
  for (const auto& [i, body] : s.walls)
    if (i < 0 || static_cast<std::size_t>(i) >= n || body < 0 || body >= finder_->wall_count())
      throw std::invalid_argument("checkpoint: wall contact refers to a bead or wall body that does not exist");
  for (int m : s.beads.material)
    if (m < 0 || static_cast<std::size_t>(m) >= materials_.size())
      throw std::invalid_argument("checkpoint: bead material index out of range");
  if (s.pairs.size() != s.pair_history.size() || s.walls.size() != s.wall_slots.size())
    throw std::invalid_argument("checkpoint: contact tables of unequal length");
  time_ = s.time_s;
  step_ = s.step;
  beads_ = s.beads;
  lost_ids_ = s.lost_ids;
  last_max_overlap_ = s.last_max_overlap;
  rebuilds_ = s.rebuilds;
  set_drum_motion(s.motion);
  // Seed the lists with the touching contacts, then let detect() add the other candidates
  // (their history carries over by key).
  pairs_ = BeadPairList{};
  walls_ = WallCandidateList{};
  std::vector<std::pair<int, int>> p = s.pairs;
  WallCandidates w;
  w.pair = s.walls;
  w.triangle_start.assign(s.walls.size() + 1, 0);  // no triangles: detect() below rebuilds them
  pairs_.rebuild(p, n);
  walls_.rebuild(w, n);
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    pairs_.history[k] = s.pair_history[k];
    pairs_.touching[k] = 1;
  }
  for (std::size_t k = 0; k < walls_.size(); ++k) {
    walls_.slots[k] = s.wall_slots[k];
    walls_.touching[k] = 1;
  }
  finder_->reset_beads();
  rebuild_needed_ = true;
  x_at_build_.clear();
  detect();
  rebuilds_ = s.rebuilds;  // bookkeeping as in the uninterrupted run
}

}  // namespace tumble

// World::export_state / import_state (engine/WorldState.hpp).
#include "engine/World.hpp"

#include <stdexcept>

namespace tumble {

WorldState World::export_state() const {
  WorldState s;
  s.time_s = time_;
  s.step = step_;
  s.time_step_s = settings_.time_step_s;
  s.motion = motion_;
  s.beads = beads_;
  for (std::size_t k = 0; k < pairs_.size(); ++k)
    if (pairs_.touching[k]) {
      s.pairs.push_back(pairs_.pair[k]);
      s.pair_history.push_back(pairs_.history(k));
    }
  for (std::size_t k = 0; k < walls_.size(); ++k)
    if (walls_.touching[k]) {
      s.walls.push_back(walls_.pair[k]);
      s.wall_slots.push_back(walls_.slots[k]);
    }
  s.lost_ids = lost_ids_;
  s.last_max_overlap = last_max_overlap_;
  s.rebuilds = rebuilds_;
  if (!rebuild_needed_ && x_at_build_.size() == beads_.size()) {
    s.x_at_build = x_at_build_;
    s.angle_at_build = angle_at_build_;
  }
  return s;
}

void World::import_state(const WorldState& s) {
  use_own_thread_count();
  next_moves_known_ = false;  // (the next move check no longer holds)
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
  for (std::size_t k = 1; k < s.pairs.size(); ++k)
    if (!(s.pairs[k - 1] < s.pairs[k])) throw std::invalid_argument("checkpoint: contact pairs are not sorted and unique");
  for (std::size_t k = 1; k < s.walls.size(); ++k)
    if (!(s.walls[k - 1] < s.walls[k]))
      throw std::invalid_argument("checkpoint: wall contacts are not sorted and unique");
  if (s.time_step_s != 0) set_time_step(s.time_step_s);
  time_ = s.time_s;
  step_ = s.step;
  beads_ = s.beads;
  lost_ids_ = s.lost_ids;
  last_max_overlap_ = s.last_max_overlap;
  rebuilds_ = s.rebuilds;
  set_drum_motion(s.motion);
  // Seed the lists with the touching contacts, then let the rebuild below add the other
  // candidates (the history of touching contacts carries over by key).
  std::vector<BeadPairList::Touching> touching(s.pairs.size());
  for (std::size_t k = 0; k < s.pairs.size(); ++k) touching[k] = {s.pairs[k], s.pair_history[k]};
  pairs_.assign_touching(touching);
  std::vector<WallCandidateList::Touching> wall_touching(s.walls.size());
  for (std::size_t k = 0; k < s.walls.size(); ++k) wall_touching[k] = {s.walls[k], s.wall_slots[k]};
  walls_.assign_touching(wall_touching);
  finder_->reset_beads();
  if (s.x_at_build.size() == n) {
    // Build the lists exactly as the uninterrupted run last built them: from the positions
    // and the wall transforms of that build; then back to the present.
    Eigen::Isometry3d at_build = Eigen::Isometry3d::Identity();
    at_build.linear() = Eigen::AngleAxisd(s.angle_at_build, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    for (int b = 0; b < finder_->wall_count(); ++b) finder_->set_wall_transform(b, at_build);
    finder_->rebuild(s.x_at_build, beads_.radius, scratch_pairs_, scratch_walls_);
    adopt_found_lists();
    for (int b = 0; b < finder_->wall_count(); ++b) finder_->set_wall_transform(b, motion_.transform(time_));
    x_at_build_ = s.x_at_build;
    angle_at_build_ = s.angle_at_build;
    rebuild_needed_ = false;
  } else {
    rebuild_needed_ = true;
    x_at_build_.clear();
    detect();
  }
  rebuilds_ = s.rebuilds;  // bookkeeping as in the uninterrupted run
}

}  // namespace tumble

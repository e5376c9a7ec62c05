#include "engine/WorldSettings.hpp"

#include <stdexcept>
#include <string>

namespace tumble {

std::string reorder_interval_error(int every) {
  return "reorder_every_rebuilds " + std::to_string(every) + " list builds; allowed: 0 (never) or more";
}

void validate(const WorldSettings& s) {
  if (!(s.time_step_s > 0)) throw std::invalid_argument("time step must be > 0");
  if (!(s.finder.skin_m > 0)) throw std::invalid_argument("skin must be > 0");
  if (s.reorder_every_rebuilds < 0) throw std::invalid_argument(reorder_interval_error(s.reorder_every_rebuilds));
  if (s.threads < 0)
    throw std::invalid_argument("threads " + std::to_string(s.threads) + "; allowed: 0 (OpenMP's default) or more");
  if (!(s.max_overlap_ratio > 0))
    throw std::invalid_argument("max_overlap_ratio " + std::to_string(s.max_overlap_ratio) +
                                "; allowed: above 0 (a fraction of the smaller diameter)");
  validate(s.per_bead_skin);
}

}  // namespace tumble

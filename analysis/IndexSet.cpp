#include "analysis/IndexSet.hpp"

#include "analysis/WallHistory.hpp"

namespace tumble::analysis {

IndexSet compute_indices(const Snapshot& s, const AnalysisSettings& settings) {
  IndexSet r;
  r.time_s = s.time_s;
  r.rotation_time_s = s.rotation_time_s;
  r.gsi = segregation_index(s, Layer::Whole, settings.grid);
  r.flsi = segregation_index(s, Layer::Front, settings.grid);
  r.clsi = segregation_index(s, Layer::Centre, settings.grid);
  r.rlsi = segregation_index(s, Layer::Rear, settings.grid);
  r.fsb_whole = whole_bed_fraction(s);
  r.fsb_front = layer_fraction(s, Layer::Front);
  r.fsb_centre = layer_fraction(s, Layer::Centre);
  r.fsb_rear = layer_fraction(s, Layer::Rear);
  r.lacey = lacey_index(r.gsi);
  r.contact = contact_mixing(s);
  r.dar = dynamic_angle_of_repose(s, settings.dar);
  r.never_wall = never_wall_share(s);
  return r;
}

}  // namespace tumble::analysis

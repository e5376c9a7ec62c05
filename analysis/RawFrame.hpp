#pragma once
// One time frame of a foreign dump as read, before conversion: file units and file axes, the
// type as text. to_snapshots() turns frames into Snapshots in the drum frame, so the indices
// and images of Tumble's own runs follow unchanged.
#include "analysis/ForeignSettings.hpp"
#include "scenes/Snapshot.hpp"

#include <string>
#include <vector>

namespace tumble::analysis {

struct RawFrame {
  std::optional<double> time_s;       // s, when the file gives it
  std::int64_t step = 0;              // engine step number (LAMMPS TIMESTEP), else 0
  int line = 0;                       // line where the frame starts, for errors
  std::vector<std::int64_t> id;
  std::vector<std::string> type;
  std::vector<double> radius;         // file units; NaN when the file has none
  std::vector<Eigen::Vector3d> position;   // file units and axes
  std::vector<Eigen::Vector3d> velocity;   // file units per s
  std::vector<Eigen::Vector3d> spin;       // rad/s, file axes
};

// Converts frames (time order) to snapshots: validates the settings, maps types to classes
// (settings.classes, or one class per type sorted by type with the mean diameter read),
// rotates into the drum frame, fills radius from the class where missing, sets time_s (file
// time, else step * timestep_s, else 0 for a single frame; InputError otherwise) and
// estimates first wall contacts from the frames (WallHistory.hpp).
std::vector<Snapshot> to_snapshots(const std::vector<RawFrame>& frames, const ForeignSettings& settings,
                                   const std::string& file);

}  // namespace tumble::analysis

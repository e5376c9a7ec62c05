#pragma once
// A run rendered as a synthetic recording (../shared/formats/RECORDING.md, tumble-recording/1):
// one photo-style frame per snapshot with rotation_time_s >= 0, the camera calibration
// (pixels_per_mm, axis_px, distance_mm) and, as known truth, each frame's front-layer bead
// centres as a points CSV.
#include "render/PhotoSettings.hpp"
#include "render/Renderer.hpp"
#include "render/RunSnapshots.hpp"
#include "scenes/Snapshot.hpp"

#include <string>
#include <vector>

namespace tumble::render {

struct RecordingInfo {
  std::string description;            // free text; default: scene name and "synthetic"
  std::string initial_state = "mixed";  // side_by_side or mixed
  double fill_ratio = 0;              // as the scene states it; 0: estimated from the beads
};

// Writes out_dir/recording.yaml, out_dir/frames/tNNNNNN.png|jpg and .csv. Returns the number
// of frames. Throws InputError (bad input) or std::runtime_error (writing, GL).
int write_recording(const std::vector<SnapshotEntry>& snapshots, const std::string& out_dir,
                    const PhotoSettings& photo, const RecordingInfo& info, Renderer* renderer = nullptr);

// Bulk fill ratio estimate: bead volume / (0.62 random packing x drum volume).
double estimate_fill_ratio(const Snapshot& s);

// initial_state and fill_ratio read from RUN_DIR/scene.resolved.yaml (the first line holding
// each key, at any indentation) when present; defaults otherwise.
RecordingInfo recording_info_from_run(const std::string& run_dir);

}  // namespace tumble::render

#pragma once
// tumble run as a library call: a scene run from settling to the end of its duration,
// writing the run folder (docs/run-folder.md): scene.resolved.yaml, run.log, timeseries.csv,
// snapshots/snap_NNNNNN.txt (+ vtk/snap_NNNNNN.vtk) every output interval.
#include "scenes/SceneSettings.hpp"

#include <functional>
#include <string>

namespace tumble {

struct RunProgress {
  double time_s = 0;            // simulated, since the run started
  double rotation_time_s = 0;   // since the rotation started (0 while settling)
  double revolutions = 0;
  double end_time_s = 0;        // simulated time at which the run will end (0 while settling)
  bool settling = true;
  double steps_per_second = 0;  // wall-clock rate over the last interval
  double eta_s = 0;             // wall-clock seconds left (0 if unknown)
  std::size_t beads = 0;
};

struct RunOptions {
  std::string out_dir;
  int threads = -1;              // < 0: the scene's
  double until_s = -1;           // stop at this simulated time (s since start); < 0: scene duration
  std::function<void(const RunProgress&)> progress;  // called about once a second
  std::function<void(const std::string&)> log;       // extra sink for log lines (besides run.log)
};

struct RunOutcome {
  bool ok = true;
  std::string message;          // the problem, when not ok
  int snapshots = 0;
  double time_s = 0;
  std::int64_t steps = 0;
  std::int64_t beads_lost = 0;
  double wall_seconds = 0;
  double particle_steps_per_second = 0;
};

// Throws InputError for bad scenes and std::runtime_error (naming the path) when the folder
// cannot be written. A run that fails (NaN, overlap) returns ok = false after writing the
// last good snapshot and a snapshot of the failing state (failed_step_N.txt).
RunOutcome run_scene(const Scene& scene, const RunOptions& options);

}  // namespace tumble

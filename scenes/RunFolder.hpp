#pragma once
// tumble run as a library call: a scene run from settling to the end of its duration,
// writing the run folder (docs/run-folder.md): scene.resolved.yaml, run.log, timeseries.csv,
// snapshots/snap_NNNNNN.txt (+ vtk/snap_NNNNNN.vtk) every output interval.
#include "scenes/SceneSettings.hpp"

#include <atomic>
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
  // Set (to the signal number) by a signal handler: the run writes a checkpoint at the end of
  // the current step and returns with stopped_by_signal. Lock-free, so async-signal-safe.
  const std::atomic<int>* stop = nullptr;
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
  int checkpoints = 0;          // written by this call
  int stopped_by_signal = 0;    // the signal that stopped it (a checkpoint was written), or 0
  bool resumed = false;
};

// Throws InputError for bad scenes and std::runtime_error (naming the path) when the folder
// cannot be written. A run that fails (NaN, overlap) returns ok = false after writing the
// last good snapshot and a snapshot of the failing state (failed_step_N.txt).
// Checkpoints (docs/reliability.md): DIR/checkpoint.bin every output.checkpoint_interval_s of
// simulated time and every output.checkpoint_wall_interval_s of wall time, at a stop, and at the end.
RunOutcome run_scene(const Scene& scene, const RunOptions& options);

// Continues the run in options.out_dir from its checkpoint (checkpoint.bin, else
// checkpoint.prev.bin): timeseries.csv is cut back to its length at the checkpoint and
// appended to, run.log appended to, the snapshot numbering continued. The scene is read from
// scene_path, or when empty from the scene file recorded in the checkpoint; it must be the
// same scene and Tumble version (else InputError). The result equals the uninterrupted run's bit for bit.
RunOutcome resume_run(const RunOptions& options, const std::string& scene_path = "");

}  // namespace tumble

#pragma once
// Several scenes run at once in one process (tumble run A.yaml B.yaml --out DIR --jobs N): each
// into a run folder of its own (run_scene, docs/run-folder.md), at most `jobs` at a time, each
// from a thread of its own on `threads_per_run` OpenMP threads (a world keeps its own thread
// count whichever thread steps it). For many small beds this gives more than one bed at a time
// on every core (docs/performance.md, "Several cases at once in one process").
#include "scenes/RunFolder.hpp"
#include "scenes/SceneSettings.hpp"

#include <atomic>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace tumble {

struct BatchRun {
  Scene scene;
  std::string out_dir;  // its run folder (created)
};

struct BatchOptions {
  int jobs = 1;             // runs at once, >= 1
  int threads_per_run = 1;  // OpenMP threads of each run, >= 1
  double until_s = -1;      // as RunOptions::until_s, for every run
  // Called from the run's own thread (about once a second, and for each log line), with the
  // run's index in the batch; the caller serialises its output.
  std::function<void(std::size_t, const RunProgress&)> progress;
  std::function<void(std::size_t, const std::string&)> log;
  // Set by a signal handler: every run in progress writes a checkpoint at the end of its step
  // and stops (stopped_by_signal); a run not yet started is not started.
  const std::atomic<int>* stop = nullptr;
};

struct BatchOutcome {
  bool started = false;  // false: not started (a stop came first)
  RunOutcome outcome;    // when started
  std::string error;     // when started and run_scene threw (a folder that cannot be written)
};

// Throws std::invalid_argument for jobs or threads_per_run below 1. Returns one outcome per
// run, in the order given; a failed or throwing run does not stop the others.
std::vector<BatchOutcome> run_batch(const std::vector<BatchRun>& runs, const BatchOptions& options);

// The run folder of each scene file under out_dir: out_dir/<the file's name without its
// extension>. Throws InputError naming both files when two would share a folder.
std::vector<std::string> batch_folders(const std::vector<std::string>& scene_files, const std::string& out_dir);

}  // namespace tumble

#pragma once
// The snapshots of a run directory written by `tumble run`: RUN_DIR/snapshots/snap_NNNNNN.txt.
// Times are read from each file's header only (cheap for long runs).
#include <string>
#include <vector>

namespace tumble::render {

struct SnapshotEntry {
  std::string path;
  double time_s = 0;           // header time_s: simulated time since the run started, s
  double rotation_time_s = 0;  // header rotation_time_s, s
};

// Sorted by file name (= by time). Throws InputError if the folder has no snapshots/ or none in it.
std::vector<SnapshotEntry> list_run_snapshots(const std::string& run_dir);

// The entry whose time_s is nearest to time_s (the earlier on a tie); the last when time_s is NaN.
const SnapshotEntry& nearest_snapshot(const std::vector<SnapshotEntry>& list, double time_s);

// The header time_s and rotation_time_s of a snapshot file. Throws InputError.
SnapshotEntry read_snapshot_header(const std::string& path);

}  // namespace tumble::render

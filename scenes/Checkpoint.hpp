#pragma once
// Checkpoints of a run (docs/reliability.md, "Checkpoints and restart"): everything a run
// folder needs to continue bit for bit: the World's state (engine/WorldState.hpp), the
// rotation state of the Simulation and the run folder's counters.
//
// File layout (binary, native byte order: a checkpoint resumes on the machine type that wrote it):
//   8 bytes  magic "TUMBLECK"
//   u32      format version (kCheckpointFormat)
//   u64      payload size in bytes
//   payload  (Tumble version, scene hash, scene file, state; see Checkpoint.cpp)
//   u64      FNV-1a 64 of the payload
// Reading refuses a wrong magic, format, size (truncated or trailing bytes), checksum or
// an inconsistent payload with an InputError naming the file and what is wrong.
#include "engine/WorldState.hpp"
#include "scenes/SceneSettings.hpp"

#include <cstdint>
#include <string>

namespace tumble {

constexpr std::uint32_t kCheckpointFormat = 3;  // 2: positions and angle of the last list build;
                                                // 3: the time step in use

// The run folder's counters at the checkpoint (scenes/RunFolder.cpp).
struct RunCounters {
  std::int32_t snapshot_index = 0;       // number of the next snapshot file
  std::int32_t snapshots_written = 0;
  double next_timeseries_s = 0;          // s, simulated time of the next timeseries.csv row
  double next_snapshot_s = 0;            // s, of the next snapshot (rotation phase)
  double next_checkpoint_s = 0;          // s, of the next checkpoint by simulated time
  std::uint64_t timeseries_bytes = 0;    // length of timeseries.csv at the checkpoint
};

struct Checkpoint {
  std::string tumble_version;   // TUMBLE_VERSION of the writer
  std::uint64_t scene_hash = 0; // scene_hash() of the scene it ran
  std::string scene_file;       // absolute path of the scene file
  WorldState world;
  bool rotation_started = false;
  double rotation_start_s = 0;  // s, simulated time at which the rotation started
  RunCounters run;
};

// FNV-1a, 64 bit (Fowler, Noll, Vo), continuing from h.
std::uint64_t fnv1a64(const void* data, std::size_t bytes, std::uint64_t h = 14695981039346656037ull);

// Hash of the scene's resolved text (included files' content counts, the paths by which
// they were found do not: "# ---- included from" lines are skipped).
std::uint64_t scene_hash(const Scene& scene);

std::string encode_checkpoint(const Checkpoint& c);
// Throws InputError naming `file` for anything malformed.
Checkpoint decode_checkpoint(const std::string& bytes, const std::string& file);

// Writes dir/checkpoint.bin atomically (temporary file, fsync, rename); the one it replaces
// becomes dir/checkpoint.prev.bin, renamed only once the new one is complete. Throws
// std::runtime_error naming the path when it cannot write; nothing earlier is destroyed then.
void write_checkpoint(const Checkpoint& c, const std::string& dir);
// Reads and checks (format, size, checksum) a checkpoint file; throws InputError.
Checkpoint read_checkpoint(const std::string& path);
// The checkpoint file a resume of dir uses: checkpoint.bin, else checkpoint.prev.bin (a kill
// between the two renames of write_checkpoint); throws InputError when there is none.
std::string checkpoint_to_resume(const std::string& dir);
// Throws InputError unless c was written by this Tumble version for this scene.
void require_resumable(const Checkpoint& c, const Scene& scene, const std::string& path);

}  // namespace tumble

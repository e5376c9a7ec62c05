#pragma once
// What `tumble analyze` does, as library calls: open a run directory, one snapshot, or a
// foreign dump; compute the indices of every snapshot; write indices.csv, summary.json and
// the plots (docs/analysis.md lists the columns and keys).
#include "analysis/ForeignSettings.hpp"
#include "analysis/IndexSet.hpp"
#include "scenes/Snapshot.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace tumble::analysis {

enum class InputFormat { Auto, Tumble, Lammps, Edem };
bool parse_input_format(const std::string& s, InputFormat& out);

// Snapshots to analyse: native ones are read one at a time (runs can be large); foreign dumps
// are converted up front.
struct AnalysisInput {
  std::string path;
  std::string label;                       // for legends and the comparison chart
  std::vector<std::string> snapshot_files; // native, time order
  std::vector<Snapshot> frames;            // converted foreign frames, time order
  std::size_t size() const { return snapshot_files.empty() ? frames.size() : snapshot_files.size(); }
  Snapshot load(std::size_t i) const;
};

// RUN_DIR (holding snapshots/snap_*.txt), a snapshot file, a LAMMPS/LIGGGHTS dump or an EDEM
// CSV. `foreign` is needed for the last two. InputError when the path holds nothing usable.
AnalysisInput open_input(const std::string& path, InputFormat format, const ForeignSettings* foreign);

struct SeriesResult {
  std::string label;
  std::string source;
  std::vector<SnapshotClass> classes;
  int index_class = 0;
  int grid_cells = 0;
  std::vector<IndexSet> sets;              // one per snapshot, time order
};

SeriesResult analyse(const AnalysisInput& input, const AnalysisSettings& settings);

std::string indices_csv(const SeriesResult& r);
nlohmann::json summary_json(const SeriesResult& r);   // of the last snapshot

// Writes indices.csv, summary.json, indices.png (Fig. 9), never_wall.png (Fig. 10) into dir
// (created if needed). Returns the paths written.
std::vector<std::string> write_report(const SeriesResult& r, const std::string& dir);

// Writes compare.csv and compare.png (FLSI and GSI of each run's last snapshot, Figs. 4, 5).
std::vector<std::string> write_comparison(const std::vector<SeriesResult>& runs, const std::string& dir);

}  // namespace tumble::analysis

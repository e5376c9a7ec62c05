#include "render/RunSnapshots.hpp"

#include "scenes/InputError.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace tumble::render {

SnapshotEntry read_snapshot_header(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "", "cannot open the snapshot file");
  SnapshotEntry e;
  e.path = path;
  bool have_time = false, have_rot = false;
  std::string line;
  for (int n = 1; n <= 40 && std::getline(in, line) && !(have_time && have_rot); ++n) {
    auto value = [&](const char* key, double& out, bool& flag) {
      const std::string k = std::string(key) + ":";
      if (line.rfind(k, 0) != 0) return;
      char* end = nullptr;
      const std::string v = line.substr(k.size());
      out = std::strtod(v.c_str(), &end);
      if (end == v.c_str()) throw InputError(path, n, key, "expected a number");
      flag = true;
    };
    value("time_s", e.time_s, have_time);
    value("rotation_time_s", e.rotation_time_s, have_rot);
  }
  if (!have_time) throw InputError(path, 0, "time_s", "no time_s in the snapshot header");
  return e;
}

std::vector<SnapshotEntry> list_run_snapshots(const std::string& run_dir) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(run_dir) / "snapshots";
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError(run_dir, 0, "", "not a run directory (no snapshots/ folder) and not a snapshot file");
  std::vector<std::string> names;
  for (const auto& f : fs::directory_iterator(dir)) {
    const std::string n = f.path().filename().string();
    if (n.rfind("snap_", 0) == 0 && f.path().extension() == ".txt") names.push_back(f.path().string());
  }
  if (names.empty()) throw InputError(dir.string(), 0, "", "no snap_NNNNNN.txt files");
  std::sort(names.begin(), names.end());
  std::vector<SnapshotEntry> out;
  out.reserve(names.size());
  for (const auto& n : names) out.push_back(read_snapshot_header(n));
  return out;
}

const SnapshotEntry& nearest_snapshot(const std::vector<SnapshotEntry>& list, double t) {
  if (std::isnan(t)) return list.back();
  std::size_t best = 0;
  for (std::size_t i = 1; i < list.size(); ++i)
    if (std::abs(list[i].time_s - t) < std::abs(list[best].time_s - t)) best = i;
  return list[best];
}

}  // namespace tumble::render

#include "analysis/LammpsDump.hpp"

#include "scenes/InputError.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <limits>
#include <sstream>

namespace tumble::analysis {

namespace {

struct Lines {
  std::ifstream in;
  std::string file;
  std::string text;
  int line = 0;
  bool next() {
    if (!std::getline(in, text)) return false;
    ++line;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    return true;
  }
  void need(const char* what) {
    if (!next()) throw InputError(file, line, what, "file ends early");
  }
};

std::vector<std::string> words(const std::string& s) {
  std::istringstream ss(s);
  std::vector<std::string> w;
  for (std::string t; ss >> t;) w.push_back(t);
  return w;
}

double number(const std::string& t, const Lines& r, const std::string& key) {
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (t.empty() || *end != 0) throw InputError(r.file, r.line, key, "not a number: '" + t + "'");
  if (!std::isfinite(v)) throw InputError(r.file, r.line, key, "not a finite number: '" + t + "'");
  return v;
}

// An id or a step: a whole number that fits in 64 bits (a cast of anything else is undefined).
std::int64_t whole(const std::string& t, const Lines& r, const std::string& key) {
  const double v = number(t, r, key);
  if (v != std::floor(v) || std::abs(v) >= 9.2e18) throw InputError(r.file, r.line, key, "not a whole number: '" + t + "'");
  return static_cast<std::int64_t>(v);
}

bool starts(const std::string& s, const char* p) { return s.rfind(p, 0) == 0; }

}  // namespace

bool looks_like_lammps_dump(const std::string& path) {
  std::ifstream in(path);
  std::string first;
  return std::getline(in, first) && starts(first, "ITEM:");
}

std::vector<RawFrame> read_lammps_frames(const std::string& path) {
  Lines r;
  r.file = path;
  r.in.open(path);
  if (!r.in) throw InputError(path, 0, "", std::string("cannot open dump: ") + std::strerror(errno));
  std::vector<RawFrame> frames;
  RawFrame cur;
  bool have_step = false;
  long natoms = -1;
  double lo[3] = {0, 0, 0}, hi[3] = {1, 1, 1};
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  while (r.next()) {
    if (r.text.find_first_not_of(" \t") == std::string::npos) continue;
    if (!starts(r.text, "ITEM:")) throw InputError(path, r.line, "ITEM", "expected an ITEM: line, got '" + r.text.substr(0, 40) + "'");
    const std::string item = r.text.substr(5);
    const auto w = words(item);
    if (w.empty()) throw InputError(path, r.line, "ITEM", "empty ITEM line");
    if (w[0] == "TIMESTEP") {
      cur = RawFrame{};
      cur.line = r.line;
      r.need("TIMESTEP");
      cur.step = whole(words(r.text).empty() ? "" : words(r.text)[0], r, "TIMESTEP");
      have_step = true;
      natoms = -1;
    } else if (w[0] == "TIME") {
      r.need("TIME");
      cur.time_s = number(words(r.text).empty() ? "" : words(r.text)[0], r, "TIME");
    } else if (w[0] == "NUMBER") {
      r.need("NUMBER OF ATOMS");
      const double n = number(words(r.text).empty() ? "" : words(r.text)[0], r, "NUMBER OF ATOMS");
      if (n < 0 || n != std::floor(n) || n > 1e9) throw InputError(path, r.line, "NUMBER OF ATOMS", "not a count in [0, 1e9]");
      natoms = static_cast<long>(n);
    } else if (w[0] == "BOX") {
      for (int k = 0; k < 3; ++k) {
        r.need("BOX BOUNDS");
        const auto b = words(r.text);
        if (b.size() < 2) throw InputError(path, r.line, "BOX BOUNDS", "expected lo hi");
        lo[k] = number(b[0], r, "BOX BOUNDS");
        hi[k] = number(b[1], r, "BOX BOUNDS");
      }
    } else if (w[0] == "ATOMS") {
      if (!have_step) throw InputError(path, r.line, "TIMESTEP", "ITEM: ATOMS before any ITEM: TIMESTEP");
      if (natoms < 0) throw InputError(path, r.line, "NUMBER OF ATOMS", "ITEM: ATOMS before ITEM: NUMBER OF ATOMS");
      std::map<std::string, int> col;
      for (std::size_t k = 1; k < w.size(); ++k) col[w[k]] = static_cast<int>(k - 1);
      auto find = [&](std::initializer_list<const char*> names) {
        for (const char* n : names) if (col.count(n)) return col[n];
        return -1;
      };
      const int c_id = find({"id"}), c_type = find({"type"});
      if (c_id < 0) throw InputError(path, r.line, "id", "ITEM: ATOMS has no id column");
      if (c_type < 0) throw InputError(path, r.line, "type", "ITEM: ATOMS has no type column");
      int c_pos[3];
      bool scaled = false;
      const char* names[3][3] = {{"x", "xu", "xs"}, {"y", "yu", "ys"}, {"z", "zu", "zs"}};
      for (int k = 0; k < 3; ++k) {
        c_pos[k] = find({names[k][0], names[k][1]});
        if (c_pos[k] < 0 && (c_pos[k] = find({names[k][2]})) >= 0) scaled = true;
        if (c_pos[k] < 0) throw InputError(path, r.line, names[k][0], "ITEM: ATOMS has no position column");
      }
      const int c_rad = find({"radius"}), c_dia = find({"diameter"});
      const int c_v[3] = {find({"vx"}), find({"vy"}), find({"vz"})};
      const int c_w[3] = {find({"omegax"}), find({"omegay"}), find({"omegaz"})};
      const std::size_t ncol = w.size() - 1;
      cur.id.reserve(std::min<long>(natoms, 1 << 16));   // the lines may not be there
      for (long a = 0; a < natoms; ++a) {
        r.need("ATOMS");
        const auto v = words(r.text);
        if (v.size() != ncol) throw InputError(path, r.line, "ATOMS", "expected " + std::to_string(ncol) + " columns, got " + std::to_string(v.size()));
        cur.id.push_back(whole(v[c_id], r, "id"));
        cur.type.push_back(v[c_type]);
        Eigen::Vector3d p;
        for (int k = 0; k < 3; ++k) {
          p[k] = number(v[c_pos[k]], r, names[k][0]);
          if (scaled && col.count(names[k][2]) && c_pos[k] == col[names[k][2]]) p[k] = lo[k] + p[k] * (hi[k] - lo[k]);
        }
        cur.position.push_back(p);
        cur.radius.push_back(c_rad >= 0 ? number(v[c_rad], r, "radius") : c_dia >= 0 ? 0.5 * number(v[c_dia], r, "diameter") : kNaN);
        Eigen::Vector3d vel = Eigen::Vector3d::Zero(), spin = Eigen::Vector3d::Zero();
        for (int k = 0; k < 3; ++k) {
          if (c_v[k] >= 0) vel[k] = number(v[c_v[k]], r, "v");
          if (c_w[k] >= 0) spin[k] = number(v[c_w[k]], r, "omega");
        }
        cur.velocity.push_back(vel);
        cur.spin.push_back(spin);
      }
      frames.push_back(std::move(cur));
      cur = RawFrame{};
      have_step = false;
    } else {
      throw InputError(path, r.line, "ITEM", "unknown item '" + item + "'");
    }
  }
  if (have_step) throw InputError(path, r.line, "ATOMS", "last timestep has no ITEM: ATOMS");
  if (frames.empty()) throw InputError(path, 0, "", "no timestep in the dump");
  return frames;
}

std::vector<Snapshot> read_lammps_dump(const std::string& path, const ForeignSettings& settings) {
  return to_snapshots(read_lammps_frames(path), settings, path);
}

}  // namespace tumble::analysis

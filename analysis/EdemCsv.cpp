#include "analysis/EdemCsv.hpp"

#include "scenes/InputError.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>

namespace tumble::analysis {

namespace {

std::vector<std::string> split(const std::string& s, char d) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (char ch : s) {
    if (ch == '"') quoted = !quoted;
    else if (ch == d && !quoted) { out.push_back(cur); cur.clear(); }
    else cur += ch;
  }
  out.push_back(cur);
  for (auto& f : out) {
    const auto a = f.find_first_not_of(" \t"), b = f.find_last_not_of(" \t");
    f = a == std::string::npos ? "" : f.substr(a, b - a + 1);
  }
  return out;
}

}  // namespace

std::vector<RawFrame> read_edem_frames(const std::string& path, const EdemColumns& cols) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "", std::string("cannot open EDEM CSV: ") + std::strerror(errno));
  std::string text;
  int line = 0;
  auto next = [&] {
    if (!std::getline(in, text)) return false;
    ++line;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    return true;
  };
  while (line < cols.header_line)
    if (!next()) throw InputError(path, line, "edem.header_line", "file ends before the header line " + std::to_string(cols.header_line));
  const auto header = split(text, cols.delimiter);
  std::map<std::string, int> at;
  for (const auto& [quantity, name] : cols.columns) {
    if (name.empty()) { at[quantity] = -1; continue; }
    int k = -1;
    for (std::size_t c = 0; c < header.size(); ++c) if (header[c] == name) k = static_cast<int>(c);
    at[quantity] = k;
  }
  for (const char* q : {"id", "type", "x", "y", "z"})
    if (at[q] < 0)
      throw InputError(path, cols.header_line, std::string("edem.columns.") + q,
                       "header has no column '" + cols.columns.at(q) + "' (set edem.columns." + q + " in the settings file)");
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  auto number = [&](const std::vector<std::string>& f, const char* q) {
    const int k = at[q];
    if (k < 0) return kNaN;
    char* end = nullptr;
    const double v = std::strtod(f[k].c_str(), &end);
    if (f[k].empty() || *end != 0) throw InputError(path, line, cols.columns.at(q), "not a number: '" + f[k] + "'");
    if (!std::isfinite(v)) throw InputError(path, line, cols.columns.at(q), "not a finite number: '" + f[k] + "'");
    return v;
  };
  auto whole = [&](const std::vector<std::string>& f, const char* q) {
    const double v = number(f, q);
    if (v != std::floor(v) || std::abs(v) >= 9.2e18)
      throw InputError(path, line, cols.columns.at(q), "not a whole number: '" + f[at[q]] + "'");
    return static_cast<std::int64_t>(v);
  };
  std::map<double, RawFrame> by_time;
  while (next()) {
    if (text.find_first_not_of(" \t,") == std::string::npos) continue;
    const auto f = split(text, cols.delimiter);
    if (f.size() < header.size()) throw InputError(path, line, "", "expected " + std::to_string(header.size()) + " fields, got " + std::to_string(f.size()));
    const double t = at["time"] >= 0 ? number(f, "time") : 0.0;
    auto [it, fresh] = by_time.try_emplace(t);
    RawFrame& fr = it->second;
    if (fresh) { fr.line = line; if (at["time"] >= 0) fr.time_s = t; }
    fr.id.push_back(whole(f, "id"));
    fr.type.push_back(f[at["type"]]);
    const double rad = number(f, "radius"), dia = number(f, "diameter");
    fr.radius.push_back(std::isfinite(rad) ? rad : 0.5 * dia);
    fr.position.emplace_back(number(f, "x"), number(f, "y"), number(f, "z"));
    auto opt = [&](const char* q) { const double v = number(f, q); return std::isfinite(v) ? v : 0.0; };
    fr.velocity.emplace_back(opt("vx"), opt("vy"), opt("vz"));
    fr.spin.emplace_back(opt("wx"), opt("wy"), opt("wz"));
  }
  std::vector<RawFrame> frames;
  for (auto& [t, fr] : by_time) frames.push_back(std::move(fr));
  if (frames.empty()) throw InputError(path, line, "", "no data rows");
  return frames;
}

std::vector<Snapshot> read_edem_csv(const std::string& path, const ForeignSettings& settings) {
  return to_snapshots(read_edem_frames(path, settings.edem), settings, path);
}

}  // namespace tumble::analysis

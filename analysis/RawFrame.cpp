#include "analysis/RawFrame.hpp"

#include "analysis/WallHistory.hpp"
#include "scenes/InputError.hpp"
#include "scenes/Layer.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace tumble::analysis {

namespace {

// Numeric types sort numerically, others as text.
bool type_less(const std::string& a, const std::string& b) {
  char* ea = nullptr;
  char* eb = nullptr;
  const double va = std::strtod(a.c_str(), &ea), vb = std::strtod(b.c_str(), &eb);
  if (*ea == 0 && *eb == 0 && !a.empty() && !b.empty()) return va < vb;
  return a < b;
}

}  // namespace

std::vector<Snapshot> to_snapshots(const std::vector<RawFrame>& frames, const ForeignSettings& settings,
                                   const std::string& file) {
  validate(settings);
  std::vector<ForeignClass> classes = settings.classes;
  if (classes.empty()) {
    std::map<std::string, std::pair<double, long>, decltype(&type_less)> seen(&type_less);
    for (const auto& f : frames)
      for (std::size_t i = 0; i < f.type.size(); ++i) {
        auto& e = seen[f.type[i]];
        if (std::isfinite(f.radius[i])) { e.first += 2 * f.radius[i] * settings.length_unit_m; ++e.second; }
      }
    for (const auto& [type, sum] : seen) {
      if (sum.second == 0)
        throw InputError(file, 0, "classes", "no radius column and no class for type '" + type + "': give --class or a classes list");
      classes.push_back({type, "type" + type, sum.first / sum.second, ""});
    }
  }
  std::map<std::string, int> class_of;
  for (std::size_t c = 0; c < classes.size(); ++c) class_of[classes[c].type] = static_cast<int>(c);
  int index_class = 0;
  if (settings.index_class) {
    const auto it = std::find_if(classes.begin(), classes.end(), [&](const ForeignClass& c) { return c.name == *settings.index_class; });
    if (it == classes.end()) throw InputError(file, 0, "index_class", "names no class: '" + *settings.index_class + "'");
    index_class = static_cast<int>(it - classes.begin());
  }
  const ForeignFrame frame(settings);
  const std::array<std::array<std::uint8_t, 3>, 3> palette{kOrange, kBlack, kGreen};
  std::vector<Snapshot> out;
  out.reserve(frames.size());
  for (const auto& f : frames) {
    Snapshot s;
    s.scene_name = file;
    s.tumble_version = TUMBLE_VERSION;
    s.step = f.step;
    if (f.time_s) s.time_s = *f.time_s;
    else if (settings.timestep_s) s.time_s = f.step * *settings.timestep_s;
    else if (frames.size() > 1)
      throw InputError(file, f.line, "timestep_s", "the dump gives no ITEM: TIME: give --timestep (s per step)");
    s.rotation_time_s = s.time_s;
    s.drum.inner_diameter_m = settings.drum_diameter_m;
    s.drum.depth_m = settings.drum_depth_m;
    for (std::size_t c = 0; c < classes.size(); ++c)
      s.classes.push_back({classes[c].name, classes[c].diameter_m, classes[c].material, palette[c % 3]});
    s.index_class = index_class;
    s.resize(f.id.size());
    for (std::size_t i = 0; i < f.id.size(); ++i) {
      const auto it = class_of.find(f.type[i]);
      if (it == class_of.end()) throw InputError(file, f.line, "type", "type '" + f.type[i] + "' has no class (give --class TYPE:NAME:DIAMETER_M)");
      s.id[i] = f.id[i];
      s.cls[i] = it->second;
      s.radius[i] = std::isfinite(f.radius[i]) ? f.radius[i] * settings.length_unit_m : 0.5 * classes[it->second].diameter_m;
      s.position[i] = frame.position(f.position[i]);
      s.velocity[i] = frame.vector(f.velocity[i]);
      s.spin[i] = frame.rotation * f.spin[i];
    }
    out.push_back(std::move(s));
  }
  std::stable_sort(out.begin(), out.end(), [](const Snapshot& a, const Snapshot& b) { return a.time_s < b.time_s; });
  estimate_wall_contacts(out);
  return out;
}

}  // namespace tumble::analysis

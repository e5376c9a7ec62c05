#include "analysis/WallHistory.hpp"

#include <cmath>
#include <limits>
#include <unordered_map>

namespace tumble::analysis {

std::vector<double> never_wall_share(const Snapshot& s) {
  std::vector<long> n(s.classes.size(), 0), never(s.classes.size(), 0);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const int c = s.cls[i];
    if (c < 0 || c >= static_cast<int>(n.size())) continue;
    ++n[c];
    never[c] += !(s.first_wall_contact_s[i] <= s.time_s);
  }
  std::vector<double> out(n.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t c = 0; c < n.size(); ++c)
    if (n[c]) out[c] = static_cast<double>(never[c]) / n[c];
  return out;
}

void estimate_wall_contacts(std::vector<Snapshot>& frames, double tolerance_radii) {
  std::unordered_map<std::int64_t, double> first;
  for (auto& f : frames) {
    const double big_r = 0.5 * f.drum.inner_diameter_m;
    for (std::size_t i = 0; i < f.size(); ++i) {
      const auto& p = f.position[i];
      const double r = f.radius[i];
      if (std::hypot(p.x(), p.y()) + r >= big_r - tolerance_radii * r) first.emplace(f.id[i], f.time_s);
      const auto it = first.find(f.id[i]);
      f.first_wall_contact_s[i] = it == first.end() ? Snapshot::kNone : it->second;
    }
  }
}

}  // namespace tumble::analysis

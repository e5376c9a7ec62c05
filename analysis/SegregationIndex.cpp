#include "analysis/SegregationIndex.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace tumble::analysis {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

double whole_bed_fraction(const Snapshot& s) {
  if (s.size() == 0) return kNaN;
  long n = 0;
  for (int c : s.cls) n += (c == s.index_class);
  return static_cast<double>(n) / static_cast<double>(s.size());
}

double layer_fraction(const Snapshot& s, Layer layer) {
  const LayerSlab slab = layer_slab(layer, s.drum.depth_m, layer_thickness(s));
  long n = 0, k = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (layer != Layer::Whole && !slab.contains(s.position[i].z())) continue;
    ++n;
    k += (s.cls[i] == s.index_class);
  }
  return n ? static_cast<double>(k) / static_cast<double>(n) : kNaN;
}

GridCounts grid_counts(const Snapshot& s, Layer layer, int cells_per_side) {
  GridCounts g;
  g.cells_per_side = cells_per_side;
  const double side = s.drum.inner_diameter_m;
  g.cell_size_m = side / cells_per_side;
  g.beads.assign(static_cast<std::size_t>(cells_per_side) * cells_per_side, 0);
  g.index_beads.assign(g.beads.size(), 0);
  g.volume_m3.assign(g.beads.size(), 0.0);
  if (!(side > 0) || cells_per_side < 1) return g;
  const LayerSlab slab = layer_slab(layer, s.drum.depth_m, layer_thickness(s));
  const double lo = -0.5 * side;
  auto cell_of = [&](double v, int& out) {
    if (v < lo || v > -lo) return false;
    out = std::min(cells_per_side - 1, static_cast<int>(std::floor((v - lo) / g.cell_size_m)));
    return true;
  };
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto& p = s.position[i];
    if (layer != Layer::Whole && !slab.contains(p.z())) continue;
    int ix = 0, iy = 0;
    if (!cell_of(p.x(), ix) || !cell_of(p.y(), iy)) continue;
    const std::size_t c = static_cast<std::size_t>(iy) * cells_per_side + ix;
    ++g.beads[c];
    g.index_beads[c] += (s.cls[i] == s.index_class);
    g.volume_m3[c] += 4.0 / 3.0 * std::numbers::pi * s.radius[i] * s.radius[i] * s.radius[i];
  }
  return g;
}

std::vector<bool> counted_cells(const GridCounts& counts, const SegregationSettings& settings,
                                double* threshold_volume_m3) {
  const double v_max = counts.volume_m3.empty() ? 0 : *std::max_element(counts.volume_m3.begin(), counts.volume_m3.end());
  // Relative tolerance: a cell of exactly half a full cell's beads counts despite rounding.
  const double thr = settings.min_fill_fraction * v_max * (1 - 1e-12);
  if (threshold_volume_m3) *threshold_volume_m3 = settings.min_fill_fraction * v_max;
  std::vector<bool> use(counts.beads.size());
  for (std::size_t c = 0; c < use.size(); ++c)
    use[c] = counts.beads[c] > 0 && counts.beads[c] >= settings.min_beads && counts.volume_m3[c] >= thr;
  return use;
}

SegregationResult segregation_index(const GridCounts& counts, double mean_fraction,
                                    const SegregationSettings& settings) {
  SegregationResult r;
  r.mean_fraction = mean_fraction;
  const std::vector<bool> use = counted_cells(counts, settings, &r.threshold_volume_m3);
  double sum = 0;
  for (std::size_t c = 0; c < use.size(); ++c) {
    if (counts.beads[c] > 0) ++r.cells_occupied;
    if (!use[c]) continue;
    ++r.cells_counted;
    r.beads_counted += counts.beads[c];
    const double ci = static_cast<double>(counts.index_beads[c]) / counts.beads[c];
    sum += (ci - mean_fraction) * (ci - mean_fraction);
  }
  const int k = r.cells_counted;
  r.mean_beads_per_cell = k ? static_cast<double>(r.beads_counted) / k : kNaN;
  r.si = (k >= 2 && std::isfinite(mean_fraction)) ? std::sqrt(sum / (k - 1)) : kNaN;
  return r;
}

SegregationResult segregation_index(const Snapshot& s, Layer layer,
                                    const SegregationSettings& settings) {
  return segregation_index(grid_counts(s, layer, settings.grid_cells), whole_bed_fraction(s),
                           settings);
}

double lacey_index(const SegregationResult& r) {
  const double p = r.mean_fraction;
  const double s0 = p * (1 - p);
  if (!std::isfinite(r.si) || !(s0 > 0) || !(r.mean_beads_per_cell > 1)) return kNaN;
  const double sr = s0 / r.mean_beads_per_cell;
  return (s0 - r.si * r.si) / (s0 - sr);
}

}  // namespace tumble::analysis

#include "analysis/AngleOfRepose.hpp"

#include "scenes/Layer.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace tumble::analysis {

namespace {

struct Line {
  double a = 0, b = 0;
  bool ok = false;
};

Line fit(const std::vector<double>& x, const std::vector<double>& y, const std::vector<bool>& use) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!use[i]) continue;
    n += 1; sx += x[i]; sy += y[i]; sxx += x[i] * x[i]; sxy += x[i] * y[i];
  }
  Line l;
  const double den = n * sxx - sx * sx;
  if (n < 3 || !(std::abs(den) > 0)) return l;
  l.b = (n * sxy - sx * sy) / den;
  l.a = (sy - l.b * sx) / n;
  l.ok = true;
  return l;
}

double distance(const Line& l, double x, double y) {
  return std::abs(y - l.a - l.b * x) / std::sqrt(1 + l.b * l.b);
}

}  // namespace

AngleOfRepose dynamic_angle_of_repose(const Snapshot& s, const AngleOfReposeSettings& settings) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  AngleOfRepose r{kNaN, kNaN, kNaN, kNaN, 0};
  const double d = layer_thickness(s);
  const double side = s.drum.inner_diameter_m;
  const double w = settings.bin_width_diameters * d;
  if (!(w > 0) || !(side > 0)) return r;
  const int bins = std::max(1, static_cast<int>(std::ceil(side / w)));
  const LayerSlab slab = layer_slab(Layer::Front, s.drum.depth_m, d);
  std::vector<int> top(bins, -1);
  std::vector<double> top_y(bins, -std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto& p = s.position[i];
    if (!slab.contains(p.z())) continue;
    const double u = (p.x() + 0.5 * side) / w;
    if (u < 0 || u > bins) continue;
    const int b = std::min(bins - 1, static_cast<int>(u));
    const double y = p.y() + s.radius[i];
    if (y > top_y[b]) { top_y[b] = y; top[b] = static_cast<int>(i); }
  }
  int first = -1, last = -1;
  for (int b = 0; b < bins; ++b)
    if (top[b] >= 0) { if (first < 0) first = b; last = b; }
  if (first < 0) return r;
  const double x_lo = s.position[top[first]].x(), x_hi = s.position[top[last]].x();
  const double mid = 0.5 * (x_lo + x_hi), half = 0.5 * settings.fit_fraction * (x_hi - x_lo);
  std::vector<double> xs, ys;
  for (int b = first; b <= last; ++b) {
    if (top[b] < 0) continue;
    const double x = s.position[top[b]].x();
    if (std::abs(x - mid) > half) continue;
    xs.push_back(x);
    ys.push_back(top_y[b]);
  }
  std::vector<bool> use(xs.size(), true);
  Line l = fit(xs, ys, use);
  if (!l.ok) return r;
  auto rms = [&](const Line& line, int& n) {
    double sum = 0;
    n = 0;
    for (std::size_t i = 0; i < xs.size(); ++i)
      if (use[i]) { const double e = distance(line, xs[i], ys[i]); sum += e * e; ++n; }
    return n ? std::sqrt(sum / n) : kNaN;
  };
  int n = 0;
  const double e0 = rms(l, n);
  if (e0 > 0) {
    for (std::size_t i = 0; i < xs.size(); ++i)
      use[i] = distance(l, xs[i], ys[i]) <= settings.outlier_sigma * e0;
    const Line l2 = fit(xs, ys, use);
    if (l2.ok) l = l2;
    else std::fill(use.begin(), use.end(), true);
  }
  r.residual_m = rms(l, n);
  r.points = n;
  r.slope = l.b;
  r.intercept_m = l.a;
  r.angle_deg = std::atan(std::abs(l.b)) * 180.0 / std::numbers::pi;
  return r;
}

}  // namespace tumble::analysis

#include "analysis/Plot.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace tumble::analysis {

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!(hi > lo)) hi = lo + 1;
  const double raw = (hi - lo) / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0}) { step = m * mag; if (step >= raw) break; }
  std::vector<double> t;
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step)
    t.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
  return t;
}

std::array<std::uint8_t, 3> series_colour(std::size_t k) {
  static const std::array<std::array<std::uint8_t, 3>, 8> okabe_ito{{
      {0xe6, 0x9f, 0x00}, {0x56, 0xb4, 0xe9}, {0x00, 0x9e, 0x73}, {0xd5, 0x5e, 0x00},
      {0x00, 0x72, 0xb2}, {0xcc, 0x79, 0xa7}, {0x00, 0x00, 0x00}, {0xf0, 0xe4, 0x42}}};
  return okabe_ito[k % okabe_ito.size()];
}

namespace {

// Ticks whose last one is at or above hi, so the axis ends on a numbered tick.
std::vector<double> covering_ticks(double lo, double hi) {
  auto t = nice_ticks(lo, hi);
  if (t.size() >= 2 && t.back() < hi - 1e-12 * (hi - lo)) t.push_back(t.back() + (t[1] - t[0]));
  return t;
}

struct Canvas {
  cairo_surface_t* surface;
  cairo_t* cr;
  Canvas(int w, int h) {
    surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
    cr = cairo_create(surface);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  }
  ~Canvas() { cairo_destroy(cr); cairo_surface_destroy(surface); }
  void save(const std::string& path) {
    cairo_surface_flush(surface);
    if (cairo_surface_write_to_png(surface, path.c_str()) != CAIRO_STATUS_SUCCESS)
      throw std::runtime_error("cannot write PNG '" + path + "'");
  }
  void colour(const std::array<std::uint8_t, 3>& c) { cairo_set_source_rgb(cr, c[0] / 255.0, c[1] / 255.0, c[2] / 255.0); }
  // Text anchored at (x, y): ax, ay in [0, 1] = left/top .. right/bottom.
  void text(const std::string& s, double x, double y, double size, double ax, double ay, bool vertical = false) {
    cairo_set_font_size(cr, size);
    cairo_text_extents_t e;
    cairo_text_extents(cr, s.c_str(), &e);
    cairo_save(cr);
    cairo_translate(cr, x, y);
    if (vertical) cairo_rotate(cr, -M_PI / 2);
    cairo_move_to(cr, -ax * e.x_advance, -e.y_bearing - ay * e.height);
    cairo_show_text(cr, s.c_str());
    cairo_restore(cr);
  }
};

std::string fmt(double v, double step) {
  char b[32];
  const int dec = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  std::snprintf(b, sizeof b, "%.*f", std::min(dec, 6), v);
  return b;
}

struct Frame {
  double left = 90, right, top = 60, bottom;   // plot area, px
  double x0, x1, y0, y1;                       // data range
  double px(double x) const { return left + (x - x0) / (x1 - x0) * (right - left); }
  double py(double y) const { return bottom - (y - y0) / (y1 - y0) * (bottom - top); }
};

void draw_axes(Canvas& c, const Frame& f, const std::vector<double>& xt, const std::vector<double>& yt,
               const std::string& xl, const std::string& yl, const std::string& title, int w, int h,
               bool x_numbers) {
  cairo_t* cr = c.cr;
  cairo_set_line_width(cr, 1);
  // light grid
  cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
  for (double y : yt) { cairo_move_to(cr, f.left, f.py(y) + 0.5); cairo_line_to(cr, f.right, f.py(y) + 0.5); }
  cairo_stroke(cr);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_rectangle(cr, f.left + 0.5, f.top + 0.5, f.right - f.left, f.bottom - f.top);
  cairo_stroke(cr);
  const double ys = yt.size() > 1 ? yt[1] - yt[0] : 1;
  for (double y : yt) {
    cairo_move_to(cr, f.left, f.py(y) + 0.5);
    cairo_line_to(cr, f.left - 6, f.py(y) + 0.5);
    c.text(fmt(y, ys), f.left - 9, f.py(y), 13, 1.0, 0.5);
  }
  if (x_numbers) {
    const double xs = xt.size() > 1 ? xt[1] - xt[0] : 1;
    for (double x : xt) {
      cairo_move_to(cr, f.px(x) + 0.5, f.bottom);
      cairo_line_to(cr, f.px(x) + 0.5, f.bottom + 6);
      c.text(fmt(x, xs), f.px(x), f.bottom + 9, 13, 0.5, 0.0);
    }
  }
  cairo_stroke(cr);
  c.text(xl, 0.5 * (f.left + f.right), h - 18, 15, 0.5, 1.0);
  c.text(yl, 22, 0.5 * (f.top + f.bottom), 15, 0.5, 0.0, true);
  c.text(title, 0.5 * (f.left + f.right), 20, 17, 0.5, 0.0);
}

double legend_width(Canvas& c, const std::vector<std::string>& labels) {
  cairo_set_font_size(c.cr, 13);
  double wmax = 0;
  for (const auto& l : labels) { cairo_text_extents_t e; cairo_text_extents(c.cr, l.c_str(), &e); wmax = std::max(wmax, e.x_advance); }
  return wmax + 50;
}

// Legend box; inside the plot area's top right corner, or right of it when `outside`.
void draw_legend(Canvas& c, const Frame& f, const std::vector<std::string>& labels,
                 const std::vector<std::array<std::uint8_t, 3>>& colours, const std::vector<bool>& dashed, bool boxes,
                 bool outside = false) {
  cairo_t* cr = c.cr;
  const double bw = legend_width(c, labels), bh = 20.0 * labels.size() + 10;
  const double x = outside ? f.right + 15 : f.right - bw - 10, y = f.top + 10;
  cairo_set_font_size(cr, 13);
  cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
  cairo_rectangle(cr, x, y, bw, bh);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.5, 0.5, 0.5);
  cairo_set_line_width(cr, 1);
  cairo_stroke(cr);
  for (std::size_t k = 0; k < labels.size(); ++k) {
    const double yy = y + 15 + 20.0 * k;
    c.colour(colours[k]);
    if (boxes) { cairo_rectangle(cr, x + 8, yy - 6, 24, 12); cairo_fill(cr); }
    else {
      cairo_set_line_width(cr, 2.5);
      if (dashed[k]) { const double d[] = {6, 4}; cairo_set_dash(cr, d, 2, 0); }
      cairo_move_to(cr, x + 8, yy);
      cairo_line_to(cr, x + 32, yy);
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    c.text(labels[k], x + 40, yy, 13, 0.0, 0.5);
  }
}

}  // namespace

void write_png(const LinePlot& p, const std::string& path) {
  Canvas c(p.width_px, p.height_px);
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const auto& s : p.series)
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        x0 = std::min(x0, s.x[i]); x1 = std::max(x1, s.x[i]);
        y0 = std::min(y0, s.y[i]); y1 = std::max(y1, s.y[i]);
      }
  if (!std::isfinite(x0)) { x0 = 0; x1 = 1; y0 = 0; y1 = 1; }
  if (p.y_from_zero) y0 = std::min(0.0, y0);
  if (!(x1 > x0)) { x0 -= 0.5; x1 += 0.5; }
  if (!(y1 > y0)) y1 = y0 + 1;
  y1 = p.y_max ? *p.y_max : y1 + 0.05 * (y1 - y0);
  const auto xt = nice_ticks(x0, x1), yt = covering_ticks(y0, y1);
  std::vector<std::string> labels;
  for (const auto& s : p.series) labels.push_back(s.label);
  Frame f;
  f.right = p.width_px - 25 - legend_width(c, labels);
  f.bottom = p.height_px - 70;
  f.x0 = std::min(x0, xt.front()); f.x1 = std::max(x1, xt.back());
  f.y0 = std::min(y0, yt.front()); f.y1 = std::max(y1, yt.back());
  draw_axes(c, f, xt, yt, p.x_label, p.y_label, p.title, p.width_px, p.height_px, true);
  cairo_t* cr = c.cr;
  cairo_save(cr);
  cairo_rectangle(cr, f.left, f.top, f.right - f.left, f.bottom - f.top);
  cairo_clip(cr);
  std::vector<std::array<std::uint8_t, 3>> colours;
  std::vector<bool> dashed;
  for (const auto& s : p.series) {
    c.colour(s.colour);
    cairo_set_line_width(cr, 2.5);
    if (s.dashed) { const double d[] = {6, 4}; cairo_set_dash(cr, d, 2, 0); }
    bool pen = false;
    std::size_t n = std::min(s.x.size(), s.y.size()), finite = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) { pen = false; continue; }
      ++finite;
      if (pen) cairo_line_to(cr, f.px(s.x[i]), f.py(s.y[i]));
      else cairo_move_to(cr, f.px(s.x[i]), f.py(s.y[i]));
      pen = true;
    }
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    if (finite <= 30)   // markers for sparse series (one snapshot still shows)
      for (std::size_t i = 0; i < n; ++i)
        if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
          cairo_arc(cr, f.px(s.x[i]), f.py(s.y[i]), 3.5, 0, 2 * M_PI);
          cairo_fill(cr);
        }
    colours.push_back(s.colour);
    dashed.push_back(s.dashed);
  }
  cairo_restore(cr);
  draw_legend(c, f, labels, colours, dashed, false, true);
  c.save(path);
}

void write_png(const BarChart& b, const std::string& path) {
  Canvas c(b.width_px, b.height_px);
  double y1 = 0;
  for (const auto& g : b.groups) for (double v : g.values) if (std::isfinite(v)) y1 = std::max(y1, v);
  if (!(y1 > 0)) y1 = 1;
  y1 *= 1.25;   // room for the legend
  const auto yt = covering_ticks(0, y1);
  Frame f;
  f.right = b.width_px - 30;
  f.bottom = b.height_px - 90;
  f.x0 = 0; f.x1 = std::max<std::size_t>(1, b.groups.size());
  f.y0 = 0; f.y1 = std::max(y1, yt.back());
  draw_axes(c, f, {}, yt, "configuration", b.y_label, b.title, b.width_px, b.height_px, false);
  cairo_t* cr = c.cr;
  const std::size_t ns = b.series_labels.size();
  for (std::size_t g = 0; g < b.groups.size(); ++g) {
    const double gw = f.px(g + 1) - f.px(g);
    const double bw = 0.8 * gw / std::max<std::size_t>(1, ns);
    for (std::size_t k = 0; k < ns && k < b.groups[g].values.size(); ++k) {
      const double v = b.groups[g].values[k];
      if (!std::isfinite(v)) continue;
      const double x = f.px(g) + 0.1 * gw + k * bw;
      c.colour(k < b.colours.size() ? b.colours[k] : series_colour(k));
      cairo_rectangle(cr, x, f.py(v), bw - 2, f.bottom - f.py(v));
      cairo_fill(cr);
      cairo_set_source_rgb(cr, 0, 0, 0);
      c.text(fmt(v, 0.001), x + 0.5 * (bw - 2), f.py(v) - 3, 11, 0.5, 1.0);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    c.text(b.groups[g].label, f.px(g + 0.5), f.bottom + 10, 13, 0.5, 0.0);
  }
  std::vector<std::array<std::uint8_t, 3>> colours;
  for (std::size_t k = 0; k < ns; ++k) colours.push_back(k < b.colours.size() ? b.colours[k] : series_colour(k));
  draw_legend(c, f, b.series_labels, colours, std::vector<bool>(ns, false), true);
  c.save(path);
}

}  // namespace tumble::analysis

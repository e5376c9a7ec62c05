#pragma once
// Plots as PNG files, drawn with cairo: line charts (indices against time, Fig. 9; never-wall
// curves, Fig. 10) and grouped bar charts (FLSI and GSI per configuration, Figs. 4 and 5).
// Axes with ticks and numbers, axis titles with units, a legend (right of a line plot's area,
// inside a bar chart's), a title.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace tumble::analysis {

struct PlotSeries {
  std::string label;
  std::vector<double> x, y;            // NaN points are skipped (the line breaks)
  std::array<std::uint8_t, 3> colour{0, 0, 0};
  bool dashed = false;
};

struct LinePlot {
  std::string title;
  std::string x_label;                 // with unit, e.g. "time (s)"
  std::string y_label;
  std::vector<PlotSeries> series;
  bool y_from_zero = true;             // y axis starts at 0 (indices, shares)
  std::optional<double> y_max;         // fixed top of the y axis (1 for shares); else from data
  int width_px = 1100, height_px = 600;
};

struct BarGroup {
  std::string label;                   // configuration, e.g. "0B 1/8"
  std::vector<double> values;          // one per BarChart::series_labels
};

struct BarChart {
  std::string title;
  std::string y_label;
  std::vector<std::string> series_labels;              // e.g. FLSI, GSI
  std::vector<std::array<std::uint8_t, 3>> colours;    // one per series
  std::vector<BarGroup> groups;
  int width_px = 900, height_px = 600;
};

// Write PNG; std::runtime_error naming the path on failure.
void write_png(const LinePlot& plot, const std::string& path);
void write_png(const BarChart& chart, const std::string& path);

// "Nice" tick values covering [lo, hi], about `target` of them (1, 2, 5 x 10^k steps).
std::vector<double> nice_ticks(double lo, double hi, int target = 6);

// A distinct colour per series index (colour-blind-friendly palette).
std::array<std::uint8_t, 3> series_colour(std::size_t k);

}  // namespace tumble::analysis

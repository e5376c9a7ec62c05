#pragma once
// Image geometry shared by every style: the image is square, the drum axis at its centre.
// Width = height = ceil(px_per_mm * (inner diameter + 2 margin)) rounded up to an even count,
// so the axis falls on a pixel corner at (width / 2, height / 2) (coordinates of Image.hpp).
#include "render/View.hpp"
#include "scenes/Snapshot.hpp"

#include <Eigen/Core>
#include <cmath>
#include <stdexcept>

namespace tumble::render {

struct ImageGeometry {
  int width = 0, height = 0;      // px
  Eigen::Vector2d axis_px{0, 0};  // px, x right, y down
  double px_per_mm = 0;           // px/mm in the front-panel plane
};

// Throws std::invalid_argument for a snapshot without a drum size.
inline ImageGeometry image_geometry(const Snapshot& s, double px_per_mm, double margin_mm) {
  if (!(s.drum.inner_diameter_m > 0) || !(s.drum.depth_m > 0))
    throw std::invalid_argument("snapshot has no drum size (drum_inner_diameter_m, drum_depth_m must be > 0)");
  const double extent_mm = 1e3 * s.drum.inner_diameter_m + 2.0 * margin_mm;
  int n = static_cast<int>(std::ceil(px_per_mm * extent_mm - 1e-9));
  n += n % 2;
  ImageGeometry g;
  g.width = g.height = n;
  g.axis_px = Eigen::Vector2d(0.5 * n, 0.5 * n);
  g.px_per_mm = px_per_mm;
  return g;
}

// A view of that geometry; each style fills in its colours, lights and lens.
inline View base_view(const ImageGeometry& g) {
  View v;
  v.width = g.width;
  v.height = g.height;
  v.px_per_mm = g.px_per_mm;
  v.axis_px = g.axis_px;
  return v;
}

// Image position of a point of the front-panel plane (x, y in mm, drum frame).
inline Eigen::Vector2d to_pixels(const ImageGeometry& g, double x_mm, double y_mm) {
  return {g.axis_px.x() + g.px_per_mm * x_mm, g.axis_px.y() - g.px_per_mm * y_mm};
}

}  // namespace tumble::render

#pragma once
// Dynamic angle of repose (DAR) of the front layer, the angle between the free surface and the
// horizontal (Mesnier et al., Table 4). Method (docs/analysis.md):
//  1. Take the beads of the front layer (scenes/Layer.hpp).
//  2. Cut x in [-D/2, D/2] into bins bin_width_diameters * (largest class diameter) wide; the
//     free-surface point of a bin is the top of its highest bead, (x_i, y_i + r_i).
//  3. Keep the points over the middle fit_fraction of the x span of the occupied bins: the
//     ends, where the surface bends into the wall (and lifted beads rain off baffles), are
//     not the flowing layer's straight part.
//  4. Least-squares line y = a + b x; drop points further than outlier_sigma * RMS from it
//     (stray flying beads) once and fit again.
// DAR = atan(|b|) in degrees; the residual is the RMS perpendicular distance of the kept
// points from the line.
#include "scenes/Snapshot.hpp"

namespace tumble::analysis {

struct AngleOfReposeSettings {
  double bin_width_diameters = 2.0;  // bin width in largest-class diameters, > 0
  double fit_fraction = 0.5;         // share of the occupied x span used for the fit, (0, 1]
  double outlier_sigma = 3.0;        // points beyond this many RMS are dropped once, > 0
};

struct AngleOfRepose {
  double angle_deg = 0;     // deg, atan(|slope|); NaN when fewer than 3 points
  double slope = 0;         // dy/dx of the fitted line (positive: surface rises to +x)
  double intercept_m = 0;   // m, y of the line at x = 0
  double residual_m = 0;    // m, RMS perpendicular distance of the fitted points
  int points = 0;           // surface points in the final fit
};

AngleOfRepose dynamic_angle_of_repose(const Snapshot& s, const AngleOfReposeSettings& settings);

}  // namespace tumble::analysis

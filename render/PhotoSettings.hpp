#pragma once
// The camera model of --style photo: a synthetic photograph of the front (glass) panel, for
// testing the photo pipeline on images whose truth is known. Every parameter with its unit.
// The same settings and seed give the same image, byte for byte, on one build.
#include "render/Image.hpp"

#include <Eigen/Core>
#include <cstdint>

namespace tumble::render {

struct PhotoSettings {
  // Geometry. The calibration (pixels_per_mm, axis_px of recording.yaml) holds in the plane of
  // the front panel; the axis is at the image centre (render/Camera.hpp).
  double px_per_mm = 5.0;          // px/mm in the front-panel plane
  double margin_mm = 10.0;         // image border outside the inner diameter, each side, mm
  double lens_distance_mm = 1000;  // pinhole (lens) to front panel on the drum axis, mm; > 0.
                                   // A point d mm behind the panel is scaled by D / (D + d).
  // Lighting, view frame (x right, y up, z from the drum towards the camera).
  Eigen::Vector3d light_direction{0.0, -0.55, 1.0};  // towards the light: below the camera
  double ambient = 0.35;           // brightness of faces turned away from the light, 0..1
  double specular = 0.18;          // strength of the highlight, 0..1 of full white
  // Beads behind the first layer, seen through its gaps: brightness exp(-k d), d = depth of the
  // bead's nearest point behind the front panel, mm; k in 1/mm.
  double behind_darkening_per_mm = 0.12;
  // Optics and sensor.
  double blur_sigma_px = 0.7;      // Gaussian blur (defocus, lens), standard deviation, px; 0 = none
  double vignetting = 0.25;        // fractional brightness loss at the image corners (cos^4-like
                                   // fall-off 1 - v (r / r_corner)^2), 0..1
  double noise_sigma = 2.5;        // sensor noise, standard deviation in 8-bit levels; 0 = none
  std::uint64_t seed = 1;          // noise seed
  int jpeg_quality = 0;            // recordings: 0 writes PNG frames, 1..100 JPEG (needs libjpeg)
  // Colours of the set-up under the trial's lighting.
  Rgb inside{0x2a, 0x2c, 0x30};    // rear (steel) panel seen through the bed's gaps
  Rgb outside{0x55, 0x57, 0x5a};   // drum frame around the glass
  Rgb rim{0x90, 0x90, 0x90};
  Rgb baffle{0xb0, 0xb3, 0xb8};
  double rim_width_mm = 3.0;       // drawn width of the rim, mm
  int msaa_samples = 4;            // anti-aliasing samples per pixel; 0 = off
};

}  // namespace tumble::render

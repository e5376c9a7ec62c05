#pragma once
// What the GL renderer needs to draw one picture of the drum seen from the front panel: image
// size, the camera (orthographic, or a pinhole at a lens distance), lighting and colours.
// Built from RenderSettings (figure style) or PhotoSettings (photo style); see Camera.hpp.
#include "render/Image.hpp"

#include <Eigen/Core>
#include <cmath>

namespace tumble::render {

struct View {
  int width = 0, height = 0;      // px
  double px_per_mm = 5;           // px/mm in the plane of the front panel (z = +depth/2)
  Eigen::Vector2d axis_px{0, 0};  // image position of the drum axis, px (x right, y down)
  // Lens to front panel, mm. Infinity: orthographic. Finite: a pinhole on the axis; a point at
  // depth d behind the front panel is scaled by D / (D + d) about the axis.
  double lens_distance_mm = INFINITY;

  // Lighting in the view frame (x right, y up, z from the drum towards the camera).
  Eigen::Vector3d light_direction{-0.35, 0.45, 1.0};  // towards the light; need not be unit
  double ambient = 0.3;          // brightness of a face turned away from the light, 0..1
  double specular = 0.0;         // highlight strength, 0..1
  // Brightness factor exp(-k * d) of a bead whose nearest point lies d mm behind the front
  // panel; k in 1/mm, 0 = none.
  double darkening_per_mm = 0.0;

  Rgb inside{0x38, 0x3b, 0x40};   // inside of the drum (background of the bed)
  Rgb outside{0xd9, 0xd9, 0xd9};  // outside the rim
  Rgb rim{0x80, 0x80, 0x80};      // the drum's cylindrical wall seen edge-on
  Rgb baffle{0xa4, 0xa8, 0xad};
  double rim_width_mm = 2.0;      // drawn width of the rim ring, mm

  int msaa_samples = 4;           // multisampling with alpha-to-coverage edges; 0 = off; halved
                                  // while width x height x samples > 50e6 (memory)
};

}  // namespace tumble::render

#pragma once
// Settings of a figure-style layer image (the paper's Figs. 3, 6, 8): an orthographic view
// along the drum axis from the front panel, the beads of one layer drawn as shaded spheres in
// their class colours on a dark neutral disc.
#include "render/Image.hpp"
#include "scenes/Layer.hpp"

namespace tumble::render {

struct RenderSettings {
  Layer layer = Layer::Front;  // which slab (scenes/Layer.hpp); Whole draws every bead
  double px_per_mm = 5.0;      // image scale, px/mm; the image is ceil(px_per_mm * (D + 2 margin)) wide
  double margin_mm = 4.0;      // outside the inner diameter D on each side, mm (holds the rim)
  double rim_width_mm = 2.0;   // drawn width of the rim ring, mm
  int msaa_samples = 4;        // anti-aliasing samples per pixel; 0 = off
  Rgb inside{0x38, 0x3b, 0x40};   // the inside of the drum: dark neutral grey
  Rgb outside{0xd9, 0xd9, 0xd9};  // outside the rim: light grey
  Rgb rim{0x80, 0x80, 0x80};
  Rgb baffle{0xa4, 0xa8, 0xad};
};

}  // namespace tumble::render

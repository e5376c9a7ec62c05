// The triptych of Fig. 8: three layer images side by side with cairo-drawn captions.
#include "render/LayerImage.hpp"

#include <cairo.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace tumble::render {
namespace {

void text_centred(cairo_t* cr, const std::string& text, double cx, double baseline) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  cairo_move_to(cr, cx - 0.5 * e.x_advance, baseline);
  cairo_show_text(cr, text.c_str());
}

}  // namespace

Image render_triptych(const Snapshot& s, const RenderSettings& settings, Renderer* renderer) {
  const Layer layers[3] = {Layer::Front, Layer::Centre, Layer::Rear};
  Image panels[3];
  for (int k = 0; k < 3; ++k) {
    RenderSettings r = settings;
    r.layer = layers[k];
    panels[k] = render_layer(s, r, renderer);
  }
  const int pw = panels[0].width, ph = panels[0].height;
  const double font = std::max(12.0, pw / 28.0);     // px
  const int gap = static_cast<int>(std::ceil(font));
  const int header = static_cast<int>(std::ceil(3.6 * font));
  const int width = 3 * pw + 4 * gap, height = ph + header + gap;

  cairo_surface_t* surf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  if (cairo_surface_status(surf) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("render: cairo cannot allocate a " + std::to_string(width) + " x " +
                             std::to_string(height) + " image");
  cairo_t* cr = cairo_create(surf);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_surface_flush(surf);
  unsigned char* data = cairo_image_surface_get_data(surf);
  const int stride = cairo_image_surface_get_stride(surf);
  for (int k = 0; k < 3; ++k) {
    const int x0 = gap + k * (pw + gap), y0 = header;
    for (int y = 0; y < ph; ++y) {
      auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::size_t>(y0 + y) * stride) + x0;
      const std::uint8_t* src = &panels[k].rgb[static_cast<std::size_t>(y) * pw * 3];
      for (int x = 0; x < pw; ++x)
        row[x] = (std::uint32_t(src[3 * x]) << 16) | (std::uint32_t(src[3 * x + 1]) << 8) | src[3 * x + 2];
    }
  }
  cairo_surface_mark_dirty(surf);

  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_set_font_size(cr, font);
  char title[512];
  std::snprintf(title, sizeof title, "%s    t = %.2f s  (rotation %.2f s)", s.scene_name.c_str(), s.time_s,
                s.rotation_time_s);
  text_centred(cr, title, 0.5 * width, 1.25 * font);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 0.85 * font);
  const double thickness = layer_thickness(s);
  for (int k = 0; k < 3; ++k) {
    const LayerSlab slab = layer_slab(layers[k], s.drum.depth_m, thickness);
    char cap[256];
    std::snprintf(cap, sizeof cap, "%s layer: z %.1f to %.1f mm, %zu beads", layer_name(layers[k]), 1e3 * slab.z_lo,
                  1e3 * slab.z_hi, select_layer(s, layers[k]).size());
    text_centred(cr, cap, gap + k * (pw + gap) + 0.5 * pw, header - 0.8 * font);
  }
  cairo_surface_flush(surf);

  Image out(width, height);
  for (int y = 0; y < height; ++y) {
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + static_cast<std::size_t>(y) * stride);
    for (int x = 0; x < width; ++x)
      out.set(x, y, {std::uint8_t(row[x] >> 16), std::uint8_t(row[x] >> 8), std::uint8_t(row[x])});
  }
  cairo_destroy(cr);
  cairo_surface_destroy(surf);
  return out;
}

}  // namespace tumble::render

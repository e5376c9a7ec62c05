#include "render/LayerImage.hpp"

#include "render/Camera.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace tumble::render {

std::vector<std::size_t> select_layer(const Snapshot& s, Layer layer) {
  std::vector<std::size_t> out;
  if (layer == Layer::Whole) {
    out.resize(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) out[i] = i;
    return out;
  }
  const LayerSlab slab = layer_slab(layer, s.drum.depth_m, layer_thickness(s));
  for (std::size_t i = 0; i < s.size(); ++i)
    if (slab.contains(s.position[i].z())) out.push_back(i);
  return out;
}

void validate(const RenderSettings& r, const Snapshot& s) {
  if (!(r.px_per_mm > 0) || !std::isfinite(r.px_per_mm))
    throw std::invalid_argument("px_per_mm must be > 0 (got " + std::to_string(r.px_per_mm) + ")");
  if (!(r.margin_mm >= 0)) throw std::invalid_argument("margin_mm must be >= 0");
  if (!(r.rim_width_mm >= 0)) throw std::invalid_argument("rim_width_mm must be >= 0");
}

Image render_layer(const Snapshot& s, const RenderSettings& r, Renderer* renderer) {
  validate(r, s);
  const ImageGeometry geo = image_geometry(s, r.px_per_mm, r.margin_mm);
  View v = base_view(geo);
  v.inside = r.inside;
  v.outside = r.outside;
  v.rim = r.rim;
  v.baffle = r.baffle;
  v.rim_width_mm = r.rim_width_mm;
  v.msaa_samples = r.msaa_samples;
  return (renderer ? *renderer : default_renderer()).draw(s, select_layer(s, r.layer), v);
}

}  // namespace tumble::render

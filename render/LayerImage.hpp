#pragma once
// Figure-style images: one layer (front, centre, rear or the whole bed) as the paper draws it.
#include "render/Image.hpp"
#include "render/RenderSettings.hpp"
#include "render/Renderer.hpp"
#include "scenes/Layer.hpp"
#include "scenes/Snapshot.hpp"

#include <cstddef>
#include <vector>

namespace tumble::render {

// Indices of the beads whose centres lie in the layer's slab (scenes/Layer.hpp: thickness =
// largest class diameter, half-open slabs, the front slab closed at the front panel).
std::vector<std::size_t> select_layer(const Snapshot& s, Layer layer);

// Validates settings (px_per_mm > 0, margin >= 0, a drum of positive size) and throws
// std::invalid_argument naming the field otherwise.
void validate(const RenderSettings& settings, const Snapshot& s);

// The layer image. Uses `renderer`, or default_renderer() when null.
Image render_layer(const Snapshot& s, const RenderSettings& settings, Renderer* renderer = nullptr);

// The triptych of Fig. 8: front, centre and rear side by side, each captioned, with the scene
// name and time above (text drawn with cairo). settings.layer is ignored.
Image render_triptych(const Snapshot& s, const RenderSettings& settings, Renderer* renderer = nullptr);

}  // namespace tumble::render

#pragma once
// --style photo: a synthetic photograph of the whole bed through the front panel
// (PhotoSettings.hpp), and the post-processing stages it is made of, callable one by one.
#include "render/Image.hpp"
#include "render/PhotoSettings.hpp"
#include "render/Renderer.hpp"
#include "scenes/Snapshot.hpp"

#include <cstdint>

namespace tumble::render {

// Throws std::invalid_argument naming the field that is out of range.
void validate(const PhotoSettings& p);

// Perspective view of every bead, lit from below, beads behind the first layer darker, then
// blur, vignetting and noise. Uses `renderer`, or default_renderer() when null.
Image render_photo(const Snapshot& s, const PhotoSettings& p, Renderer* renderer = nullptr);

// Post-processing stages (in place).
void gaussian_blur(Image& img, double sigma_px);
void vignette(Image& img, double strength);
void add_noise(Image& img, double sigma_levels, std::uint64_t seed);

}  // namespace tumble::render

#pragma once
// An 8-bit sRGB image in memory: rows top-down, x to the right, 3 bytes (R, G, B) per pixel.
// Image coordinates follow ../shared/formats/RECORDING.md: x right, y down, the top-left corner
// of the image at (0, 0), pixel (i, j) centred on (i + 0.5, j + 0.5).
#include <array>
#include <cstdint>
#include <vector>

namespace tumble::render {

using Rgb = std::array<std::uint8_t, 3>;

struct Image {
  int width = 0;                   // px
  int height = 0;                  // px
  std::vector<std::uint8_t> rgb;   // width * height * 3 bytes, top row first

  Image() = default;
  Image(int w, int h, Rgb fill = {0, 0, 0});
  Rgb at(int x, int y) const {
    const std::uint8_t* p = &rgb[(static_cast<std::size_t>(y) * width + x) * 3];
    return {p[0], p[1], p[2]};
  }
  void set(int x, int y, Rgb c) {
    std::uint8_t* p = &rgb[(static_cast<std::size_t>(y) * width + x) * 3];
    p[0] = c[0]; p[1] = c[1]; p[2] = c[2];
  }
  // Copies src into this image with its top-left corner at (x0, y0), clipped.
  void blit(const Image& src, int x0, int y0);
};

}  // namespace tumble::render

#include "render/Image.hpp"

#include <algorithm>
#include <cstring>

namespace tumble::render {

Image::Image(int w, int h, Rgb fill) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3) {
  for (std::size_t i = 0; i < rgb.size(); i += 3) {
    rgb[i] = fill[0]; rgb[i + 1] = fill[1]; rgb[i + 2] = fill[2];
  }
}

void Image::blit(const Image& src, int x0, int y0) {
  const int xa = std::max(0, x0), xb = std::min(width, x0 + src.width);
  if (xb <= xa) return;
  for (int y = std::max(0, y0); y < std::min(height, y0 + src.height); ++y) {
    std::memcpy(&rgb[(static_cast<std::size_t>(y) * width + xa) * 3],
                &src.rgb[(static_cast<std::size_t>(y - y0) * src.width + (xa - x0)) * 3],
                static_cast<std::size_t>(xb - xa) * 3);
  }
}

}  // namespace tumble::render

#include "render/PhotoImage.hpp"

#include "render/Camera.hpp"
#include "render/LayerImage.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace tumble::render {
namespace {

std::uint8_t to_byte(double v) { return static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L)); }

// SplitMix64: a small, portable generator (std::normal_distribution differs between standard
// libraries, so the noise is drawn here for reproducible images).
struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform() { return (static_cast<double>(next() >> 11) + 0.5) * 0x1.0p-53; }  // (0, 1)
};

}  // namespace

void validate(const PhotoSettings& p) {
  auto need = [](bool ok, const char* field, const char* range) {
    if (!ok) throw std::invalid_argument(std::string("photo setting ") + field + " must be " + range);
  };
  need(p.px_per_mm > 0 && std::isfinite(p.px_per_mm), "px_per_mm", "> 0");
  need(p.margin_mm >= 0, "margin_mm", ">= 0");
  need(p.lens_distance_mm > 0, "lens_distance_mm", "> 0 mm");
  need(p.light_direction.z() > 0.05 * p.light_direction.norm(), "light_direction", "towards the camera (z > 0)");
  need(p.ambient >= 0 && p.ambient <= 1, "ambient", "in [0, 1]");
  need(p.specular >= 0 && p.specular <= 1, "specular", "in [0, 1]");
  need(p.behind_darkening_per_mm >= 0, "behind_darkening_per_mm", ">= 0 1/mm");
  need(p.blur_sigma_px >= 0 && p.blur_sigma_px <= 50, "blur_sigma_px", "in [0, 50] px");
  need(p.vignetting >= 0 && p.vignetting <= 1, "vignetting", "in [0, 1]");
  need(p.noise_sigma >= 0, "noise_sigma", ">= 0 levels");
  need(p.jpeg_quality >= 0 && p.jpeg_quality <= 100, "jpeg_quality", "in [0, 100]");
}

Image render_photo(const Snapshot& s, const PhotoSettings& p, Renderer* renderer) {
  validate(p);
  const ImageGeometry geo = image_geometry(s, p.px_per_mm, p.margin_mm);
  View v = base_view(geo);
  v.lens_distance_mm = p.lens_distance_mm;
  v.light_direction = p.light_direction;
  v.ambient = p.ambient;
  v.specular = p.specular;
  v.darkening_per_mm = p.behind_darkening_per_mm;
  v.inside = p.inside;
  v.outside = p.outside;
  v.rim = p.rim;
  v.baffle = p.baffle;
  v.rim_width_mm = p.rim_width_mm;
  v.msaa_samples = p.msaa_samples;
  Image img = (renderer ? *renderer : default_renderer()).draw(s, select_layer(s, Layer::Whole), v);
  gaussian_blur(img, p.blur_sigma_px);
  vignette(img, p.vignetting);
  add_noise(img, p.noise_sigma, p.seed);
  return img;
}

void gaussian_blur(Image& img, double sigma) {
  if (!(sigma > 0)) return;
  const int r = std::max(1, static_cast<int>(std::ceil(3.0 * sigma)));
  std::vector<double> k(2 * r + 1);
  double sum = 0;
  for (int i = -r; i <= r; ++i) sum += k[i + r] = std::exp(-0.5 * i * i / (sigma * sigma));
  for (double& w : k) w /= sum;
  const int W = img.width, H = img.height;
  std::vector<float> tmp(static_cast<std::size_t>(W) * H * 3);
  for (int y = 0; y < H; ++y)          // horizontal pass, edges clamped
    for (int x = 0; x < W; ++x)
      for (int c = 0; c < 3; ++c) {
        double a = 0;
        for (int i = -r; i <= r; ++i) a += k[i + r] * img.rgb[(static_cast<std::size_t>(y) * W + std::clamp(x + i, 0, W - 1)) * 3 + c];
        tmp[(static_cast<std::size_t>(y) * W + x) * 3 + c] = static_cast<float>(a);
      }
  for (int y = 0; y < H; ++y)          // vertical pass
    for (int x = 0; x < W; ++x)
      for (int c = 0; c < 3; ++c) {
        double a = 0;
        for (int i = -r; i <= r; ++i) a += k[i + r] * tmp[(static_cast<std::size_t>(std::clamp(y + i, 0, H - 1)) * W + x) * 3 + c];
        img.rgb[(static_cast<std::size_t>(y) * W + x) * 3 + c] = to_byte(a);
      }
}

void vignette(Image& img, double strength) {
  if (!(strength > 0)) return;
  const double cx = 0.5 * img.width, cy = 0.5 * img.height, r2c = cx * cx + cy * cy;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
      const double f = 1.0 - strength * (dx * dx + dy * dy) / r2c;
      std::uint8_t* px = &img.rgb[(static_cast<std::size_t>(y) * img.width + x) * 3];
      for (int c = 0; c < 3; ++c) px[c] = to_byte(px[c] * f);
    }
}

void add_noise(Image& img, double sigma, std::uint64_t seed) {
  if (!(sigma > 0)) return;
  SplitMix64 rng{seed * 0x2545f4914f6cdd1dULL + 0x1234567ULL};
  for (std::size_t i = 0; i < img.rgb.size(); i += 2) {   // Box-Muller: two normals per draw
    const double u1 = rng.uniform(), u2 = rng.uniform();
    const double m = sigma * std::sqrt(-2.0 * std::log(u1));
    img.rgb[i] = to_byte(img.rgb[i] + m * std::cos(2.0 * M_PI * u2));
    if (i + 1 < img.rgb.size()) img.rgb[i + 1] = to_byte(img.rgb[i + 1] + m * std::sin(2.0 * M_PI * u2));
  }
}

}  // namespace tumble::render

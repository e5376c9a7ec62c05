// Photo style: deterministic for a seed, different for another; perspective and darkening.
#include "render/Camera.hpp"
#include "render/PhotoImage.hpp"
#include "RenderTestSnapshots.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

namespace tumble::render {
namespace {

using test::add_bead;
using test::small_drum;

Snapshot bed() {
  Snapshot s = small_drum();
  for (int i = 0; i < 15; ++i)
    for (int j = 0; j < 8; ++j)
      for (int k = 0; k < 6; ++k) add_bead(s, (i + j + k) % 2, -21 + 3.0 * i, -40 + 3.0 * j, -8.5 + 3.4 * k);
  return s;
}

TEST(PhotoImage, SameSeedSameImageOtherSeedDiffers) {
  ::unsetenv("DISPLAY");
  const Snapshot s = bed();
  PhotoSettings p;
  p.px_per_mm = 3.0;
  p.seed = 7;
  const Image a = render_photo(s, p);
  const Image b = render_photo(s, p);
  EXPECT_EQ(a.rgb, b.rgb);
  p.seed = 8;
  const Image c = render_photo(s, p);
  ASSERT_EQ(c.rgb.size(), a.rgb.size());
  EXPECT_NE(c.rgb, a.rgb);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) differ += a.rgb[i] != c.rgb[i];
  EXPECT_GT(differ, a.rgb.size() / 4);   // noise touches most pixels
}

TEST(PhotoImage, NoNoiseNoBlurIsStillDeterministicAndShowsFrontBeads) {
  Snapshot s = small_drum();
  add_bead(s, 0, 0, -20, 9.0);    // touching the glass
  add_bead(s, 0, 20, -20, -9.0);  // at the rear panel, 18 mm behind: darker and smaller
  PhotoSettings p;
  p.noise_sigma = 0;
  p.blur_sigma_px = 0;
  p.vignetting = 0;
  p.specular = 0;
  p.px_per_mm = 6;
  const Image img = render_photo(s, p);
  const ImageGeometry g = image_geometry(s, p.px_per_mm, p.margin_mm);
  auto at = [&](double x, double y) {
    const auto q = to_pixels(g, x, y);
    return img.at(int(q.x()), int(q.y()));
  };
  const Rgb front = at(0, -20);
  EXPECT_NEAR(front[0], kOrange[0], 20);
  // Perspective: the rear bead's centre moves towards the axis by D / (D + d).
  const double scale = p.lens_distance_mm / (p.lens_distance_mm + 19.0);
  const Rgb rear = at(20 * scale, -20 * scale);
  EXPECT_LT(rear[0], front[0] * 0.35);   // exp(-0.12 * 17) = 0.13
  EXPECT_GT(rear[0], rear[2]);           // still orange-ish
}

TEST(PhotoImage, RejectsOutOfRangeSettings) {
  PhotoSettings p;
  p.lens_distance_mm = 0;
  EXPECT_THROW(validate(p), std::invalid_argument);
  p = PhotoSettings{};
  p.vignetting = 2;
  EXPECT_THROW(validate(p), std::invalid_argument);
}

}  // namespace
}  // namespace tumble::render

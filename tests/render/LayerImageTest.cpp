// Figure-style layer images: colours at bead centres, background, image size, layer selection,
// rendering with DISPLAY unset.
#include "render/Camera.hpp"
#include "render/ImageIO.hpp"
#include "render/LayerImage.hpp"
#include "RenderTestSnapshots.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

namespace tumble::render {
namespace {

using test::add_bead;
using test::small_drum;

int max_channel_diff(Rgb a, Rgb b) {
  int d = 0;
  for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a[c]) - int(b[c])));
  return d;
}

Rgb pixel_at_mm(const Image& img, const ImageGeometry& g, double x_mm, double y_mm) {
  const Eigen::Vector2d p = to_pixels(g, x_mm, y_mm);
  return img.at(static_cast<int>(std::floor(p.x())), static_cast<int>(std::floor(p.y())));
}

// Front layer of small_drum: z in [7, 10] mm (thickness 3 mm = large diameter).
Snapshot known_beads() {
  Snapshot s = small_drum();
  add_bead(s, 0, -20, -10, 9.0);
  add_bead(s, 1, 10, -25, 8.4);
  add_bead(s, 0, 25, 5, 8.9);
  add_bead(s, 1, -5, 30, 8.5);
  add_bead(s, 0, 0, 0, 0.0);     // centre layer only
  return s;
}

TEST(LayerImage, WorksWithDisplayUnset) {
  ::unsetenv("DISPLAY");
  ::unsetenv("WAYLAND_DISPLAY");
  // A fresh context created after DISPLAY is gone (not the process-wide one, which another
  // test may have made first).
  Renderer renderer(make_gl_context());
  EXPECT_NE(renderer.context().description().find("OSMesa"), std::string::npos);
  const Snapshot s = known_beads();
  RenderSettings r;
  const Image img = render_layer(s, r, &renderer);
  EXPECT_GT(img.width, 0);
  const ImageGeometry g = image_geometry(s, r.px_per_mm, r.margin_mm);
  EXPECT_EQ(pixel_at_mm(img, g, 30, 30), r.inside);
}

TEST(LayerImage, BeadCentresHaveClassColourAndBackgroundDoesNot) {
  const Snapshot s = known_beads();
  RenderSettings r;
  r.px_per_mm = 6.0;
  const Image img = render_layer(s, r);
  const ImageGeometry g = image_geometry(s, r.px_per_mm, r.margin_mm);
  for (std::size_t i = 0; i < 4; ++i) {
    const Rgb want = s.classes[s.cls[i]].colour;
    const Rgb got = pixel_at_mm(img, g, 1e3 * s.position[i].x(), 1e3 * s.position[i].y());
    // Shading tolerance: the sampled pixel's centre lies up to 0.7 px (0.12 radii at 6 px/mm
    // for a 2 mm bead) from the sphere's front-facing point, where the shading is exact.
    EXPECT_LE(max_channel_diff(got, want), 16) << "bead " << i;
    for (const auto& c : s.classes) {
      if (c.colour != want) {
        EXPECT_GT(max_channel_diff(got, c.colour), 60) << "bead " << i;
      }
    }
  }
  // The centre-layer bead at the axis is not drawn in the front layer.
  EXPECT_EQ(pixel_at_mm(img, g, 0, 0), r.inside);
  // Away from beads: the inside colour, far from every class colour.
  for (auto [x, y] : {std::pair{30.0, 30.0}, {-30.0, 20.0}, {0.0, -40.0}, {15.0, 15.0}}) {
    const Rgb got = pixel_at_mm(img, g, x, y);
    EXPECT_EQ(got, r.inside) << x << "," << y;
    for (const auto& c : s.classes) EXPECT_GT(max_channel_diff(got, c.colour), 40);
  }
  EXPECT_EQ(img.at(0, 0), r.outside);
}

TEST(LayerImage, ImageSizeFollowsPxPerMm) {
  const Snapshot s = known_beads();
  for (double k : {2.0, 5.0, 7.5}) {
    RenderSettings r;
    r.px_per_mm = k;
    const Image img = render_layer(s, r);
    const int expect = static_cast<int>(std::ceil(k * (100.0 + 2 * r.margin_mm) - 1e-9));
    EXPECT_NEAR(img.width, expect, 1) << k;
    EXPECT_EQ(img.width % 2, 0);
    EXPECT_EQ(img.height, img.width);
    EXPECT_EQ(img.rgb.size(), std::size_t(img.width) * img.height * 3);
  }
}

TEST(LayerImage, BeadRadiusInPixelsFollowsPxPerMm) {
  Snapshot s = small_drum();
  add_bead(s, 1, 0, 0, 9.0);   // 3 mm bead at the axis
  RenderSettings r;
  r.px_per_mm = 10.0;
  r.msaa_samples = 0;
  const Image img = render_layer(s, r);
  const ImageGeometry g = image_geometry(s, r.px_per_mm, r.margin_mm);
  int run = 0;
  const int y = static_cast<int>(g.axis_px.y());
  for (int x = 0; x < img.width; ++x) run += img.at(x, y) != r.inside && img.at(x, y) != r.outside && img.at(x, y) != r.rim;
  EXPECT_NEAR(run, 30, 2);
}

TEST(LayerSelection, TakesExactlyTheSlabIncludingBoundaryRule) {
  Snapshot s = small_drum();   // depth 20 mm, thickness 3 mm
  // front slab [7, 10] closed at the panel; centre [-1.5, 1.5); rear [-10, -7)
  const double zs[] = {10.0, 7.0, 6.999, 1.5, -1.5, 1.4999, -1.5001, -7.0, -7.0001, -10.0, 3.0};
  for (double z : zs) add_bead(s, 0, 0, 0, z);
  auto z_of = [&](const std::vector<std::size_t>& idx) {
    std::vector<double> out;
    for (auto i : idx) out.push_back(std::round(1e7 * s.position[i].z()) / 1e4);
    return out;
  };
  EXPECT_EQ(z_of(select_layer(s, Layer::Front)), (std::vector<double>{10.0, 7.0}));
  EXPECT_EQ(z_of(select_layer(s, Layer::Centre)), (std::vector<double>{-1.5, 1.4999}));
  EXPECT_EQ(z_of(select_layer(s, Layer::Rear)), (std::vector<double>{-7.0001, -10.0}));
  EXPECT_EQ(select_layer(s, Layer::Whole).size(), s.size());
}

TEST(LayerImage, BafflesAreDrawnAtTheDrumAngle) {
  Snapshot s = small_drum();
  s.drum.baffles = 4;
  s.drum.baffle_height_m = 0.010;
  s.drum.baffle_thickness_m = 0.002;
  s.drum.angle_rad = 0.5;
  RenderSettings r;
  const Image img = render_layer(s, r);
  const ImageGeometry g = image_geometry(s, r.px_per_mm, r.margin_mm);
  for (int k = 0; k < 4; ++k) {
    const double a = 0.5 + k * M_PI / 2;
    EXPECT_EQ(pixel_at_mm(img, g, 45 * std::cos(a), 45 * std::sin(a)), r.baffle) << k;
    EXPECT_EQ(pixel_at_mm(img, g, 35 * std::cos(a), 35 * std::sin(a)), r.inside) << k;
  }
}

TEST(LayerImage, TriptychIsThreePanelsWide) {
  const Snapshot s = known_beads();
  RenderSettings r;
  r.px_per_mm = 3.0;
  const Image one = render_layer(s, r);
  const Image tri = render_triptych(s, r);
  EXPECT_GT(tri.width, 3 * one.width);
  EXPECT_GT(tri.height, one.height);
}

TEST(ImageIO, PngRoundTripKeepsPixelsAndText) {
  const Snapshot s = known_beads();
  RenderSettings r;
  r.px_per_mm = 2.0;
  const Image img = render_layer(s, r);
  const auto path = (std::filesystem::temp_directory_path() / "tumble_render_test.png").string();
  write_png(img, path, {{"time_s", "1.5"}, {"layer", "front"}});
  TextChunks text;
  const Image back = read_png(path, &text);
  EXPECT_EQ(back.width, img.width);
  EXPECT_EQ(back.rgb, img.rgb);
  ASSERT_EQ(text.size(), 2u);
  EXPECT_EQ(text[0].first, "time_s");
  EXPECT_EQ(text[1].second, "front");
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace tumble::render

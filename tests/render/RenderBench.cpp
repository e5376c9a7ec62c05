// Benchmark (not a test: DISABLED_ so the suite stays fast). Run with
//   build/tests/test_render --gtest_also_run_disabled_tests --gtest_filter='RenderBench.*'
// Prints wall time per stage and the peak resident memory (getrusage) for the 113,265-bead
// bi-density bed at 5 px/mm; with TUMBLE_BENCH_SNAPSHOT=path it also writes the snapshot there
// (for timing the `tumble render` command itself). Results: docs/performance.md, "Rendering".
#include "render/ImageIO.hpp"
#include "render/LayerImage.hpp"
#include "render/PhotoImage.hpp"
#include "SyntheticBed.hpp"
#include "scenes/SnapshotIO.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sys/resource.h>

namespace tumble::render {
namespace {

double peak_rss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;   // Linux: KiB
}

template <class F>
double best_of(int n, F&& f) {
  double best = 1e30;
  for (int i = 0; i < n; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

TEST(RenderBench, DISABLED_BiDensityBed113k) {
  const double rss0 = peak_rss_mib();
  const Snapshot s = test::bidensity_bed();
  ASSERT_EQ(s.size(), 113265u);
  if (const char* p = std::getenv("TUMBLE_BENCH_SNAPSHOT")) write_snapshot(s, p);
  RenderSettings r;
  r.px_per_mm = 5.0;
  Image img;
  const double t_ctx = best_of(1, [&] { default_renderer(); });
  const double rss1 = peak_rss_mib();
  const double t_front = best_of(3, [&] { r.layer = Layer::Front; img = render_layer(s, r); });
  const std::size_t front_n = select_layer(s, Layer::Front).size();
  const double t_whole = best_of(3, [&] { r.layer = Layer::Whole; img = render_layer(s, r); });
  const double t_tri = best_of(3, [&] { img = render_triptych(s, r); });
  const auto png = (std::filesystem::temp_directory_path() / "tumble_bench_triptych.png").string();
  const double t_png = best_of(3, [&] { write_png(img, png, {{"layer", "all"}}); });
  PhotoSettings p;
  p.px_per_mm = 5.0;
  const double t_photo = best_of(3, [&] { img = render_photo(s, p); });
  std::printf("beads %zu (front layer %zu), image %d px square per layer, LP_NUM_THREADS=%s, %s\n", s.size(), front_n,
              render_layer(s, r).width, std::getenv("LP_NUM_THREADS") ? std::getenv("LP_NUM_THREADS") : "-",
              default_renderer().context().description().c_str());
  std::printf("context+shaders %.3f s | front layer %.3f s | whole bed (all beads drawn) %.3f s | triptych %.3f s | "
              "PNG of triptych %.3f s | photo (whole bed + blur, vignette, noise) %.3f s\n",
              t_ctx, t_front, t_whole, t_tri, t_png, t_photo);
  std::printf("peak RSS: %.0f MiB after building the bed, %.0f MiB after the GL context, %.0f MiB at the end\n", rss0,
              rss1, peak_rss_mib());
  std::filesystem::remove(png);
}

}  // namespace
}  // namespace tumble::render

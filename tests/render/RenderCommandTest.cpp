// The `tumble render` command end to end on a tiny run directory.
#include "render/ImageIO.hpp"
#include "RenderTestSnapshots.hpp"
#include "scenes/SnapshotIO.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace tumble::render {
namespace {

namespace fs = std::filesystem;

struct RunDir {
  fs::path root = fs::temp_directory_path() / ("tumble_render_cmd_" + std::to_string(::getpid()));
  RunDir() {
    fs::create_directories(root / "snapshots");
    for (int k = 0; k < 3; ++k) {
      Snapshot s = test::small_drum();
      s.time_s = 1.0 + k;
      s.rotation_time_s = k - 1.0;   // the first is before rotation starts
      s.step = k * 100;
      test::add_bead(s, 0, -10 + 10 * k, -30, 9.0);
      test::add_bead(s, 1, 5, -35, 0.0);
      char name[64];
      std::snprintf(name, sizeof name, "snap_%06d.txt", k);
      write_snapshot(s, (root / "snapshots" / name).string());
    }
  }
  ~RunDir() { fs::remove_all(root); }
};

int tumble(const std::string& args) {
  const std::string cmd = "env -u DISPLAY " TUMBLE_BINARY " " + args + " > /dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string text_of(const TextChunks& t, const std::string& key) {
  for (const auto& [k, v] : t) if (k == key) return v;
  return {};
}

TEST(RenderCommand, PicksNearestSnapshotAndWritesTextChunks) {
  RunDir run;
  const std::string out = (run.root / "front.png").string();
  ASSERT_EQ(tumble("render " + run.root.string() + " --time 2.2 --layer front --px-per-mm 2 --out " + out), 0);
  TextChunks text;
  const Image img = read_png(out, &text);
  EXPECT_EQ(img.width, 216);   // 2 px/mm x (100 + 2 x 4) mm
  EXPECT_EQ(text_of(text, "time_s"), "2");
  EXPECT_EQ(text_of(text, "layer"), "front");
  EXPECT_EQ(text_of(text, "scene"), "test-drum");
  EXPECT_EQ(text_of(text, "tumble_version"), TUMBLE_VERSION);
  // default: the last snapshot, triptych
  ASSERT_EQ(tumble("render " + run.root.string() + " --px-per-mm 2 --out " + out), 0);
  text.clear();
  EXPECT_GT(read_png(out, &text).width, 3 * 216);
  EXPECT_EQ(text_of(text, "time_s"), "3");
}

TEST(RenderCommand, FramesAndRecording) {
  RunDir run;
  ASSERT_EQ(tumble("render " + run.root.string() + " --layer centre --px-per-mm 1 --frames " + (run.root / "fr").string()), 0);
  EXPECT_TRUE(fs::exists(run.root / "fr" / "frame_000002.png"));
  const fs::path rec = run.root / "rec";
  ASSERT_EQ(tumble("render " + run.root.string() + " --px-per-mm 2 --recording " + rec.string()), 0);
  std::ifstream in(rec / "recording.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string y = ss.str();
  EXPECT_NE(y.find("format: tumble-recording/1"), std::string::npos);
  EXPECT_NE(y.find("pixels_per_mm: 2"), std::string::npos);
  EXPECT_NE(y.find("axis_px: [120, 120]"), std::string::npos);   // photo margin 10 mm
  EXPECT_EQ(y.find("time_s: -1"), std::string::npos);   // frames start with the rotation
  EXPECT_NE(y.find("time_s: 0\n"), std::string::npos);
  EXPECT_TRUE(fs::exists(rec / "frames" / "frame_000001.png"));
  EXPECT_TRUE(fs::exists(rec / "frames" / "frame_000001.csv"));
}

TEST(RenderCommand, BadInputExitsTwo) {
  RunDir run;
  EXPECT_EQ(tumble("render " + run.root.string() + " --layer middle --out x.png"), 2);
  EXPECT_EQ(tumble("render /nonexistent/run --out x.png"), 2);
  EXPECT_EQ(tumble("render " + run.root.string()), 2);   // no output given
}

}  // namespace
}  // namespace tumble::render

// Run-level analysis: a run directory of snapshots -> indices.csv, summary.json, PNG plots;
// and the real `tumble analyze` program on it, on a foreign dump, and on bad input.
#include "analysis/Plot.hpp"
#include "analysis/RunAnalysis.hpp"
#include "scenes/SnapshotIO.hpp"
#include "SyntheticBed.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

using namespace tumble;
using namespace tumble::analysis;
namespace fs = std::filesystem;

namespace {

const std::string kData = std::string(TUMBLE_TEST_DATA) + "/analysis/";

// A run directory of three snapshots, the bed unmixing over time (small beads to the left).
std::string make_run(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  fs::create_directories(dir / "snapshots");
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1), u01(0, 1);
  for (int k = 0; k < 3; ++k) {
    Snapshot s = test::empty_drum();
    s.time_s = 2.0 * k;
    s.rotation_time_s = 2.0 * k - 1.0;
    while (s.size() < 8000) {
      const double x = 0.15 * u(rng), y = 0.15 * u(rng), z = 0.0205 * u(rng);
      if (x * x + y * y > 0.145 * 0.145 || y > -0.05 + 0.5 * x) continue;
      const double p_small = 0.77 + 0.2 * k * (x < 0 ? 1 : -1) * 0.5;
      test::add_bead(s, u01(rng) < p_small ? 0 : 1, x, y, z);
      s.first_wall_contact_s.back() = u01(rng) < 0.3 ? u01(rng) * 5 : Snapshot::kNone;
    }
    s.contacts = {{1, 2}, {2, 3}};
    char name_buf[64];
    std::snprintf(name_buf, sizeof name_buf, "snap_%06d.txt", k);
    write_snapshot(s, (dir / "snapshots" / name_buf).string());
  }
  return dir.string();
}

int run(const std::string& args) {
  const std::string cmd = std::string(TUMBLE_BINARY) + " " + args + " > /dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

}  // namespace

TEST(RunAnalysis, RunDirectoryGivesCsvJsonAndPlots) {
  const std::string dir = make_run("tumble_analysis_run");
  const auto in = open_input(dir, InputFormat::Auto, nullptr);
  ASSERT_EQ(in.size(), 3u);
  const auto r = analyse(in, AnalysisSettings{});
  ASSERT_EQ(r.sets.size(), 3u);
  EXPECT_LT(r.sets[0].gsi.si, r.sets[2].gsi.si);   // unmixing shows
  const auto out = write_report(r, dir + "/analysis");
  ASSERT_EQ(out.size(), 4u);
  for (const auto& f : out) EXPECT_GT(fs::file_size(f), 300u) << f;
  std::ifstream js(dir + "/analysis/summary.json");
  const auto j = nlohmann::json::parse(js);
  for (const char* key : {"time_s", "GSI", "FLSI", "CLSI", "RLSI", "FSB_front", "DAR_deg", "lacey", "never_wall", "K"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_DOUBLE_EQ(j["time_s"].get<double>(), 4.0);
  EXPECT_TRUE(j["never_wall"].contains("small"));
  EXPECT_EQ(j["K"]["GSI"].get<int>(), r.sets[2].gsi.cells_counted);
  std::ifstream csv(dir + "/analysis/indices.csv");
  std::string line;
  int lines = 0;
  while (std::getline(csv, line)) ++lines;
  EXPECT_EQ(lines, 4);
}

TEST(RunAnalysis, NiceTicks) {
  const auto t = nice_ticks(0, 0.57);
  ASSERT_GE(t.size(), 4u);
  EXPECT_DOUBLE_EQ(t.front(), 0.0);
  EXPECT_NEAR(t[1] - t[0], 0.1, 1e-12);
}

TEST(AnalyzeCommand, RunDumpCompareAndBadInput) {
  const std::string dir = make_run("tumble_analysis_cli");
  EXPECT_EQ(run("analyze " + dir + " --json"), 0);
  EXPECT_TRUE(fs::exists(dir + "/analysis/never_wall.png"));
  const std::string out = (fs::temp_directory_path() / "tumble_analysis_cli_dump").string();
  EXPECT_EQ(run("analyze " + kData + "sample_liggghts.dump --drum " + kData + "sample_liggghts.yaml --grid 10 --out " + out), 0);
  EXPECT_TRUE(fs::exists(out + "/summary.json"));
  // Command-line drum instead of a file.
  EXPECT_EQ(run("analyze " + kData + "sample_liggghts.dump --drum-diameter 0.1 --drum-depth 0.012 --axis x --up +z"
                " --centre 0.1,0.2,0.3 --timestep 1e-5 --class 1:small:0.002 --class 2:large:0.003 --out " + out), 0);
  const std::string cmp = (fs::temp_directory_path() / "tumble_analysis_cli_cmp").string();
  EXPECT_EQ(run("analyze --compare " + dir + " " + kData + "sample_snapshot.txt --out " + cmp), 0);
  EXPECT_TRUE(fs::exists(cmp + "/compare.png"));
  EXPECT_EQ(run("analyze " + kData + "sample_liggghts.dump"), 2);          // no drum
  EXPECT_EQ(run("analyze /nonexistent/run"), 2);
  EXPECT_EQ(run("analyze " + dir + " --grid 1"), 2);
}

// LIGGGHTS/LAMMPS dump and EDEM CSV readers: the same beads as tests/data/analysis/
// sample_snapshot.txt (in other axes, units, column orders) give the same indices.
#include "analysis/EdemCsv.hpp"
#include "analysis/IndexSet.hpp"
#include "analysis/LammpsDump.hpp"
#include "analysis/RunAnalysis.hpp"
#include "scenes/InputError.hpp"
#include "scenes/SnapshotIO.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace tumble;
using namespace tumble::analysis;

namespace {

const std::string kData = std::string(TUMBLE_TEST_DATA) + "/analysis/";

void expect_same(double a, double b, const char* what) {
  if (std::isnan(a) || std::isnan(b)) EXPECT_EQ(std::isnan(a), std::isnan(b)) << what;
  else EXPECT_NEAR(a, b, 1e-12) << what;
}

void expect_same_indices(const Snapshot& native, const Snapshot& foreign) {
  AnalysisSettings set;
  set.grid.grid_cells = 10;
  const IndexSet a = compute_indices(native, set), b = compute_indices(foreign, set);
  ASSERT_GT(a.gsi.cells_counted, 5);
  ASSERT_GT(a.flsi.cells_counted, 5);
  EXPECT_GT(a.gsi.si, 0);
  EXPECT_EQ(a.gsi.cells_counted, b.gsi.cells_counted);
  EXPECT_EQ(a.flsi.cells_counted, b.flsi.cells_counted);
  EXPECT_EQ(a.clsi.cells_counted, b.clsi.cells_counted);
  EXPECT_EQ(a.rlsi.cells_counted, b.rlsi.cells_counted);
  expect_same(a.gsi.si, b.gsi.si, "GSI");
  expect_same(a.flsi.si, b.flsi.si, "FLSI");
  expect_same(a.clsi.si, b.clsi.si, "CLSI");
  expect_same(a.rlsi.si, b.rlsi.si, "RLSI");
  expect_same(a.fsb_front, b.fsb_front, "FSB front");
  expect_same(a.fsb_rear, b.fsb_rear, "FSB rear");
  expect_same(a.lacey, b.lacey, "Lacey");
  EXPECT_NEAR(a.dar.angle_deg, b.dar.angle_deg, 1e-9);
  EXPECT_TRUE(std::isfinite(a.dar.angle_deg));   // sparse sample: accuracy is tested elsewhere
  // The sample has fewer small beads at the front panel than in the bed.
  EXPECT_LT(a.fsb_front, a.fsb_whole);
}

}  // namespace

TEST(LammpsDump, SameIndicesAsNativeSnapshot) {
  const Snapshot native = read_snapshot(kData + "sample_snapshot.txt");
  const ForeignSettings fs = load_foreign_settings(kData + "sample_liggghts.yaml");
  const auto frames = read_lammps_dump(kData + "sample_liggghts.dump", fs);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_DOUBLE_EQ(frames[0].time_s, 0.5);
  EXPECT_DOUBLE_EQ(frames[1].time_s, 1.0);
  ASSERT_EQ(frames[1].size(), native.size());
  EXPECT_EQ(frames[1].classes.at(0).name, "small");
  EXPECT_NEAR((frames[1].position[7] - native.position[7]).norm(), 0, 1e-12);
  EXPECT_DOUBLE_EQ(frames[1].radius[7], native.radius[7]);
  expect_same_indices(native, frames[1]);
}

TEST(EdemCsv, SameIndicesAsNativeSnapshot) {
  const Snapshot native = read_snapshot(kData + "sample_snapshot.txt");
  const ForeignSettings fs = load_foreign_settings(kData + "sample_edem.yaml");
  const auto frames = read_edem_csv(kData + "sample_edem.csv", fs);
  ASSERT_EQ(frames.size(), 2u);
  ASSERT_EQ(frames[1].size(), native.size());
  EXPECT_NEAR((frames[1].position[11] - native.position[11]).norm(), 0, 1e-12);
  EXPECT_NEAR(frames[1].radius[11], native.radius[11], 1e-15);
  expect_same_indices(native, frames[1]);
}

TEST(LammpsDump, AutoClassesFromTypesAndRadii) {
  ForeignSettings fs = load_foreign_settings(kData + "sample_liggghts.yaml");
  fs.classes.clear();
  fs.index_class.reset();
  const auto frames = read_lammps_dump(kData + "sample_liggghts.dump", fs);
  ASSERT_EQ(frames[1].classes.size(), 2u);
  EXPECT_EQ(frames[1].classes[0].name, "type1");
  EXPECT_NEAR(frames[1].classes[1].diameter_m, 0.003, 1e-12);
}

namespace {

std::string write_temp(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / ("tumble_analysis_" + name);
  std::ofstream(p) << text;
  return p.string();
}

}  // namespace

TEST(ForeignInput, BadDumpNamesFileLineAndKey) {
  const std::string p = write_temp("bad.dump",
      "ITEM: TIMESTEP\n10\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n0 1\n"
      "ITEM: ATOMS id type x y z\n1 1 0 0 0\n2 1 0 zero 0\n");
  try {
    read_lammps_frames(p);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), p);
    EXPECT_EQ(e.line(), 11);
    EXPECT_EQ(e.key(), "y");
  }
  const std::string q = write_temp("noid.dump", "ITEM: TIMESTEP\n10\nITEM: NUMBER OF ATOMS\n0\nITEM: ATOMS type x y z\n");
  EXPECT_THROW(read_lammps_frames(q), InputError);
}

TEST(ForeignInput, BadSettingsNameFileLineAndKey) {
  const std::string p = write_temp("bad.yaml", "drum:\n  diameter_m: 0.3\n  axis: w\n");
  try {
    load_foreign_settings(p);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.key(), "drum.axis");
  }
  ForeignSettings s = load_foreign_settings(kData + "sample_liggghts.yaml");
  s.up = "+x";   // along the axis
  EXPECT_THROW(validate(s), InputError);
  s.up.reset();
  s.drum_depth_m = 0;
  try { validate(s); FAIL(); } catch (const InputError& e) { EXPECT_EQ(e.key(), "drum.depth_m"); }
  // A type without a class.
  s = load_foreign_settings(kData + "sample_liggghts.yaml");
  s.classes.pop_back();
  try {
    read_lammps_dump(kData + "sample_liggghts.dump", s);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "type");
  }
  EXPECT_THROW(parse_class_spec("1:small"), InputError);
  EXPECT_DOUBLE_EQ(parse_class_spec("1:small:0.002:CA").diameter_m, 0.002);
}

TEST(ForeignInput, EdemMissingColumnNamesTheSettingsKey) {
  ForeignSettings s = load_foreign_settings(kData + "sample_edem.yaml");
  s.edem.columns["x"] = "Position X";
  try {
    read_edem_csv(kData + "sample_edem.csv", s);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "edem.columns.x");
    EXPECT_EQ(e.line(), 2);
  }
}

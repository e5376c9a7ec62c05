// Bad foreign input, table-driven (docs/reliability.md, "Bad input"): LAMMPS / LIGGGHTS dumps,
// EDEM CSV exports and drum settings files go through the real `tumble analyze`, which must
// exit with status 2 (never a signal) and print one message naming the file and what is
// wrong. With TUMBLE_CATALOGUE=FILE set, each case appends a catalogue row to FILE.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

namespace fs = std::filesystem;

#include "tests/BadInputHarness.hpp"

using namespace tumble::test;

namespace {


// ---- inputs --------------------------------------------------------------------------------

const std::string kLammps =
    "ITEM: TIMESTEP\n"
    "100\n"
    "ITEM: TIME\n"
    "0.001\n"
    "ITEM: NUMBER OF ATOMS\n"
    "3\n"
    "ITEM: BOX BOUNDS ff ff ff\n"
    "-0.05 0.05\n"
    "-0.05 0.05\n"
    "-0.0075 0.0075\n"
    "ITEM: ATOMS id type x y z radius\n"
    "1 1 0.01 -0.02 0.001 0.001\n"
    "2 2 -0.01 -0.03 0.002 0.0015\n"
    "3 1 0.0 -0.04 -0.003 0.001\n";

const std::string kEdem =
    "Time,ID,Type,Radius,Position X,Position Y,Position Z\n"
    "0.5,1,CA2,0.001,0.01,-0.02,0.001\n"
    "0.5,2,CA3,0.0015,-0.01,-0.03,0.002\n"
    "1.0,1,CA2,0.001,0.011,-0.02,0.001\n";

const std::string kSettings =
    "drum: {diameter_m: 0.1, depth_m: 0.015, axis: z, front: \"+\", up: \"+y\"}\n"
    "length_unit_m: 1\n"
    "edem:\n"
    "  header_line: 1\n"
    "  columns: {time: Time, id: ID, type: Type, radius: Radius, x: Position X, y: Position Y, z: Position Z,\n"
    "            vx: ~, vy: ~, vz: ~, wx: ~, wy: ~, wz: ~}\n";

struct Case {
  std::string id;
  std::string what;
  std::string format;      // lammps or edem
  std::string data;        // the dump or CSV
  std::string settings;    // the settings file (EDEM cases, and settings cases)
  bool names_settings;     // the message must name the settings file rather than the data file
  std::vector<std::string> expect;
};

Case lammps(std::string id, std::string what, std::string data, std::vector<std::string> expect) {
  return {std::move(id), std::move(what), "lammps", std::move(data), "", false, std::move(expect)};
}
Case edem(std::string id, std::string what, std::string data, std::string settings, bool names_settings,
          std::vector<std::string> expect) {
  return {std::move(id), std::move(what), "edem", std::move(data), std::move(settings), names_settings, std::move(expect)};
}

std::vector<Case> cases() {
  std::vector<Case> c;
  // LAMMPS / LIGGGHTS dumps.
  c.push_back(lammps("lammps_empty", "empty dump", "", {"no timestep"}));
  c.push_back(lammps("lammps_no_id", "ATOMS without an id column",
                     edit(kLammps, "ATOMS id type", "ATOMS type"), {"id", "no id column"}));
  c.push_back(lammps("lammps_no_type", "ATOMS without a type column",
                     replace_all(replace_all(edit(kLammps, "ATOMS id type", "ATOMS id"), "\n1 1 ", "\n1 "), "\n2 2 ", "\n2 "),
                     {"type", "no type column"}));
  c.push_back(lammps("lammps_no_z", "ATOMS without a z column", edit(kLammps, " z radius", " radius"), {"position column"}));
  c.push_back(lammps("lammps_bad_number", "bad number in an atom row", edit(kLammps, "-0.03", "-0.0x3"), {"not a number", "-0.0x3"}));
  c.push_back(lammps("lammps_nan", "`nan` coordinate", edit(kLammps, "-0.03", "nan"), {"not a finite number"}));
  c.push_back(lammps("lammps_fraction_id", "fractional atom id", edit(kLammps, "\n2 2 ", "\n2.5 2 "), {"id", "whole number"}));
  c.push_back(lammps("lammps_huge_id", "atom id 1e300", edit(kLammps, "\n2 2 ", "\n1e300 2 "), {"id", "whole number"}));
  c.push_back(lammps("lammps_short_row", "atom row with a column missing", edit(kLammps, " 0.0015\n", "\n"), {"expected 6 columns"}));
  c.push_back(lammps("lammps_truncated_atoms", "timestep cut off in its atom rows",
                     kLammps.substr(0, kLammps.find("3 1 0.0")), {"ATOMS", "file ends early"}));
  c.push_back(lammps("lammps_truncated_step", "file ending after ITEM: TIMESTEP", kLammps + "ITEM: TIMESTEP\n", {"TIMESTEP", "ends early"}));
  c.push_back(lammps("lammps_step_without_atoms", "last timestep without ITEM: ATOMS",
                     kLammps + "ITEM: TIMESTEP\n200\nITEM: NUMBER OF ATOMS\n3\n", {"no ITEM: ATOMS"}));
  c.push_back(lammps("lammps_bad_step", "timestep that is not a number", edit(kLammps, "100\n", "1OO\n"), {"TIMESTEP", "1OO"}));
  c.push_back(lammps("lammps_negative_count", "NUMBER OF ATOMS -3", edit(kLammps, "ATOMS\n3\n", "ATOMS\n-3\n"), {"not a count"}));
  c.push_back(lammps("lammps_huge_count", "NUMBER OF ATOMS 1e12 (no huge allocation)", edit(kLammps, "ATOMS\n3\n", "ATOMS\n1000000000000\n"),
                     {"NUMBER OF ATOMS", "not a count"}));
  c.push_back(lammps("lammps_atoms_before_count", "ITEM: ATOMS before NUMBER OF ATOMS",
                     edit(kLammps, "ITEM: NUMBER OF ATOMS\n3\n", ""), {"before ITEM: NUMBER OF ATOMS"}));
  c.push_back(lammps("lammps_unknown_item", "unknown ITEM", edit(kLammps, "ITEM: TIME\n", "ITEM: TEMPERATURE\n"), {"unknown item"}));
  c.push_back(lammps("lammps_short_box", "BOX BOUNDS line with one number", edit(kLammps, "-0.05 0.05\n", "-0.05\n"), {"BOX BOUNDS", "lo hi"}));
  c.push_back(lammps("lammps_text_line", "a stray text line between items", edit(kLammps, "ITEM: TIME\n", "hello\nITEM: TIME\n"),
                     {"expected an ITEM: line"}));
  // EDEM CSV exports (with a settings file that maps the columns).
  c.push_back(edem("edem_mapping_missing_column", "mapping names a column the header lacks (`Particle ID`)", kEdem,
                   edit(kSettings, "id: ID", "id: Particle ID"), false, {"edem.columns.id", "Particle ID"}));
  c.push_back(edem("edem_header_line_beyond", "header_line beyond the end of the file", kEdem,
                   edit(kSettings, "header_line: 1", "header_line: 40"), false, {"edem.header_line", "file ends before"}));
  c.push_back(edem("edem_bad_number", "bad number in a row (`-0.0.3`)", edit(kEdem, "-0.03", "-0.0.3"), kSettings, false,
                   {"Position Y", "not a number"}));
  c.push_back(edem("edem_text_number", "text in a position column", edit(kEdem, "-0.03", "minus"), kSettings, false,
                   {"Position Y", "not a number"}));
  c.push_back(edem("edem_nan", "`inf` position", edit(kEdem, "-0.03", "inf"), kSettings, false, {"not a finite number"}));
  c.push_back(edem("edem_short_row", "row with fields missing", edit(kEdem, ",0.002\n", "\n"), kSettings, false, {"expected 7 fields"}));
  c.push_back(edem("edem_no_rows", "header only", "Time,ID,Type,Radius,Position X,Position Y,Position Z\n", kSettings, false,
                   {"no data rows"}));
  c.push_back(edem("edem_wrong_delimiter", "semicolon file read with the default comma", replace_all(kEdem, ",", ";"), kSettings,
                   false, {"edem.columns"}));
  // Drum settings files.
  c.push_back(edem("settings_unknown_quantity", "mapping of an unknown quantity", kEdem,
                   edit(kSettings, "wz: ~}", "wz: ~, colour: Colour}"), true, {"edem.columns.colour", "unknown quantity"}));
  c.push_back(edem("settings_long_delimiter", "two-character delimiter", kEdem, kSettings + "  delimiter: \";;\"\n", true,
                   {"edem.delimiter", "one character"}));
  c.push_back(edem("settings_no_diameter", "drum without a diameter", kEdem, edit(kSettings, "diameter_m: 0.1, ", ""), true,
                   {"drum.diameter_m", "> 0"}));
  c.push_back(edem("settings_up_along_axis", "up along the drum axis", kEdem, edit(kSettings, "up: \"+y\"", "up: \"+z\""), true,
                   {"drum.up", "perpendicular"}));
  c.push_back(edem("settings_malformed", "malformed YAML", kEdem, edit(kSettings, "{diameter_m", "{{diameter_m"), true, {""}));
  c.push_back(edem("settings_key_is_map", "a key that is a map (`{a: 1}: 2`)", kEdem, kSettings + "{a: 1}: 2\n", true, {"YAML"}));
  c.push_back(edem("settings_header_line_zero", "header_line 0", kEdem, edit(kSettings, "header_line: 1", "header_line: 0"), true,
                   {"edem.header_line"}));
  return c;
}

class BadForeignInput : public ::testing::TestWithParam<Case> {};

}  // namespace

TEST_P(BadForeignInput, ExitsTwoNamingFileAndProblem) {
  const Case& k = GetParam();
  const fs::path data = work_dir() / (k.id + (k.format == "edem" ? ".csv" : ".dump"));
  write(data, k.data);
  std::string args = "analyze '" + data.string() + "' --format " + k.format + " --out '" + (work_dir() / (k.id + ".out")).string() + "'";
  fs::path settings;
  if (!k.settings.empty()) {
    settings = work_dir() / (k.id + ".yaml");
    write(settings, k.settings);
    args += " --drum '" + settings.string() + "'";
  } else {
    args += " --drum-diameter 0.1 --drum-depth 0.015";
  }
  const Outcome o = run_tumble(args, k.id);
  catalogue(k.id, k.what, o.signalled ? "CRASH (signal " + std::to_string(o.signal) + ")"
                                      : "exit " + std::to_string(o.status) + ": `" + shown(o.err) + "`");
  ASSERT_FALSE(o.signalled) << "signal " << o.signal << "\n" << o.err;
  EXPECT_EQ(o.status, 2) << o.err;
  const fs::path named = k.names_settings ? settings : data;
  EXPECT_NE(o.err.find(named.string()), std::string::npos) << "message does not name " << named << ":\n" << o.err;
  for (const auto& e : k.expect) EXPECT_NE(o.err.find(e), std::string::npos) << "no '" << e << "' in:\n" << o.err;
  EXPECT_LE(std::count(o.err.begin(), o.err.end(), '\n'), 2) << o.err;
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadForeignInput, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& i) { return i.param.id; });

// The base dump and export are good, so each case fails for its one change.
TEST(BadForeignInputBase, BaseFilesAreAccepted) {
  write(work_dir() / "base.dump", kLammps);
  write(work_dir() / "base.csv", kEdem);
  write(work_dir() / "base.yaml", kSettings);
  Outcome o = run_tumble("analyze '" + (work_dir() / "base.dump").string() + "' --format lammps --drum-diameter 0.1 --drum-depth 0.015 --out '" +
                             (work_dir() / "base.dump.out").string() + "'", "base_lammps");
  EXPECT_EQ(o.status, 0) << o.err;
  o = run_tumble("analyze '" + (work_dir() / "base.csv").string() + "' --format edem --drum '" + (work_dir() / "base.yaml").string() +
                     "' --out '" + (work_dir() / "base.csv.out").string() + "'", "base_edem");
  EXPECT_EQ(o.status, 0) << o.err;
}

// tumble analyze RUN_DIR|DUMP ...: segregation indices (GSI, FLSI, CLSI, RLSI), FSB, Lacey,
// contact mixing, dynamic angle of repose and wall-contact history of a run or of another
// engine's dump; writes indices.csv, summary.json and PNG plots (docs/analysis.md).
// --compare RUN1 RUN2 ...: bar chart of FLSI and GSI per configuration.
#include "analysis/RunAnalysis.hpp"
#include "app/Command.hpp"
#include "scenes/InputError.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace an = tumble::analysis;
namespace fs = std::filesystem;

struct AnalyzeArgs {
  std::vector<std::string> inputs;
  int grid = 20;
  double min_fill = 0.5;
  int min_beads = 4;
  bool json = false;
  bool compare = false;
  std::string out;
  std::string format = "auto";
  std::string drum_file;
  std::optional<double> drum_diameter, drum_depth, length_unit, timestep;
  std::string axis, front, up, centre, index_class;
  std::vector<std::string> classes;
};

bool any_foreign_option(const AnalyzeArgs& a) {
  return !a.drum_file.empty() || a.drum_diameter || a.drum_depth || a.length_unit || a.timestep ||
         !a.axis.empty() || !a.front.empty() || !a.up.empty() || !a.centre.empty() ||
         !a.index_class.empty() || !a.classes.empty();
}

an::ForeignSettings foreign_settings(const AnalyzeArgs& a) {
  an::ForeignSettings f = a.drum_file.empty() ? an::ForeignSettings{} : an::load_foreign_settings(a.drum_file);
  if (!a.drum_file.empty() && (a.drum_diameter || a.drum_depth || !a.axis.empty() || !a.centre.empty()))
    f.source = a.drum_file + " and command line";
  if (a.drum_diameter) f.drum_diameter_m = *a.drum_diameter;
  if (a.drum_depth) f.drum_depth_m = *a.drum_depth;
  if (a.length_unit) f.length_unit_m = *a.length_unit;
  if (a.timestep) f.timestep_s = *a.timestep;
  if (!a.axis.empty()) {
    if (a.axis != "x" && a.axis != "y" && a.axis != "z")
      throw tumble::InputError("command line", 0, "--axis", "must be x, y or z, got '" + a.axis + "'");
    f.axis = a.axis[0];
  }
  if (!a.front.empty()) {
    if (a.front != "+" && a.front != "-") throw tumble::InputError("command line", 0, "--front", "must be + or -");
    f.front_sign = a.front == "-" ? -1 : 1;
  }
  if (!a.up.empty()) f.up = a.up;
  if (!a.centre.empty()) {
    std::stringstream ss(a.centre);
    std::vector<double> v;
    for (std::string p; std::getline(ss, p, ',');) {
      try { v.push_back(std::stod(p)); } catch (const std::exception&) { v.clear(); break; }
    }
    if (v.size() != 3) throw tumble::InputError("command line", 0, "--centre", "expected X,Y,Z in file units, got '" + a.centre + "'");
    f.centre = Eigen::Vector3d(v[0], v[1], v[2]);
  }
  if (!a.classes.empty()) {
    f.classes.clear();
    for (const auto& c : a.classes) f.classes.push_back(an::parse_class_spec(c));
  }
  if (!a.index_class.empty()) f.index_class = a.index_class;
  an::validate(f);
  return f;
}

std::string fmt(double v, const char* f = "%.3f") {
  if (!std::isfinite(v)) return "n/a";
  char b[32];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

void print_summary(const an::SeriesResult& r) {
  if (r.sets.empty()) return;
  const auto& s = r.sets.back();
  std::printf("%s: %zu snapshot(s), last at t = %s s (rotation %s s), grid %d x %d\n", r.label.c_str(),
              r.sets.size(), fmt(s.time_s, "%.4g").c_str(), fmt(s.rotation_time_s, "%.4g").c_str(), r.grid_cells, r.grid_cells);
  std::printf("  GSI  %s (K %d)   FLSI %s (K %d)   CLSI %s (K %d)   RLSI %s (K %d)\n",
              fmt(s.gsi.si).c_str(), s.gsi.cells_counted, fmt(s.flsi.si).c_str(), s.flsi.cells_counted,
              fmt(s.clsi.si).c_str(), s.clsi.cells_counted, fmt(s.rlsi.si).c_str(), s.rlsi.cells_counted);
  std::printf("  FSB  front %s  centre %s  rear %s  whole %s   Lacey %s   contact mixing %s (random %s)\n",
              fmt(s.fsb_front).c_str(), fmt(s.fsb_centre).c_str(), fmt(s.fsb_rear).c_str(), fmt(s.fsb_whole).c_str(),
              fmt(s.lacey).c_str(), fmt(s.contact.unlike_share).c_str(), fmt(s.contact.random_share).c_str());
  std::printf("  DAR  %s deg (residual %s mm, %d points)\n", fmt(s.dar.angle_deg, "%.2f").c_str(),
              fmt(s.dar.residual_m * 1e3, "%.2f").c_str(), s.dar.points);
  std::printf("  never at the wall:");
  for (std::size_t c = 0; c < r.classes.size() && c < s.never_wall.size(); ++c)
    std::printf("  %s %s", r.classes[c].name.c_str(), fmt(s.never_wall[c]).c_str());
  std::printf("\n");
}

std::string default_out(const std::string& input) {
  fs::path p(input);
  if (fs::is_directory(p)) return (p / "analysis").string();
  return (p.parent_path() / (p.stem().string() + ".analysis")).string();
}

int run_analyze(const AnalyzeArgs& a) {
  try {
    an::InputFormat format;
    if (!an::parse_input_format(a.format, format))
      throw tumble::InputError("command line", 0, "--format", "must be auto, tumble, lammps or edem");
    if (a.grid < 2 || a.grid > 1000) throw tumble::InputError("command line", 0, "--grid", "must be in [2, 1000]");
    if (!(a.min_fill >= 0 && a.min_fill <= 1)) throw tumble::InputError("command line", 0, "--min-fill", "must be in [0, 1]");
    if (a.min_beads < 1) throw tumble::InputError("command line", 0, "--min-beads", "must be >= 1");
    if (!a.compare && a.inputs.size() != 1)
      throw tumble::InputError("command line", 0, "RUN_DIR|DUMP", "give one input, or --compare with several");
    std::optional<an::ForeignSettings> foreign;
    if (any_foreign_option(a)) foreign = foreign_settings(a);
    an::AnalysisSettings settings;
    settings.grid.grid_cells = a.grid;
    settings.grid.min_fill_fraction = a.min_fill;
    settings.grid.min_beads = a.min_beads;
    std::vector<an::SeriesResult> results;
    for (const auto& in : a.inputs) {
      const auto input = an::open_input(in, format, foreign ? &*foreign : nullptr);
      results.push_back(an::analyse(input, settings));
    }
    std::vector<std::string> written;
    if (a.compare) {
      written = an::write_comparison(results, a.out.empty() ? "analysis-compare" : a.out);
    } else {
      written = an::write_report(results[0], a.out.empty() ? default_out(a.inputs[0]) : a.out);
    }
    if (a.json) {
      nlohmann::json j;
      if (a.compare) { j = nlohmann::json::array(); for (const auto& r : results) j.push_back(an::summary_json(r)); }
      else j = an::summary_json(results[0]);
      std::cout << j.dump(2) << "\n";
    } else {
      for (const auto& r : results) print_summary(r);
      for (const auto& w : written) std::printf("wrote %s\n", w.c_str());
    }
    return 0;
  } catch (const tumble::InputError& e) {
    std::fprintf(stderr, "tumble analyze: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tumble analyze: error: %s\n", e.what());
    return 1;
  }
}

const tumble::cli::RegisterCommand reg([](CLI::App& app, int& status) {
  auto args = std::make_shared<AnalyzeArgs>();
  auto* cmd = app.add_subcommand("analyze", "Segregation indices, angle of repose, wall history and plots of a run or dump");
  cmd->add_option("inputs", args->inputs, "RUN_DIR (with snapshots/), a snapshot file, a LAMMPS/LIGGGHTS dump or an EDEM CSV")->required();
  cmd->add_option("--grid", args->grid, "cells per side of the index grid (default 20)");
  cmd->add_option("--min-fill", args->min_fill, "a cell counts from this share of the fullest cell's bead volume (default 0.5)");
  cmd->add_option("--min-beads", args->min_beads, "and from at least this many beads (default 4)");
  cmd->add_flag("--json", args->json, "print summary.json to standard output");
  cmd->add_option("--out", args->out, "output folder (default RUN_DIR/analysis, DUMP.analysis, or analysis-compare)");
  cmd->add_flag("--compare", args->compare, "bar chart of FLSI and GSI for several runs (Figs. 4, 5)");
  cmd->add_option("--format", args->format, "auto, tumble, lammps (also LIGGGHTS) or edem (default auto)");
  cmd->add_option("--drum", args->drum_file, "drum / class / EDEM-column settings file (YAML) for foreign dumps");
  cmd->add_option("--drum-diameter", args->drum_diameter, "drum inner diameter, m");
  cmd->add_option("--drum-depth", args->drum_depth, "drum inner depth, m");
  cmd->add_option("--axis", args->axis, "dump axis along the drum axis: x, y or z (default z)");
  cmd->add_option("--front", args->front, "end of that axis holding the glass panel: + or - (default +)");
  cmd->add_option("--up", args->up, "dump direction opposite gravity, e.g. +y (default +y, or +z when the axis is not z)");
  cmd->add_option("--centre", args->centre, "drum centre X,Y,Z in dump length units (default 0,0,0)");
  cmd->add_option("--length-unit", args->length_unit, "metres per dump length unit (default 1)");
  cmd->add_option("--class", args->classes, "TYPE:NAME:DIAMETER_M[:MATERIAL], once per bead type");
  cmd->add_option("--index-class", args->index_class, "class whose fraction defines the indices (default the first)");
  cmd->add_option("--timestep", args->timestep, "s per dump step, for dumps without ITEM: TIME");
  cmd->callback([args, &status] { status = run_analyze(*args); });
});

}  // namespace

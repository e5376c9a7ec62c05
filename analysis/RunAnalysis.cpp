#include "analysis/RunAnalysis.hpp"

#include "analysis/EdemCsv.hpp"
#include "analysis/LammpsDump.hpp"
#include "analysis/Plot.hpp"
#include "scenes/InputError.hpp"
#include "scenes/SnapshotIO.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace tumble::analysis {

bool parse_input_format(const std::string& s, InputFormat& out) {
  if (s == "auto") out = InputFormat::Auto;
  else if (s == "tumble") out = InputFormat::Tumble;
  else if (s == "lammps" || s == "liggghts") out = InputFormat::Lammps;
  else if (s == "edem") out = InputFormat::Edem;
  else return false;
  return true;
}

Snapshot AnalysisInput::load(std::size_t i) const {
  return snapshot_files.empty() ? frames.at(i) : read_snapshot(snapshot_files.at(i));
}

namespace {

bool starts_with_line(const std::string& path, const std::string& prefix) {
  std::ifstream in(path);
  std::string first;
  return std::getline(in, first) && first.rfind(prefix, 0) == 0;
}

const ForeignSettings& need(const ForeignSettings* f, const std::string& path) {
  if (!f) throw InputError(path, 0, "drum", "a foreign dump needs the drum: --drum FILE or --drum-diameter/--drum-depth");
  return *f;
}

}  // namespace

AnalysisInput open_input(const std::string& path, InputFormat format, const ForeignSettings* foreign) {
  AnalysisInput in;
  in.path = path;
  fs::path p(path);
  std::error_code ec;
  if (fs::is_directory(p, ec)) {
    fs::path dir = fs::is_directory(p / "snapshots") ? p / "snapshots" : p;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      const std::string name = e.path().filename().string();
      if (e.is_regular_file() && name.rfind("snap_", 0) == 0 && e.path().extension() == ".txt")
        in.snapshot_files.push_back(e.path().string());
    }
    std::sort(in.snapshot_files.begin(), in.snapshot_files.end());
    if (in.snapshot_files.empty()) throw InputError(path, 0, "snapshots", "no snapshots/snap_NNNNNN.txt in this run directory");
    in.label = fs::absolute(p).lexically_normal().filename().string();
    if (in.label.empty()) in.label = fs::absolute(p).lexically_normal().parent_path().filename().string();
    return in;
  }
  if (!fs::is_regular_file(p, ec)) throw InputError(path, 0, "", "no such run directory or file");
  in.label = p.stem().string();
  if (format == InputFormat::Auto) {
    if (starts_with_line(path, "format: tumble-snapshot")) format = InputFormat::Tumble;
    else if (looks_like_lammps_dump(path)) format = InputFormat::Lammps;
    else if (p.extension() == ".csv") format = InputFormat::Edem;
    else throw InputError(path, 1, "", "not a Tumble snapshot, LAMMPS dump or EDEM CSV (give --format)");
  }
  switch (format) {
    case InputFormat::Tumble: in.snapshot_files.push_back(path); break;
    case InputFormat::Lammps: in.frames = read_lammps_dump(path, need(foreign, path)); break;
    case InputFormat::Edem: in.frames = read_edem_csv(path, need(foreign, path)); break;
    case InputFormat::Auto: break;
  }
  return in;
}

SeriesResult analyse(const AnalysisInput& input, const AnalysisSettings& settings) {
  SeriesResult r;
  r.label = input.label;
  r.source = input.path;
  r.grid_cells = settings.grid.grid_cells;
  for (std::size_t i = 0; i < input.size(); ++i) {
    const Snapshot s = input.load(i);
    if (i == 0) { r.classes = s.classes; r.index_class = s.index_class; }
    r.sets.push_back(compute_indices(s, settings));
  }
  return r;
}

namespace {

std::string num(double v) {
  if (!std::isfinite(v)) return "nan";
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

nlohmann::json jnum(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

std::string indices_csv(const SeriesResult& r) {
  std::string out =
      "time_s,rotation_time_s,GSI,K_GSI,FLSI,K_FLSI,CLSI,K_CLSI,RLSI,K_RLSI,FSB_whole,FSB_front,"
      "FSB_centre,FSB_rear,lacey,contact_mixing,contact_mixing_random,DAR_deg,DAR_residual_m";
  for (const auto& c : r.classes) out += ",never_wall_" + c.name;
  out += "\n";
  for (const auto& s : r.sets) {
    out += num(s.time_s) + "," + num(s.rotation_time_s);
    for (const SegregationResult* g : {&s.gsi, &s.flsi, &s.clsi, &s.rlsi})
      out += "," + num(g->si) + "," + std::to_string(g->cells_counted);
    for (double v : {s.fsb_whole, s.fsb_front, s.fsb_centre, s.fsb_rear, s.lacey, s.contact.unlike_share,
                     s.contact.random_share, s.dar.angle_deg, s.dar.residual_m})
      out += "," + num(v);
    for (double v : s.never_wall) out += "," + num(v);
    out += "\n";
  }
  return out;
}

nlohmann::json summary_json(const SeriesResult& r) {
  nlohmann::json j;
  j["source"] = r.source;
  j["snapshots"] = r.sets.size();
  j["grid"] = r.grid_cells;
  j["index_class"] = r.index_class < static_cast<int>(r.classes.size()) ? r.classes[r.index_class].name : "";
  if (r.sets.empty()) return j;
  const IndexSet& s = r.sets.back();
  j["time_s"] = s.time_s;
  j["rotation_time_s"] = s.rotation_time_s;
  j["GSI"] = jnum(s.gsi.si);
  j["FLSI"] = jnum(s.flsi.si);
  j["CLSI"] = jnum(s.clsi.si);
  j["RLSI"] = jnum(s.rlsi.si);
  j["FSB_front"] = jnum(s.fsb_front);
  j["FSB"] = {{"whole", jnum(s.fsb_whole)}, {"front", jnum(s.fsb_front)}, {"centre", jnum(s.fsb_centre)}, {"rear", jnum(s.fsb_rear)}};
  j["DAR_deg"] = jnum(s.dar.angle_deg);
  j["DAR_residual_m"] = jnum(s.dar.residual_m);
  j["DAR_points"] = s.dar.points;
  j["lacey"] = jnum(s.lacey);
  j["contact_mixing"] = jnum(s.contact.unlike_share);
  j["contact_mixing_random"] = jnum(s.contact.random_share);
  j["contacts"] = s.contact.contacts;
  nlohmann::json nw = nlohmann::json::object();
  for (std::size_t c = 0; c < r.classes.size() && c < s.never_wall.size(); ++c) nw[r.classes[c].name] = jnum(s.never_wall[c]);
  j["never_wall"] = nw;
  nlohmann::json k, occ, thr;
  const char* names[] = {"GSI", "FLSI", "CLSI", "RLSI"};
  const SegregationResult* g[] = {&s.gsi, &s.flsi, &s.clsi, &s.rlsi};
  for (int i = 0; i < 4; ++i) {
    k[names[i]] = g[i]->cells_counted;
    occ[names[i]] = g[i]->cells_occupied;
    thr[names[i]] = g[i]->threshold_volume_m3;
  }
  j["K"] = k;
  j["cells_occupied"] = occ;
  j["threshold_volume_m3"] = thr;
  return j;
}

std::vector<std::string> write_report(const SeriesResult& r, const std::string& dir) {
  fs::create_directories(dir);
  std::vector<std::string> out;
  const std::string csv = (fs::path(dir) / "indices.csv").string();
  write_file_atomic(csv, indices_csv(r));
  out.push_back(csv);
  const std::string js = (fs::path(dir) / "summary.json").string();
  write_file_atomic(js, summary_json(r).dump(2) + "\n");
  out.push_back(js);

  std::vector<double> t;
  for (const auto& s : r.sets) t.push_back(s.time_s);
  auto series = [&](const std::string& label, std::size_t k, auto get, bool dashed = false) {
    PlotSeries p{label, t, {}, series_colour(k), dashed};
    for (const auto& s : r.sets) p.y.push_back(get(s));
    return p;
  };
  LinePlot ind;
  ind.title = "Segregation indices, " + r.label + " (grid " + std::to_string(r.grid_cells) + " x " + std::to_string(r.grid_cells) + ")";
  ind.x_label = "time (s)";
  ind.y_label = "index (-)";
  ind.series = {series("GSI (whole depth)", 6, [](const IndexSet& s) { return s.gsi.si; }),
                series("FLSI (front layer)", 3, [](const IndexSet& s) { return s.flsi.si; }),
                series("CLSI (centre layer)", 2, [](const IndexSet& s) { return s.clsi.si; }),
                series("RLSI (rear layer)", 4, [](const IndexSet& s) { return s.rlsi.si; }),
                series("FSB front (number fraction)", 0, [](const IndexSet& s) { return s.fsb_front; }, true)};
  const std::string ipng = (fs::path(dir) / "indices.png").string();
  write_png(ind, ipng);
  out.push_back(ipng);

  LinePlot nw;
  nw.title = "Beads never yet in contact with the peripheral wall, " + r.label;
  nw.x_label = "time (s)";
  nw.y_label = "share of the class never at the wall (-)";
  nw.y_max = 1.0;
  for (std::size_t c = 0; c < r.classes.size(); ++c) {
    const auto& k = r.classes[c];
    char lab[128];
    std::snprintf(lab, sizeof lab, "%s (%.3g mm %s)", k.name.c_str(), k.diameter_m * 1e3, k.material.c_str());
    nw.series.push_back(series(lab, c, [c](const IndexSet& s) { return c < s.never_wall.size() ? s.never_wall[c] : NAN; }));
  }
  const std::string npng = (fs::path(dir) / "never_wall.png").string();
  write_png(nw, npng);
  out.push_back(npng);
  return out;
}

std::vector<std::string> write_comparison(const std::vector<SeriesResult>& runs, const std::string& dir) {
  fs::create_directories(dir);
  std::string csv = "configuration,time_s,FLSI,GSI,K_FLSI,K_GSI\n";
  BarChart b;
  b.title = "FLSI and GSI per configuration (last snapshot)";
  b.y_label = "segregation index (-)";
  b.series_labels = {"FLSI (front layer)", "GSI (whole depth)"};
  b.colours = {series_colour(3), series_colour(4)};
  for (const auto& r : runs) {
    if (r.sets.empty()) continue;
    const IndexSet& s = r.sets.back();
    b.groups.push_back({r.label, {s.flsi.si, s.gsi.si}});
    csv += r.label + "," + num(s.time_s) + "," + num(s.flsi.si) + "," + num(s.gsi.si) + "," +
           std::to_string(s.flsi.cells_counted) + "," + std::to_string(s.gsi.cells_counted) + "\n";
  }
  const std::string c = (fs::path(dir) / "compare.csv").string(), png = (fs::path(dir) / "compare.png").string();
  write_file_atomic(c, csv);
  write_png(b, png);
  return {c, png};
}

}  // namespace tumble::analysis

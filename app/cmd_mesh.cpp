// tumble mesh drum: writes the shell, panels and baffles of a drum as mesh files (mm).
#include "app/Command.hpp"
#include "scenes/DrumMeshGenerator.hpp"
#include "scenes/InputError.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

namespace {

struct MeshDrumArgs {
  std::string diameter_mm, depth_mm, baffles = "0", baffle_height_mm, baffle_thickness_mm = "2",
              segments = "128", format = "stl", out;
};

// Parses a whole string as a number; nullopt when it is not one.
std::optional<double> parse_number(const std::string& s) {
  try {
    std::size_t used = 0;
    const double x = std::stod(s, &used);
    if (used != s.size() || !std::isfinite(x)) return std::nullopt;
    return x;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::optional<int> parse_int(const std::string& s) {
  const auto x = parse_number(s);
  if (!x || *x != std::floor(*x) || std::fabs(*x) > 1e9) return std::nullopt;
  return static_cast<int>(*x);
}

std::string mm(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

int bad(const char* flag, const std::string& value, const std::string& allowed) {
  std::fprintf(stderr, "tumble mesh drum: error: %s: got '%s', allowed: %s\n", flag, value.c_str(),
               allowed.c_str());
  return 2;
}

int run_mesh_drum(const MeshDrumArgs& a) {
  tumble::DrumMeshSettings s;
  const auto diameter = parse_number(a.diameter_mm);
  if (!diameter || *diameter <= 0) return bad("--diameter", a.diameter_mm, "a length in mm > 0");
  const auto depth = parse_number(a.depth_mm);
  if (!depth || *depth <= 0) return bad("--depth", a.depth_mm, "a length in mm > 0");
  const auto segments = parse_int(a.segments);
  if (!segments || *segments < 8 || *segments > (1 << 20))
    return bad("--segments", a.segments, "an integer in [8, 1048576]");
  const auto baffles = parse_int(a.baffles);
  if (!baffles || *baffles < 0 || *baffles > 1024) return bad("--baffles", a.baffles, "an integer in [0, 1024]");
  if (a.format != "stl" && a.format != "obj" && a.format != "ply")
    return bad("--format", a.format, "stl, obj or ply");
  s.diameter_m = *diameter * 1e-3;
  s.depth_m = *depth * 1e-3;
  s.segments = *segments;
  s.baffles = *baffles;
  if (s.baffles > 0) {
    const double radius_mm = 0.5 * *diameter;
    if (a.baffle_height_mm.empty())
      return bad("--baffle-height", "", "required with --baffles > 0: a length in mm in (0, " +
                                            mm(radius_mm) + ") (the radius)");
    const auto h = parse_number(a.baffle_height_mm);
    if (!h || *h <= 0 || *h >= radius_mm)
      return bad("--baffle-height", a.baffle_height_mm,
                 "a length in mm in (0, " + mm(radius_mm) + ") (the radius)");
    const auto t = parse_number(a.baffle_thickness_mm);
    const double room_mm = std::min(radius_mm, 2.0 * M_PI * (radius_mm - *h) / s.baffles);
    if (!t || *t <= 0 || *t >= room_mm)
      return bad("--baffle-thickness", a.baffle_thickness_mm,
                 "a length in mm in (0, " + mm(room_mm) +
                     ") (below the radius and the spacing of the baffles' inner edges)");
    s.baffle_height_m = *h * 1e-3;
    s.baffle_thickness_m = *t * 1e-3;
  }
  const tumble::DrumMeshes meshes = tumble::generate_drum_meshes(s);  // validates again
  tumble::write_drum_meshes(meshes, a.out, a.format);
  std::fprintf(stderr, "tumble mesh drum: wrote %s/{shell,front,rear}.%s%s (millimetres): shell %zu vertices, "
               "panels %zu vertices each, %d baffles\n",
               a.out.c_str(), a.format.c_str(), s.baffles > 0 ? " and baffles.obj" : "",
               meshes.shell.vertices.size(), meshes.front.vertices.size(), s.baffles);
  return 0;
}

const tumble::cli::RegisterCommand registered([](CLI::App& app, int& exit_status) {
  CLI::App* mesh = app.add_subcommand("mesh", "Generate mesh files");
  mesh->require_subcommand(1);
  CLI::App* drum = mesh->add_subcommand(
      "drum", "Write a drum's shell, front and rear panels (and baffles.obj) in millimetres");
  auto args = std::make_shared<MeshDrumArgs>();
  drum->add_option("--diameter", args->diameter_mm, "inner diameter, mm (> 0)")->required();
  drum->add_option("--depth", args->depth_mm, "inner depth between the panels, mm (> 0)")->required();
  drum->add_option("--baffles", args->baffles, "number of equidistant radial baffles (>= 0)")->capture_default_str();
  drum->add_option("--baffle-height", args->baffle_height_mm, "baffle height from the wall inwards, mm");
  drum->add_option("--baffle-thickness", args->baffle_thickness_mm, "baffle thickness, mm")->capture_default_str();
  drum->add_option("--segments", args->segments, "shell facets around the circumference (>= 8)")->capture_default_str();
  drum->add_option("--format", args->format, "stl | obj | ply (baffles are always OBJ)")->capture_default_str();
  drum->add_option("--out", args->out, "output directory (created)")->required();
  drum->callback([args, &exit_status] {
    try {
      exit_status = run_mesh_drum(*args);
    } catch (const tumble::InputError& e) {
      std::fprintf(stderr, "tumble mesh drum: error: %s\n", e.what());
      exit_status = 2;
    }
  });
});

}  // namespace

// Bad input, table-driven (docs/reliability.md, "Bad input"): every scene, mesh and snapshot
// file here goes through the real `tumble` program, which must exit with status 2 (never a
// signal, never 0 or 1) and print one message naming the file and what is wrong. Files are
// written by the test (from tests/data/bad/ or generated); with TUMBLE_CATALOGUE=FILE set,
// each case appends a row "| id | input | message |" to FILE: the table in the docs is made
// that way (the command is in docs/reliability.md).
#include "scenes/DrumMeshGenerator.hpp"
#include "scenes/InputError.hpp"
#include "scenes/SceneReader.hpp"
#include "scenes/Simulation.hpp"
#include "scenes/SnapshotIO.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

namespace fs = std::filesystem;
using namespace tumble;

#include "tests/BadInputHarness.hpp"

using namespace tumble::test;

namespace {



// ---- inputs --------------------------------------------------------------------------------

// A valid scene with its own materials (so that pairs can be broken) and a small drum.
const std::string kScene =
    "name: bad\n"
    "materials:\n"
    "  CA: {density_kg_m3: 1050, youngs_modulus_pa: 1.0e7, poisson_ratio: 0.25}\n"
    "  steel: {density_kg_m3: 7800, youngs_modulus_pa: 2.0e11, poisson_ratio: 0.3}\n"
    "  glass: {density_kg_m3: 2500, youngs_modulus_pa: 6.0e10, poisson_ratio: 0.23}\n"
    "pairs:\n"
    "  - {materials: [CA, CA], friction: 0.5, restitution: 0.3}\n"
    "  - {materials: [CA, steel], friction: 0.4, restitution: 0.3}\n"
    "  - {materials: [CA, glass], friction: 0.2, restitution: 0.3}\n"
    "drum:\n"
    "  generate: {diameter_mm: 40, depth_mm: 10, segments: 16}\n"
    "classes:\n"
    "  - {name: small, diameter_mm: 2, material: CA}\n"
    "  - {name: large, diameter_mm: 3, material: CA}\n"
    "fill: {ratio: 0.1}\n"
    "rotation: {speed_rpm: 15}\n"
    "duration: {revolutions: 1}\n";

const std::string kGenerate = "  generate: {diameter_mm: 40, depth_mm: 10, segments: 16}\n";
const std::string kMeshDrum = "  mesh: {shell: shell.obj, front: front.obj, rear: rear.obj, units: mm}\n";

DrumMeshes drum() {
  DrumMeshSettings s;
  s.diameter_m = 0.04;
  s.depth_m = 0.01;
  s.segments = 16;
  return generate_drum_meshes(s);
}

// Writes a mesh drum (shell, front, rear as OBJ in mm) into dir after `change`, and the scene.
fs::path mesh_scene(const std::string& id, const std::function<void(DrumMeshes&)>& change,
                    const std::string& drum_line = kMeshDrum) {
  const fs::path dir = work_dir() / id;
  fs::create_directories(dir);
  DrumMeshes m = drum();
  change(m);
  write_meshes({m.shell}, (dir / "shell.obj").string(), "obj", 1000);
  write_meshes({m.front}, (dir / "front.obj").string(), "obj", 1000);
  write_meshes({m.rear}, (dir / "rear.obj").string(), "obj", 1000);
  const fs::path scene = dir / "scene.yaml";
  write(scene, edit(kScene, kGenerate, drum_line));
  return scene;
}

// A valid small snapshot, as text.
std::string snapshot_text() {
  Snapshot s;
  s.scene_name = "bad";
  s.tumble_version = "0.1.0";
  s.time_s = 1;
  s.rotation_time_s = 0.5;
  s.step = 1000;
  s.drum.inner_diameter_m = 0.04;
  s.drum.depth_m = 0.01;
  s.classes = {{"small", 0.002, "CA", {255, 0, 0}}, {"large", 0.003, "CA", {0, 0, 0}}};
  s.resize(3);
  for (int i = 0; i < 3; ++i) {
    s.id[i] = i + 1;
    s.cls[i] = i % 2;
    s.radius[i] = i % 2 ? 0.0015 : 0.001;
    s.position[i] = Eigen::Vector3d(0.004 * i, -0.015, 0.001 * i);
    s.velocity[i] = Eigen::Vector3d(0.01 * i, 0, 0);
    s.spin[i] = Eigen::Vector3d(0, 0, -1.0 * i);
  }
  s.contacts = {{1, 2}, {2, 3}};
  const fs::path p = work_dir() / "valid_snapshot.txt";
  write_snapshot(s, p.string());
  return slurp(p);
}

// ---- the table -----------------------------------------------------------------------------

struct Case {
  std::string id;
  std::string what;                 // the input, in words (catalogue column)
  std::function<fs::path()> make;   // writes the input; returns the file that the message must name
  std::string command;              // run (scene) or analyze (snapshot)
  std::vector<std::string> expect;  // more text the message must hold
};

fs::path scene_file(const std::string& id, const std::string& text) {
  const fs::path p = work_dir() / (id + ".yaml");
  write(p, text);
  return p;
}

Case scene_case(std::string id, std::string what, std::function<std::string()> text, std::vector<std::string> expect) {
  return {id, std::move(what), [id, text] { return scene_file(id, text()); }, "run", std::move(expect)};
}

Case scene_edit(std::string id, std::string what, std::string from, std::string to, std::vector<std::string> expect) {
  return scene_case(std::move(id), std::move(what), [from, to] { return edit(kScene, from, to); }, std::move(expect));
}

Case mesh_case(std::string id, std::string what, std::function<void(DrumMeshes&)> change, std::string named,
               std::vector<std::string> expect) {
  return {id, std::move(what), [id, change, named] {
            const fs::path scene = mesh_scene(id, change);
            return named.empty() ? scene : scene.parent_path() / named;
          }, "run", std::move(expect)};
}

Case snapshot_case(std::string id, std::string what, std::function<std::string()> text, std::vector<std::string> expect) {
  return {id, std::move(what), [id, text] {
            const fs::path p = work_dir() / (id + ".txt");
            write(p, text());
            return p;
          }, "analyze", std::move(expect)};
}

std::string snapshot_edit(const std::string& from, const std::string& to) { return edit(snapshot_text(), from, to); }

// A scene whose fill is `fill: {FILL}`, with the snapshot text written beside it as ID.snapshot.txt.
Case start_case(std::string id, std::string what, std::function<std::string()> snapshot, std::string fill,
                std::vector<std::string> expect) {
  return {id, std::move(what), [id, snapshot, fill] {
            write(work_dir() / (id + ".snapshot.txt"), snapshot());
            return scene_file(id, edit(kScene, "fill: {ratio: 0.1}", "fill: {" + replace_all(fill, "SNAP", id + ".snapshot.txt") + "}"));
          }, "run", std::move(expect)};
}

std::string cut_after_line(const std::string& t, int lines) {
  std::size_t p = 0;
  for (int k = 0; k < lines && p != std::string::npos; ++k) p = t.find('\n', p + 1);
  return t.substr(0, p == std::string::npos ? t.size() : p + 1);
}

std::vector<Case> cases() {
  std::vector<Case> c;
  // Malformed and truncated scene files.
  c.push_back(scene_case("empty_scene", "empty scene file", [] { return ""; }, {"YAML map"}));
  c.push_back(scene_case("unclosed_brace", "unclosed `{` (malformed YAML)",
                         [] { return edit(kScene, "{ratio: 0.1}", "{ratio: 0.1"); }, {"not valid YAML"}));
  c.push_back(scene_case("truncated_scene", "scene cut off in the middle of a line",
                         [] { return kScene.substr(0, kScene.find("rotation") + 5); }, {""}));
  c.push_back(scene_case("scene_is_list", "scene that is a YAML list", [] { return "- drum\n- classes\n"; }, {"YAML map"}));
  c.push_back(scene_case("binary_scene", "binary garbage", [] { return std::string("\x7f" "ELF\x02\x01\x01\0\0\0\x03\0>\0\x01", 16); },
                         {""}));
  c.push_back(scene_case("tab_indent", "tab used for indentation", [] { return edit(kScene, "  generate:", "\tgenerate:"); },
                         {"not valid YAML"}));
  c.push_back(scene_case("key_is_list", "a key that is itself a list (`[a, b]: 1`)", [] { return kScene + "[a, b]: 1\n"; },
                         {"YAML"}));
  c.push_back(scene_case("scene_missing", "scene file that does not exist", [] { return std::string(); }, {"does not exist"}));
  c.back().make = [] { return work_dir() / "no_such_scene.yaml"; };
  c.push_back({"scene_is_directory", "scene path that is a folder", [] {
                 fs::create_directories(work_dir() / "a_folder.yaml");
                 return work_dir() / "a_folder.yaml";
               }, "run", {"cannot open"}});
  // Wrong keys, types and units.
  c.push_back(scene_edit("unknown_key", "unknown key (`colour` in fill)", "{ratio: 0.1}", "{ratio: 0.1, colour: red}",
                         {"fill.colour", "unknown key"}));
  c.push_back(scene_edit("unit_missing", "key without its unit (`diameter: 2`)", "diameter_mm: 2,", "diameter: 2,",
                         {"classes[0].diameter", "unknown key"}));
  c.push_back(scene_edit("wrong_unit_key", "wrong unit in the key (`speed_rps`)", "speed_rpm: 15", "speed_rps: 0.25",
                         {"rotation.speed_rps", "unknown key"}));
  c.push_back(scene_edit("unit_in_value", "unit written into the value (`100 mm`)", "diameter_mm: 40", "diameter_mm: 40 mm",
                         {"drum.generate.diameter_mm", "expected a number"}));
  c.push_back(scene_edit("text_for_number", "text for a number (`two`)", "diameter_mm: 2,", "diameter_mm: two,",
                         {"classes[0].diameter_mm", "expected a number"}));
  c.push_back(scene_edit("list_for_number", "list for a number", "speed_rpm: 15", "speed_rpm: [15]",
                         {"rotation.speed_rpm", "expected a number"}));
  c.push_back(scene_edit("bad_bool", "`maybe` for a boolean", "duration: {revolutions: 1}\n",
                         "duration: {revolutions: 1}\noutput: {vtk: maybe}\n", {"output.vtk", "true or false"}));
  c.push_back(scene_edit("nan_value", "`.nan` for a number", "ratio: 0.1", "ratio: .nan", {"fill.ratio", "outside the allowed range"}));
  c.push_back(scene_edit("int_for_seed", "fraction for an integer (`seed: 1.5`)", "duration: {revolutions: 1}\n",
                         "duration: {revolutions: 1}\nseed: 1.5\n", {"seed", "expected an integer"}));
  // Out-of-range values.
  c.push_back(scene_edit("negative_diameter", "negative bead diameter", "diameter_mm: 2,", "diameter_mm: -2,",
                         {"classes[0].diameter_mm", "(0, 1000]"}));
  c.push_back(scene_edit("zero_diameter", "zero bead diameter", "diameter_mm: 3,", "diameter_mm: 0,",
                         {"classes[1].diameter_mm", "(0, 1000]"}));
  c.push_back(scene_edit("fill_above_one", "fill ratio 1.5", "ratio: 0.1", "ratio: 1.5", {"fill.ratio", "(0, 0.6]"}));
  c.push_back(scene_edit("fill_zero", "fill ratio 0", "ratio: 0.1", "ratio: 0", {"fill.ratio", "(0, 0.6]"}));
  c.push_back(scene_edit("restitution_zero", "restitution 0", "friction: 0.5, restitution: 0.3",
                         "friction: 0.5, restitution: 0", {"restitution", "(0, 1]"}));
  c.push_back(scene_edit("restitution_above_one", "restitution 1.2", "friction: 0.4, restitution: 0.3",
                         "friction: 0.4, restitution: 1.2", {"restitution", "(0, 1]"}));
  c.push_back(scene_edit("friction_negative", "friction -0.1", "friction: 0.2,", "friction: -0.1,", {"friction", "[0, 10]"}));
  c.push_back(scene_edit("poisson_half", "Poisson ratio 0.5", "poisson_ratio: 0.25", "poisson_ratio: 0.5",
                         {"materials.CA.poisson_ratio", "[0, 0.5)"}));
  c.push_back(scene_edit("density_negative", "negative density", "density_kg_m3: 1050", "density_kg_m3: -1050",
                         {"materials.CA.density_kg_m3"}));
  c.push_back(scene_edit("speed_too_high", "5000 rpm", "speed_rpm: 15", "speed_rpm: 5000", {"rotation.speed_rpm", "[-1000, 1000]"}));
  c.push_back(scene_edit("spread_too_wide", "diameter spread 0.7", "diameter_mm: 2,", "diameter_mm: 2, diameter_spread: 0.7,",
                         {"diameter_spread", "[0, 0.5)"}));
  c.push_back(scene_edit("few_segments", "drum with 4 shell facets", "segments: 16", "segments: 4", {"segments", "[8, 100000]"}));
  c.push_back(scene_edit("baffle_too_high", "baffle as high as the radius", "segments: 16}",
                         "segments: 16, baffles: 2, baffle_height_mm: 20}", {"baffle_height_mm"}));
  c.push_back(scene_edit("seed_negative", "negative seed", "duration: {revolutions: 1}\n",
                         "duration: {revolutions: 1}\nseed: -1\n", {"seed", "outside the allowed range"}));
  // Missing and inconsistent sections.
  c.push_back(scene_edit("unknown_material", "class of an undefined material", "diameter_mm: 3, material: CA",
                         "diameter_mm: 3, material: PP", {"PP"}));
  c.push_back(scene_edit("duplicate_class", "two classes of one name", "name: large", "name: small", {"small"}));
  c.push_back(scene_edit("no_fill_amount", "fill with neither ratio nor counts", "fill: {ratio: 0.1}", "fill: {packing: 0.6}",
                         {"fill"}));
  c.push_back(scene_edit("no_rotation", "rotation section missing", "rotation: {speed_rpm: 15}\n", "", {"rotation"}));
  c.push_back(scene_edit("no_duration", "duration section missing", "duration: {revolutions: 1}\n", "", {"duration"}));
  c.push_back(scene_edit("unknown_tangential_limit", "contact.tangential_limit naming no rule", "duration: {revolutions: 1}\n",
                         "duration: {revolutions: 1}\ncontact: {tangential_limit: spring}\n",
                         {"contact.tangential_limit", "total_force", "spring_force"}));
  c.push_back(scene_edit("unknown_index_class", "index_class naming no class", "duration: {revolutions: 1}\n",
                         "duration: {revolutions: 1}\nindex_class: medium\n", {"index_class", "medium"}));
  c.push_back(scene_edit("include_missing", "include of a missing file", "name: bad\n", "name: bad\ninclude: nowhere.yaml\n",
                         {"include", "nowhere.yaml", "does not exist"}));
  c.push_back(scene_edit("include_is_map", "include that is a map", "name: bad\n", "name: bad\ninclude: {file: a.yaml}\n",
                         {"include"}));
  // Physics set-up checks.
  c.push_back(scene_edit("time_step_above_bound", "fixed time step above the Rayleigh bound", "duration: {revolutions: 1}\n",
                         "duration: {revolutions: 1}\ntime_step: {fixed_s: 1.0e-3}\n", {"time_step.fixed_s", "Rayleigh bound"}));
  c.push_back(scene_edit("stability_limit_above_2", "time_step.stability_limit beyond its range", "duration: {revolutions: 1}\n",
                         "duration: {revolutions: 1}\ntime_step: {stability_limit: 3}\n", {"time_step.stability_limit", "(0, 2]"}));
  c.push_back(scene_case("drum_too_small", "drum too small for the beads (10 mm drum, 400 beads of 2 and 3 mm)", [] {
                           return edit(edit(kScene, "diameter_mm: 40, depth_mm: 10", "diameter_mm: 10, depth_mm: 10"),
                                       "fill: {ratio: 0.1}", "fill: {counts: {small: 200, large: 200}}");
                         }, {"fill"}));
  c.push_back(scene_edit("drum_too_shallow", "drum shallower than a bead (depth 2 mm, 3 mm beads)", "diameter_mm: 40, depth_mm: 10",
                         "diameter_mm: 40, depth_mm: 2", {"drum", "too small"}));
  // Meshes.
  c.push_back({"mesh_missing", "shell mesh file missing", [] {
                 const fs::path s = mesh_scene("mesh_missing", [](DrumMeshes&) {});
                 fs::remove(s.parent_path() / "shell.obj");
                 return s.parent_path() / "shell.obj";
               }, "run", {"does not exist"}});
  c.push_back({"mesh_is_directory", "shell mesh path that is a folder (unreadable)", [] {
                 const fs::path s = mesh_scene("mesh_is_directory", [](DrumMeshes&) {});
                 fs::remove(s.parent_path() / "shell.obj");
                 fs::create_directories(s.parent_path() / "shell.obj");
                 return s.parent_path() / "shell.obj";
               }, "run", {"directory"}});
  c.push_back({"mesh_empty", "empty shell mesh file", [] {
                 const fs::path s = mesh_scene("mesh_empty", [](DrumMeshes&) {});
                 write(s.parent_path() / "shell.obj", "");
                 return s.parent_path() / "shell.obj";
               }, "run", {"empty"}});
  c.push_back({"mesh_garbage", "shell mesh file that is not a mesh (tests/data/bad/garbage.stl)", [] {
                 const fs::path s = mesh_scene("mesh_garbage", [](DrumMeshes&) {},
                                               edit(kMeshDrum, "shell.obj", kBad.string() + "/garbage.stl"));
                 return kBad / "garbage.stl";
               }, "run", {"cannot read mesh file"}});
  c.push_back({"mesh_truncated_stl", "binary STL cut off mid-triangle (tests/data/bad/truncated.stl)", [] {
                 const fs::path s = mesh_scene("mesh_truncated_stl", [](DrumMeshes&) {},
                                               edit(kMeshDrum, "shell.obj", kBad.string() + "/truncated.stl"));
                 return kBad / "truncated.stl";
               }, "run", {"cannot read mesh file"}});
  c.push_back({"mesh_nan_vertex", "OBJ vertex with a `nan` coordinate", [] {
                 const fs::path s = mesh_scene("mesh_nan_vertex", [](DrumMeshes&) {});
                 write(s.parent_path() / "front.obj", "v 0 0 5\nv nan 10 5\nv 10 0 5\nf 1 2 3\n");
                 return s.parent_path() / "front.obj";
               }, "run", {"non-finite"}});
  c.push_back(mesh_case("mesh_degenerate_repeated", "degenerate triangle (a corner repeated)",
                        [](DrumMeshes& m) { m.front.triangles.push_back({0, 1, 1}); }, "front.obj", {"degenerate"}));
  c.push_back(mesh_case("mesh_degenerate_collinear", "degenerate triangle (three collinear corners)", [](DrumMeshes& m) {
                          const int n = static_cast<int>(m.rear.vertices.size());
                          m.rear.vertices.push_back({0.0, 0.0, -0.005});
                          m.rear.vertices.push_back({0.001, 0.0, -0.005});
                          m.rear.vertices.push_back({0.002, 0.0, -0.005});
                          m.rear.triangles.push_back({n, n + 1, n + 2});
                        }, "rear.obj", {"degenerate"}));
  c.push_back(mesh_case("mesh_no_triangles", "mesh file with points only", [](DrumMeshes&) {}, "rear.obj", {"no triangles"}));
  c.back().make = [] {
    const fs::path s = mesh_scene("mesh_no_triangles", [](DrumMeshes&) {});
    write(s.parent_path() / "rear.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
    return s.parent_path() / "rear.obj";
  };
  c.push_back(mesh_case("mesh_not_closed", "drum not closed (rear panel replaced by a small triangle)", [](DrumMeshes& m) {
                          m.rear.vertices = {{0, 0, -0.005}, {0.001, 0, -0.005}, {0, 0.001, -0.005}};
                          m.rear.triangles = {{0, 1, 2}};
                        }, "shell.obj", {"gap", "leak"}));
  c.push_back(mesh_case("mesh_gap_wider_than_bead", "slit in the shell wider than a bead (one facet removed)",
                        [](DrumMeshes& m) { m.shell.triangles.erase(m.shell.triangles.begin()); }, "shell.obj", {"gap", "leak"}));
  c.push_back(mesh_case("shell_not_centred", "shell not centred on z = 0", [](DrumMeshes& m) {
                          for (auto& v : m.shell.vertices) v.z() += 0.002;
                        }, "shell.obj", {"centred"}));
  c.push_back({"mesh_ply_without_magic", "PLY shell whose first line is `pLy` (fuzz_mesh: hung assimp)", [] {
                 const fs::path s = mesh_scene("mesh_ply_without_magic", [](DrumMeshes&) {},
                                               edit(kMeshDrum, "shell.obj", "shell.ply"));
                 write(s.parent_path() / "shell.ply",
                       "pLy\nformat ascii 1.0\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n");
                 return s.parent_path() / "shell.ply";
               }, "run", {"PLY header", "'ply'"}});
  c.push_back({"mesh_unsupported_format", "shell mesh with an extension other than .stl, .obj, .ply", [] {
                 const fs::path s = mesh_scene("mesh_unsupported_format", [](DrumMeshes&) {},
                                               edit(kMeshDrum, "shell.obj", "shell.off"));
                 write(s.parent_path() / "shell.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
                 return s.parent_path() / "shell.off";
               }, "run", {"not supported", ".stl, .obj or .ply"}});
  c.push_back({"mesh_bad_units", "mesh units `inch`", [] {
                 const fs::path s = mesh_scene("mesh_bad_units", [](DrumMeshes&) {}, edit(kMeshDrum, "units: mm", "units: inch"));
                 return s;
               }, "run", {"drum.mesh.units"}});
  // Snapshots (tumble analyze SNAPSHOT --format tumble).
  c.push_back(snapshot_case("snapshot_empty", "empty snapshot", [] { return ""; }, {"format", "truncated"}));
  c.push_back(snapshot_case("snapshot_wrong_format", "snapshot of another format version",
                            [] { return snapshot_edit("tumble-snapshot/1", "tumble-snapshot/9"); }, {"format", "tumble-snapshot/9"}));
  c.push_back(snapshot_case("snapshot_truncated_header", "snapshot cut off in the header",
                            [] { return cut_after_line(snapshot_text(), 6); }, {"truncated"}));
  c.push_back(snapshot_case("snapshot_truncated_beads", "snapshot cut off in the bead rows",
                            [] { return cut_after_line(snapshot_text(), 19); }, {"beads", "truncated"}));
  c.push_back(snapshot_case("snapshot_truncated_contacts", "snapshot cut off in the contact rows", [] {
                              const std::string t = snapshot_text();
                              return t.substr(0, t.rfind("2,3"));
                            }, {"contacts", "truncated"}));
  c.push_back(snapshot_case("snapshot_huge_count", "bead count 100000000 with 3 rows (no 12 GB allocation)",
                            [] { return snapshot_edit("beads: 3", "beads: 100000000"); }, {"beads", "after 3 of 100000000"}));
  c.push_back(snapshot_case("snapshot_bad_number", "bead row with a bad number", [] { return snapshot_edit(",0.001,", ",0.0o1,"); },
                            {"radius_m", "0.0o1"}));
  c.push_back(snapshot_case("snapshot_nan", "bead row with `nan` position", [] { return snapshot_edit(",-0.015,", ",nan,"); },
                            {"position", "finite"}));
  c.push_back(snapshot_case("snapshot_short_row", "bead row with 12 fields", [] { return snapshot_edit(",none\n", "\n"); },
                            {"13 comma-separated fields"}));
  c.push_back(snapshot_case("snapshot_bad_class", "bead of class 7 with 2 class lines", [] { return snapshot_edit("\n2,1,", "\n2,7,"); },
                            {"class", "[0, 1]"}));
  c.push_back(snapshot_case("snapshot_negative_radius", "bead with a negative radius",
                            [] { return snapshot_edit(",0.0015,", ",-0.0015,"); }, {"radius must be > 0"}));
  c.push_back(snapshot_case("snapshot_bad_colour", "class colour `red`", [] { return snapshot_edit("#ff0000", "red"); },
                            {"colour"}));
  c.push_back(snapshot_case("snapshot_zero_drum", "drum diameter 0", [] {
                              std::string t = snapshot_text();
                              const auto p = t.find("drum_inner_diameter_m: ");
                              return t.replace(p, t.find('\n', p) - p, "drum_inner_diameter_m: 0");
                            },
                            {"drum_inner_diameter_m", "> 0"}));
  // A start from a snapshot (fill.from_snapshot).
  c.push_back(start_case("start_with_counts", "fill.from_snapshot together with counts", snapshot_text,
                         "from_snapshot: SNAP, counts: {small: 2, large: 1}", {"fill.counts", "from_snapshot"}));
  c.push_back(start_case("start_missing", "fill.from_snapshot naming a missing file", snapshot_text, "from_snapshot: nowhere.txt",
                         {"fill.from_snapshot", "nowhere.txt", "does not exist"}));
  c.push_back(start_case("start_unknown_class", "start snapshot with a class the scene lacks",
                         [] { return snapshot_edit("class: 1 large", "class: 1 medium"); }, "from_snapshot: SNAP",
                         {"fill.from_snapshot", "'medium'", "small, large"}));
  c.push_back(start_case("start_other_drum", "start snapshot of a 50 mm drum in a 40 mm scene", [] {
                           std::string t = snapshot_text();
                           const auto p = t.find("drum_inner_diameter_m: ");
                           return t.replace(p, t.find('\n', p) - p, "drum_inner_diameter_m: 0.05");
                         }, "from_snapshot: SNAP", {"fill.from_snapshot", "50 mm", "40 mm"}));
  c.push_back(start_case("start_bead_outside", "start snapshot with a bead beyond the shell",
                         [] { return snapshot_edit("\n3,0,0.001,0.008,-0.015,", "\n3,0,0.001,0.008,-0.025,"); }, "from_snapshot: SNAP",
                         {"fill.from_snapshot", "bead id 3", "overlaps the drum's wall"}));
  c.push_back(start_case("start_radius_in_mm", "start snapshot with radii in mm", [] { return snapshot_edit(",0.0015,", ",1.5,"); },
                         "from_snapshot: SNAP", {"fill.from_snapshot", "bead id 2", "metres"}));
  c.push_back(snapshot_case("snapshot_binary", "binary garbage as a snapshot",
                            [] { return std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16); }, {"format"}));
  return c;
}

class BadInput : public ::testing::TestWithParam<Case> {};

std::string args_for(const Case& k, const fs::path& file) {
  if (k.command == "run") {
    // A mesh case names the mesh in its message but runs the scene next to it.
    fs::path scene = file;
    if (file.extension() != ".yaml" || k.id.rfind("mesh", 0) == 0 || k.id == "shell_not_centred")
      scene = work_dir() / k.id / "scene.yaml";
    if (!fs::exists(scene)) scene = file;
    // --until: a scene that is wrongly accepted stops at once instead of running for minutes.
    return "run '" + scene.string() + "' --until 1e-6 --out '" + (work_dir() / (k.id + ".out")).string() + "'";
  }
  return "analyze '" + file.string() + "' --format tumble --out '" + (work_dir() / (k.id + ".analysis")).string() + "'";
}

}  // namespace

TEST_P(BadInput, ExitsTwoNamingFileAndProblem) {
  const Case& k = GetParam();
  const fs::path file = k.make();
  const Outcome o = run_tumble(args_for(k, file), k.id);
  catalogue(k.id, k.what, o.signalled ? "CRASH (signal " + std::to_string(o.signal) + ")"
                                      : "exit " + std::to_string(o.status) + ": `" + shown(o.err) + "`");
  ASSERT_FALSE(o.signalled) << "signal " << o.signal << "\n" << o.err;
  EXPECT_EQ(o.status, 2) << o.err;
  EXPECT_NE(o.err.find(file.string()), std::string::npos) << "message does not name " << file << ":\n" << o.err;
  for (const auto& e : k.expect) EXPECT_NE(o.err.find(e), std::string::npos) << "no '" << e << "' in:\n" << o.err;
  // One message, not a stack of them.
  EXPECT_LE(std::count(o.err.begin(), o.err.end(), '\n'), 2) << o.err;
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadInput, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& i) { return i.param.id; });

// The base inputs the table breaks are themselves good, so each case fails for its one change.
TEST(BadInputBase, SceneAndMeshDrumAreAccepted) {
  EXPECT_NO_THROW(Simulation(parse_scene(kScene, "base.yaml", work_dir().string())));
  const fs::path s = mesh_scene("base_mesh", [](DrumMeshes&) {});
  EXPECT_NO_THROW(Simulation(read_scene(s.string())));
  const fs::path snap = work_dir() / "base_snapshot.txt";
  write(snap, snapshot_text());
  EXPECT_NO_THROW(read_snapshot(snap.string()));
}

// Inverted normals are accepted: the engine's contacts are two-sided (TriangleMesh.hpp), so a
// panel wound the other way holds the beads the same. Listed in the catalogue as accepted.
TEST(BadInputBase, InvertedNormalsAreAccepted) {
  const fs::path s = mesh_scene("inverted_normals", [](DrumMeshes& m) {
    for (TriangleMesh* t : {&m.shell, &m.front, &m.rear})
      for (auto& tri : t->triangles) std::swap(tri[1], tri[2]);
  });
  std::string result = "accepted (contacts are two-sided)";
  try {
    Simulation sim(read_scene(s.string()));
    EXPECT_GT(sim.world().beads().size(), 0u);
  } catch (const std::exception& e) {
    result = std::string("refused: ") + e.what();
    ADD_FAILURE() << e.what();
  }
  catalogue("inverted_normals", "shell and panels with inverted normals (every triangle wound the other way)", result);
}

// Scene files: the quickstart reads; bad files are refused naming the line and the key.
#include "scenes/InputError.hpp"
#include "scenes/SceneReader.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

using namespace tumble;

namespace {

const std::string kScenes = std::string(TUMBLE_SOURCE_DIR) + "/scenes";

// A valid scene (the quickstart's shape) with one line replaced.
std::string scene_text(const std::string& from = "", const std::string& to = "") {
  std::string t =
      "name: t\n"
      "include: paper-materials.yaml\n"
      "drum:\n"
      "  generate: {diameter_mm: 100, depth_mm: 15}\n"
      "classes:\n"
      "  - {name: small, diameter_mm: 2, material: CA}\n"
      "  - {name: large, diameter_mm: 3, material: CA}\n"
      "fill: {ratio: 0.125}\n"
      "rotation: {speed_rpm: 15}\n"
      "duration: {revolutions: 2}\n";
  if (!from.empty()) {
    const auto p = t.find(from);
    EXPECT_NE(p, std::string::npos) << from;
    t.replace(p, from.size(), to);
  }
  return t;
}

InputError parse_error(const std::string& text) {
  try {
    parse_scene(text, "bad.yaml", kScenes);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return InputError("", 0, "", "");
}

}  // namespace

TEST(SceneReader, QuickstartReads) {
  const Scene s = read_scene(kScenes + "/quickstart.yaml");
  EXPECT_EQ(s.name, "quickstart");
  ASSERT_EQ(s.classes.size(), 2u);
  EXPECT_DOUBLE_EQ(s.classes[1].diameter_m, 0.003);
  EXPECT_EQ(s.materials.size(), 4u);
  EXPECT_DOUBLE_EQ(s.pairs.get(s.material_index("CA"), s.material_index("glass")).sliding_friction, 0.2);
  EXPECT_DOUBLE_EQ(s.drum.inner_diameter_m, 0.1);
  EXPECT_TRUE(std::holds_alternative<ConstantDirectionalTorque>(s.model.rolling));
}

TEST(SceneReader, ValidTextParses) { EXPECT_NO_THROW(parse_scene(scene_text(), "ok.yaml", kScenes)); }

TEST(SceneReader, UnknownKeyNamesLineAndKey) {
  const InputError e = parse_error(scene_text("fill: {ratio: 0.125}", "fill: {ratio: 0.125, colour: red}"));
  EXPECT_EQ(e.line(), 8);
  EXPECT_EQ(e.key(), "fill.colour");
  EXPECT_NE(std::string(e.what()).find("unknown key"), std::string::npos);
}

TEST(SceneReader, NegativeDiameterNamesRange) {
  const InputError e = parse_error(scene_text("diameter_mm: 2,", "diameter_mm: -2,"));
  EXPECT_EQ(e.line(), 6);
  EXPECT_EQ(e.key(), "classes[0].diameter_mm");
  EXPECT_NE(std::string(e.what()).find("(0, 1000]"), std::string::npos) << e.what();
}

TEST(SceneReader, FillAboveOneIsRefused) {
  const InputError e = parse_error(scene_text("ratio: 0.125", "ratio: 1.5"));
  EXPECT_EQ(e.key(), "fill.ratio");
  EXPECT_EQ(e.line(), 8);
}

TEST(SceneReader, MissingMeshNamesFile) {
  const InputError e = parse_error(scene_text("  generate: {diameter_mm: 100, depth_mm: 15}",
                                              "  mesh: {shell: nowhere.stl, front: f.stl, rear: r.stl}"));
  EXPECT_EQ(e.key(), "drum.mesh.shell");
  EXPECT_NE(std::string(e.what()).find("nowhere.stl"), std::string::npos);
}

TEST(SceneReader, OtherBadValues) {
  EXPECT_EQ(parse_error(scene_text("speed_rpm: 15", "speed_rpm: fast")).key(), "rotation.speed_rpm");
  EXPECT_EQ(parse_error(scene_text("material: CA}", "material: wood}")).key(), "classes[0].material");
  EXPECT_EQ(parse_error(scene_text("duration: {revolutions: 2}", "duration: {}")).key(), "duration.revolutions");
  EXPECT_EQ(parse_error(scene_text("name: t\n", "name: t\nseed: -4\n")).key(), "seed");
  EXPECT_EQ(parse_error("drum: [unclosed\n").line(), 2);
}

TEST(SceneReader, OverlapLimitReadsAsAFractionAndIsRangeChecked) {
  EXPECT_DOUBLE_EQ(parse_scene(scene_text(), "ok.yaml", kScenes).max_overlap_ratio, 0.05);
  const Scene raised = parse_scene(scene_text("name: t\n", "name: t\nmax_overlap_percent: 8\n"), "ok.yaml", kScenes);
  EXPECT_DOUBLE_EQ(raised.max_overlap_ratio, 0.08);
  for (const char* bad : {"0", "60", "lots"}) {
    const InputError e = parse_error(scene_text("name: t\n", std::string("name: t\nmax_overlap_percent: ") + bad + "\n"));
    EXPECT_EQ(e.key(), "max_overlap_percent") << bad;
    EXPECT_EQ(e.line(), 2) << bad;
    if (std::string(bad) != "lots") {
      EXPECT_NE(std::string(e.what()).find("(0, 50]"), std::string::npos) << e.what();
    }
  }
}

TEST(SceneReader, PerBeadSkinsReadInMillimetresAndMillisecondsAndAreRangeChecked) {
  EXPECT_FALSE(parse_scene(scene_text(), "ok.yaml", kScenes).per_bead_skin.enabled);
  const Scene s = parse_scene(
      scene_text("name: t\n", "name: t\nskin_per_bead: {min_mm: 0.12, max_mm: 0.6, lookahead_ms: 2.5, wall_mm: 0.2}\n"),
      "ok.yaml", kScenes);
  ASSERT_TRUE(s.per_bead_skin.enabled);
  EXPECT_DOUBLE_EQ(s.per_bead_skin.min_m, 1.2e-4);
  EXPECT_DOUBLE_EQ(s.per_bead_skin.max_m, 6e-4);
  EXPECT_DOUBLE_EQ(s.per_bead_skin.lookahead_s, 2.5e-3);
  EXPECT_DOUBLE_EQ(s.per_bead_skin.wall_m, 2e-4);
  const Scene defaults =
      parse_scene(scene_text("name: t\n", "name: t\nskin_per_bead: {min_mm: 0.1, max_mm: 0.5}\n"), "ok.yaml", kScenes);
  EXPECT_DOUBLE_EQ(defaults.per_bead_skin.lookahead_s, 3e-3);
  EXPECT_DOUBLE_EQ(defaults.per_bead_skin.wall_m, 2.25e-4);
  EXPECT_TRUE(defaults.per_bead_skin.drum_frame);
  EXPECT_FALSE(parse_scene(scene_text("name: t\n", "name: t\nskin_per_bead: {min_mm: 0.1, max_mm: 0.5, frame: lab}\n"),
                           "ok.yaml", kScenes)
                   .per_bead_skin.drum_frame);
  const struct {
    const char* body;
    const char* key;
  } bad[] = {{"{min_mm: 0, max_mm: 0.5}", "min_mm"},
             {"{min_mm: 0.2, max_mm: 0.1}", "max_mm"},
             {"{max_mm: 0.5}", "min_mm"},
             {"{min_mm: 0.1, max_mm: 0.5, lookahead_ms: -1}", "lookahead_ms"},
             {"{min_mm: 0.1, max_mm: 0.5, wall_mm: 0}", "wall_mm"},
             {"{min_mm: 0.1, max_mm: 0.5, speed: 3}", "speed"},
             {"{min_mm: 0.1, max_mm: 0.5, frame: drums}", "frame"}};
  for (const auto& b : bad) {
    const InputError e = parse_error(scene_text("name: t\n", std::string("name: t\nskin_per_bead: ") + b.body + "\n"));
    EXPECT_NE(e.key().find(b.key), std::string::npos) << b.body << ": " << e.what();
    EXPECT_EQ(e.line(), 2) << b.body;
  }
}

TEST(SceneReader, MeshFilesFromAssetsResolveRelativeToScene) {
  const std::string t = scene_text("  generate: {diameter_mm: 100, depth_mm: 15}",
                                   "  mesh: {shell: ../assets/drum100/shell.stl, front: ../assets/drum100/front.stl, "
                                   "rear: ../assets/drum100/rear.stl}");
  const Scene s = parse_scene(t, "mesh.yaml", kScenes);
  ASSERT_TRUE(s.drum.files.has_value());
  EXPECT_TRUE(std::filesystem::exists(s.drum.files->shell));
}

TEST(SceneReader, TumbleRunExitsNonZeroNamingLineAndKey) {
  const auto dir = std::filesystem::temp_directory_path() / "tumble_bad_scene";
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(kScenes + "/paper-materials.yaml", dir / "paper-materials.yaml",
                             std::filesystem::copy_options::overwrite_existing);
  {
    std::ofstream f(dir / "bad.yaml");
    f << scene_text("fill: {ratio: 0.125}", "fill: {ratio: 0.125, colour: red}");
  }
  const std::string log = (dir / "err.txt").string();
  const int rc = std::system((std::string(TUMBLE_BINARY) + " run " + (dir / "bad.yaml").string() + " --out " +
                              (dir / "out").string() + " 2> " + log).c_str());
  EXPECT_NE(rc, 0);
  std::ifstream in(log);
  const std::string err((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(err.find("bad.yaml:8"), std::string::npos) << err;
  EXPECT_NE(err.find("fill.colour"), std::string::npos) << err;
}

TEST(SceneReader, CdtVariantKeysReadAndAreRefusedForOtherLaws) {
  const std::string base = "duration: {revolutions: 2}\n";
  const Scene d = parse_scene(scene_text(base, base + "contact: {rolling: constant_directional_torque}\n"), "ok.yaml", kScenes);
  const auto& def = std::get<ConstantDirectionalTorque>(d.model.rolling);
  EXPECT_EQ(def.lever, CdtLever::ContactArm);
  EXPECT_FALSE(def.elastic_normal_force);
  EXPECT_TRUE(def.clamp);
  const Scene l = parse_scene(
      scene_text(base, base + "contact: {cdt_lever: effective_radius, cdt_normal_force: elastic, cdt_clamp: false}\n"), "ok.yaml",
      kScenes);
  const auto& lig = std::get<ConstantDirectionalTorque>(l.model.rolling);
  EXPECT_EQ(lig.lever, CdtLever::EffectiveRadius);
  EXPECT_TRUE(lig.elastic_normal_force);
  EXPECT_FALSE(lig.clamp);
  const InputError e = parse_error(scene_text(base, base + "contact: {rolling: epsd, cdt_lever: effective_radius}\n"));
  EXPECT_EQ(e.key(), "contact.cdt_lever");
  EXPECT_NE(std::string(e.what()).find("only to rolling: constant_directional_torque"), std::string::npos) << e.what();
  const InputError v = parse_error(scene_text(base, base + "contact: {cdt_lever: radius}\n"));
  EXPECT_EQ(v.key(), "contact.cdt_lever");
}

TEST(SceneReader, ResetWallHistoryIsABoolean) {
  EXPECT_FALSE(parse_scene(scene_text(), "t.yaml", kScenes).rotation.reset_wall_history);
  EXPECT_TRUE(parse_scene(scene_text("speed_rpm: 15", "speed_rpm: 15, reset_wall_history: true"), "t.yaml", kScenes)
                  .rotation.reset_wall_history);
  EXPECT_EQ(parse_error(scene_text("speed_rpm: 15", "speed_rpm: 15, reset_wall_history: maybe")).key(),
            "rotation.reset_wall_history");
}

// Every scene file shipped under bench/ (the benchmark and scaling scenes that the docs'
// tables name) reads without error, so a renamed key or a moved include cannot rot them.
TEST(SceneReader, EveryBenchmarkSceneFileReads) {
  const std::filesystem::path bench = std::filesystem::path(TUMBLE_SOURCE_DIR) / "bench";
  std::size_t read = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(bench)) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().string());
    Scene s;
    ASSERT_NO_THROW(s = read_scene(e.path().string()));
    EXPECT_FALSE(s.name.empty());
    ++read;
  }
  EXPECT_GE(read, 9u);  // bench/*.yaml and bench/scaling/*.yaml
}

// The paper's run shipped as a user scene (scenes/paper-bisize-8-0B.yaml, the end-to-end run of
// docs/physics-checks.md) describes the same bed as the benchmark scene whose revolution the
// projection of docs/performance.md times: a change to one without the other fails here.
TEST(SceneReader, ThePaperRunSceneIsTheBenchmarkBed) {
  const std::filesystem::path root(TUMBLE_SOURCE_DIR);
  const Scene run = read_scene((root / "scenes" / "paper-bisize-8-0B.yaml").string());
  const Scene bench = read_scene((root / "bench" / "paper-bisize-8-0B.yaml").string());
  EXPECT_EQ(run.fill.counts, bench.fill.counts);
  EXPECT_EQ(run.fill.counts, (std::vector<std::int64_t>{27905, 8183}));  // Table 1: 2 mm, 3 mm
  ASSERT_EQ(run.classes.size(), bench.classes.size());
  for (std::size_t c = 0; c < run.classes.size(); ++c) {
    EXPECT_EQ(run.classes[c].diameter_m, bench.classes[c].diameter_m);
    EXPECT_EQ(run.classes[c].material, bench.classes[c].material);
  }
  EXPECT_EQ(run.drum.inner_diameter_m, bench.drum.inner_diameter_m);
  EXPECT_EQ(run.drum.depth_m, bench.drum.depth_m);
  EXPECT_EQ(run.drum.baffles, 0);
  EXPECT_EQ(run.drum.materials.front, "glass");
  EXPECT_EQ(run.drum.materials.rear, "steel");
  EXPECT_EQ(run.rotation.speed_rpm, bench.rotation.speed_rpm);
  EXPECT_EQ(run.time_step.rayleigh_fraction, bench.time_step.rayleigh_fraction);
  EXPECT_EQ(run.duration.seconds, bench.duration.seconds);
  EXPECT_EQ(run.duration.seconds, std::optional<double>(120.0));  // Table 5: after 2 minutes
  EXPECT_EQ(run.per_bead_skin.min_m, bench.per_bead_skin.min_m);
  EXPECT_EQ(run.per_bead_skin.max_m, bench.per_bead_skin.max_m);
  EXPECT_EQ(run.settling.min_time_s, bench.settling.min_time_s);
  EXPECT_EQ(run.settling.max_time_s, bench.settling.max_time_s);
  EXPECT_EQ(run.seed, bench.seed);
  EXPECT_EQ(run.fill.initial, InitialState::Mixed);  // the paper's simulations start mixed
}

// The mini twins of the rear-panel test (bench/mini/, docs/physics-checks.md) differ only in the
// rear panel's material: the paper's steel against glass, as the front.
TEST(SceneReader, TheMiniTwinsDifferOnlyInTheRearPanel) {
  const std::filesystem::path mini = std::filesystem::path(TUMBLE_SOURCE_DIR) / "bench" / "mini";
  const Scene steel = read_scene((mini / "paper8-0B-mini.yaml").string());
  const Scene glass = read_scene((mini / "paper8-0B-mini-rear-glass.yaml").string());
  EXPECT_EQ(steel.drum.materials.rear, "steel");
  EXPECT_EQ(glass.drum.materials.rear, "glass");
  EXPECT_EQ(steel.drum.materials.front, "glass");
  EXPECT_EQ(steel.drum.materials.front, glass.drum.materials.front);
  EXPECT_EQ(steel.drum.materials.shell, glass.drum.materials.shell);
  EXPECT_EQ(steel.drum.inner_diameter_m, glass.drum.inner_diameter_m);
  EXPECT_EQ(steel.drum.depth_m, glass.drum.depth_m);
  EXPECT_EQ(steel.drum.depth_m, 0.042);  // the paper's depth
  ASSERT_EQ(steel.classes.size(), glass.classes.size());
  for (std::size_t c = 0; c < steel.classes.size(); ++c) {
    EXPECT_EQ(steel.classes[c].diameter_m, glass.classes[c].diameter_m);
    EXPECT_EQ(steel.classes[c].material, glass.classes[c].material);
  }
  EXPECT_EQ(steel.fill.ratio, glass.fill.ratio);
  EXPECT_EQ(steel.fill.packing, glass.fill.packing);
  EXPECT_EQ(steel.rotation.speed_rpm, glass.rotation.speed_rpm);
  EXPECT_EQ(steel.time_step.rayleigh_fraction, glass.time_step.rayleigh_fraction);
  EXPECT_EQ(steel.duration.seconds, glass.duration.seconds);
  EXPECT_EQ(steel.settling.max_time_s, glass.settling.max_time_s);
  EXPECT_EQ(steel.per_bead_skin.max_m, glass.per_bead_skin.max_m);
  EXPECT_EQ(steel.seed, glass.seed);
}

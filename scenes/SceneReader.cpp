#include "scenes/SceneReader.hpp"

#include "scenes/InputError.hpp"
#include "scenes/SnapshotIO.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace tumble {

namespace fs = std::filesystem;

namespace {

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// A YAML map together with the file it came from; every accessor validates.
class Section {
 public:
  Section(YAML::Node node, std::string file, std::string path)
      : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

  int line() const { return node_.Mark().line >= 0 ? node_.Mark().line + 1 : 0; }
  int line_of(const std::string& key) const {
    for (auto it = node_.begin(); it != node_.end(); ++it)
      if (it->first.as<std::string>() == key) return it->first.Mark().line + 1;
    return line();
  }
  std::string key_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  [[noreturn]] void fail(const std::string& key, const std::string& msg) const {
    throw InputError(file_, line_of(key), key_path(key), msg);
  }
  const std::string& file() const { return file_; }

  void require_map() const {
    if (!node_.IsMap()) throw InputError(file_, line(), path_, "expected a map of keys");
  }
  void allow_only(std::initializer_list<const char*> keys) const {
    require_map();
    std::set<std::string> ok(keys.begin(), keys.end());
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      const std::string k = it->first.as<std::string>();
      if (!ok.count(k)) {
        std::string list;
        for (const auto& a : ok) list += (list.empty() ? "" : ", ") + a;
        throw InputError(file_, it->first.Mark().line + 1, key_path(k), "unknown key; allowed here: " + list);
      }
    }
  }
  bool has(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull(); }
  YAML::Node raw(const std::string& key) const { return node_[key]; }
  Section sub(const std::string& key) const {
    if (!has(key)) fail(key, "missing section");
    Section s(node_[key], file_, key_path(key));
    s.require_map();
    return s;
  }

  double number(const std::string& key, double lo, double hi, bool lo_open, bool hi_open,
                const std::string& unit = "") const {
    if (!has(key)) fail(key, "missing; expected a number in " + range(lo, hi, lo_open, hi_open, unit));
    double v = 0;
    try {
      v = node_[key].as<double>();
    } catch (const YAML::Exception&) {
      fail(key, "expected a number, found '" + scalar(key) + "'");
    }
    const bool bad = !std::isfinite(v) || (lo_open ? v <= lo : v < lo) || (hi_open ? v >= hi : v > hi);
    if (bad) fail(key, "value " + scalar(key) + " outside the allowed range " + range(lo, hi, lo_open, hi_open, unit));
    return v;
  }
  double number_or(const std::string& key, double def, double lo, double hi, bool lo_open, bool hi_open,
                   const std::string& unit = "") const {
    return has(key) ? number(key, lo, hi, lo_open, hi_open, unit) : def;
  }
  long long integer(const std::string& key, long long lo, long long hi) const {
    if (!has(key)) fail(key, "missing; expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    long long v = 0;
    try {
      v = node_[key].as<long long>();
    } catch (const YAML::Exception&) {
      fail(key, "expected an integer, found '" + scalar(key) + "'");
    }
    if (v < lo || v > hi)
      fail(key, "value " + std::to_string(v) + " outside the allowed range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
  }
  std::string text(const std::string& key) const {
    if (!has(key)) fail(key, "missing; expected a text value");
    if (!node_[key].IsScalar()) fail(key, "expected a text value");
    return node_[key].as<std::string>();
  }
  std::string choice(const std::string& key, std::initializer_list<const char*> options, const std::string& def) const {
    const std::string v = has(key) ? text(key) : def;
    std::string list;
    for (const char* o : options) {
      if (v == o) return v;
      list += (list.empty() ? "" : ", ") + std::string(o);
    }
    fail(key, "'" + v + "' is not one of: " + list);
  }
  bool boolean(const std::string& key, bool def) const {
    if (!has(key)) return def;
    try {
      return node_[key].as<bool>();
    } catch (const YAML::Exception&) {
      fail(key, "expected true or false, found '" + scalar(key) + "'");
    }
  }

 private:
  std::string scalar(const std::string& key) const {
    return node_[key].IsScalar() ? node_[key].Scalar() : std::string("(not a single value)");
  }
  static std::string range(double lo, double hi, bool lo_open, bool hi_open, const std::string& unit) {
    std::string s = (lo_open ? "(" : "[") + fmt(lo) + ", " + (std::isinf(hi) ? "inf" : fmt(hi)) + (hi_open ? ")" : "]");
    return unit.empty() ? s : s + " " + unit;
  }
  YAML::Node node_;
  std::string file_;
  std::string path_;
};

constexpr double kInf = std::numeric_limits<double>::infinity();

YAML::Node load_yaml(const std::string& text, const std::string& file) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(file, e.mark.line + 1, "", "not valid YAML: " + e.msg);
  }
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "", "cannot open the file");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// fs::exists without the throwing overload: a path too long or otherwise unusable counts as
// missing (found by fuzz_scene: a long include name ended in an uncaught filesystem_error).
bool exists(const std::string& p) {
  std::error_code ec;
  return fs::exists(p, ec);
}

std::string resolve(const std::string& base_dir, const std::string& p) {
  const fs::path q(p);
  return q.is_absolute() ? p : (fs::path(base_dir) / q).lexically_normal().string();
}

}  // namespace

int Scene::material_index(const std::string& name) const {
  for (std::size_t k = 0; k < materials.size(); ++k)
    if (materials[k].name == name) return static_cast<int>(k);
  return -1;
}

int Scene::class_index(const std::string& name) const {
  for (std::size_t k = 0; k < classes.size(); ++k)
    if (classes[k].name == name) return static_cast<int>(k);
  return -1;
}

namespace {

struct Source {
  YAML::Node root;
  std::string file;
  std::string dir;
};

// The section named key: from the scene itself, else from the first include that has it.
std::optional<Section> find_section(const std::vector<Source>& sources, const std::string& key) {
  for (const auto& src : sources)
    if (src.root[key].IsDefined() && !src.root[key].IsNull()) return Section(src.root[key], src.file, key);
  return std::nullopt;
}

}  // namespace

namespace {
Scene parse_scene_text(const std::string& text, const std::string& file, const std::string& base_dir) {
  Scene scene;
  scene.file = file;
  std::vector<Source> sources;
  sources.push_back({load_yaml(text, file), file, base_dir});
  const YAML::Node root = sources[0].root;  // a handle: sources may reallocate
  if (!root.IsMap()) throw InputError(file, 1, "", "a scene file is a YAML map of sections (name, drum, classes, ...)");
  Section top(root, file, "");
  top.allow_only({"name", "include", "materials", "pairs", "contact", "drum", "classes", "index_class", "fill",
                  "settling", "rotation", "time_step", "duration", "output", "skin_mm", "skin_per_bead", "max_overlap_percent", "reorder_every_rebuilds", "seed",
                  "threads"});
  scene.name = top.has("name") ? top.text("name") : fs::path(file).stem().string();
  std::string resolved = text;

  // Includes: files holding materials, pairs and contact sections (e.g. scenes/paper-materials.yaml).
  if (top.has("include")) {
    std::vector<std::string> inc;
    const YAML::Node n = root["include"];
    if (n.IsScalar()) inc.push_back(n.as<std::string>());
    else if (n.IsSequence()) for (const auto& e : n) inc.push_back(e.as<std::string>());
    else top.fail("include", "expected a file name or a list of file names");
    for (const auto& f : inc) {
      const std::string path = resolve(base_dir, f);
      if (!exists(path)) top.fail("include", "included file '" + path + "' does not exist");
      const std::string t = read_text(path);
      Source src{load_yaml(t, path), path, fs::path(path).parent_path().string()};
      Section s(src.root, path, "");
      s.allow_only({"materials", "pairs", "contact"});
      resolved += "\n# ---- included from " + path + "\n# " ;
      for (char c : t) { resolved += c; if (c == '\n') resolved += "# "; }
      resolved += "\n";
      sources.push_back(src);
    }
  }
  scene.resolved_text = resolved;

  // Materials.
  const auto mats = find_section(sources, "materials");
  if (!mats) top.fail("materials", "missing: the scene or an included file must define materials");
  mats->require_map();
  {
    YAML::Node mnode;
    for (const auto& src : sources)
      if (src.root["materials"].IsDefined()) { mnode = src.root["materials"]; break; }
    for (auto it = mnode.begin(); it != mnode.end(); ++it) {
      const std::string name = it->first.as<std::string>();
      Section m(it->second, mats->file(), "materials." + name);
      m.allow_only({"density_kg_m3", "youngs_modulus_pa", "poisson_ratio", "shear_modulus_pa"});
      Material mat;
      mat.name = name;
      mat.density_kg_m3 = m.number("density_kg_m3", 0, 1e5, true, false, "kg/m^3");
      mat.youngs_modulus_pa = m.number("youngs_modulus_pa", 0, 1e13, true, false, "Pa");
      mat.poisson_ratio = m.number("poisson_ratio", 0, 0.5, false, true);
      mat.shear_modulus_pa = m.number_or("shear_modulus_pa", shear_modulus_from(mat.youngs_modulus_pa, mat.poisson_ratio),
                                         0, 1e13, true, false, "Pa");
      scene.materials.push_back(mat);
    }
  }
  if (scene.materials.empty()) mats->fail("", "no materials defined");

  // Pair table.
  scene.pairs = PairTable(scene.materials.size());
  {
    const auto pairs = find_section(sources, "pairs");
    if (!pairs) top.fail("pairs", "missing: the material-pair table (friction, restitution, rolling friction)");
    YAML::Node pnode;
    std::string pfile;
    for (const auto& src : sources)
      if (src.root["pairs"].IsDefined()) { pnode = src.root["pairs"]; pfile = src.file; break; }
    if (!pnode.IsSequence()) throw InputError(pfile, pnode.Mark().line + 1, "pairs", "expected a list of pairs");
    int k = 0;
    for (const auto& e : pnode) {
      Section p(e, pfile, "pairs[" + std::to_string(k++) + "]");
      p.allow_only({"materials", "friction", "restitution", "rolling_friction"});
      const YAML::Node mm = e["materials"];
      if (!mm.IsSequence() || mm.size() != 2) p.fail("materials", "expected two material names, e.g. [CA, steel]");
      const int a = scene.material_index(mm[0].as<std::string>()), b = scene.material_index(mm[1].as<std::string>());
      if (a < 0 || b < 0) p.fail("materials", "unknown material '" + (a < 0 ? mm[0] : mm[1]).as<std::string>() + "'");
      PairProperties pp;
      pp.sliding_friction = p.number("friction", 0, 10, false, false);
      pp.restitution = p.number("restitution", 0, 1, true, false);
      pp.rolling_friction = p.number_or("rolling_friction", 0, 0, 1, false, false);
      scene.pairs.set(a, b, pp);
    }
  }

  // Contact model slots.
  if (const auto c = find_section(sources, "contact")) {
    c->allow_only({"rolling", "epsd_damping_ratio", "cdt_lever", "cdt_normal_force", "cdt_clamp", "cohesion",
                   "cohesion_energy_density_j_m3", "clamp_normal_force", "tangential_limit"});
    const std::string rolling = c->choice("rolling", {"constant_directional_torque", "epsd", "none"}, "constant_directional_torque");
    if (rolling != "constant_directional_torque") {
      for (const char* key : {"cdt_lever", "cdt_normal_force", "cdt_clamp"})
        if (c->has(key)) c->fail(key, "applies only to rolling: constant_directional_torque (rolling is '" + rolling + "')");
      if (rolling == "none") scene.model.rolling = NoRollingResistance{};
      else scene.model.rolling = ElasticPlasticSpringDashpot{c->number_or("epsd_damping_ratio", 0.3, 0, 10, false, false)};
    } else {
      ConstantDirectionalTorque cdt;
      cdt.lever = c->choice("cdt_lever", {"contact_arm", "effective_radius"}, "contact_arm") == "effective_radius"
                      ? CdtLever::EffectiveRadius
                      : CdtLever::ContactArm;
      cdt.elastic_normal_force = c->choice("cdt_normal_force", {"total", "elastic"}, "total") == "elastic";
      cdt.clamp = c->boolean("cdt_clamp", true);
      scene.model.rolling = cdt;
    }
    const std::string coh = c->choice("cohesion", {"none", "sjkr"}, "none");
    if (coh == "sjkr") scene.model.cohesion = SimplifiedJkrCohesion{c->number("cohesion_energy_density_j_m3", 0, 1e9, false, false, "J/m^3")};
    scene.model.options.clamp_normal_force = c->boolean("clamp_normal_force", false);
    scene.model.options.tangential_limit = c->choice("tangential_limit", {"total_force", "spring_force"}, "total_force") == "spring_force"
                                               ? TangentialLimit::SpringForce
                                               : TangentialLimit::TotalForce;
  }

  // Drum.
  {
    const Section d = top.sub("drum");
    d.allow_only({"generate", "mesh", "materials"});
    if (d.has("generate") == d.has("mesh")) d.fail("generate", "give exactly one of 'generate' (a generated drum) or 'mesh' (mesh files)");
    if (d.has("generate")) {
      const Section g = d.sub("generate");
      g.allow_only({"diameter_mm", "depth_mm", "segments", "baffles", "baffle_height_mm", "baffle_thickness_mm", "baffle_first_angle_deg"});
      DrumMeshSettings m;
      m.diameter_m = 1e-3 * g.number("diameter_mm", 0, 1e5, true, false, "mm");
      m.depth_m = 1e-3 * g.number("depth_mm", 0, 1e5, true, false, "mm");
      m.segments = static_cast<int>(g.has("segments") ? g.integer("segments", 8, 100000) : 128);
      m.baffles = static_cast<int>(g.has("baffles") ? g.integer("baffles", 0, 1000) : 0);
      if (m.baffles > 0) {
        m.baffle_height_m = 1e-3 * g.number("baffle_height_mm", 0, 0.5e3 * m.diameter_m, true, true, "mm");
        m.baffle_thickness_m = 1e-3 * g.number_or("baffle_thickness_mm", 2, 0, 1e4, true, false, "mm");
      }
      m.baffle_first_angle_rad = g.number_or("baffle_first_angle_deg", 0, -360, 360, false, false, "deg") * M_PI / 180;
      scene.drum.generate = m;
      scene.drum.inner_diameter_m = m.diameter_m;
      scene.drum.depth_m = m.depth_m;
      scene.drum.baffles = m.baffles;
      scene.drum.baffle_height_m = m.baffle_height_m;
      scene.drum.baffle_thickness_m = m.baffle_thickness_m;
    } else {
      const Section m = d.sub("mesh");
      m.allow_only({"shell", "front", "rear", "baffles", "units", "baffle_height_mm", "baffle_thickness_mm"});
      DrumFiles f;
      for (auto [key, dst] : {std::pair<const char*, std::string*>{"shell", &f.shell}, {"front", &f.front}, {"rear", &f.rear}}) {
        *dst = resolve(base_dir, m.text(key));
        if (!exists(*dst)) m.fail(key, "mesh file '" + *dst + "' does not exist");
      }
      if (m.has("baffles")) {
        f.baffles = resolve(base_dir, m.text("baffles"));
        if (!exists(f.baffles)) m.fail("baffles", "mesh file '" + f.baffles + "' does not exist");
        scene.drum.baffle_height_m = 1e-3 * m.number_or("baffle_height_mm", 0, 0, 1e5, false, false, "mm");
        scene.drum.baffle_thickness_m = 1e-3 * m.number_or("baffle_thickness_mm", 2, 0, 1e5, false, false, "mm");
      }
      const std::string units = m.choice("units", {"mm", "m"}, "mm");
      f.metres_per_unit = units == "mm" ? 1e-3 : 1.0;
      scene.drum.files = f;
    }
    if (d.has("materials")) {
      const Section wm = d.sub("materials");
      wm.allow_only({"shell", "front", "rear", "baffles"});
      for (auto [key, dst] : {std::pair<const char*, std::string*>{"shell", &scene.drum.materials.shell},
                              {"front", &scene.drum.materials.front}, {"rear", &scene.drum.materials.rear},
                              {"baffles", &scene.drum.materials.baffles}})
        if (wm.has(key)) *dst = wm.text(key);
    }
    for (auto [key, name] : {std::pair<const char*, std::string>{"shell", scene.drum.materials.shell},
                             {"front", scene.drum.materials.front}, {"rear", scene.drum.materials.rear},
                             {"baffles", scene.drum.materials.baffles}})
      if (scene.material_index(name) < 0)
        throw InputError(file, d.line_of("materials"), std::string("drum.materials.") + key,
                         "unknown material '" + name + "' (define it under materials)");
  }

  // Bead classes.
  {
    if (!top.has("classes") || !root["classes"].IsSequence())
      top.fail("classes", "missing: a list of bead classes (name, diameter_mm, material, colour)");
    int k = 0;
    for (const auto& e : root["classes"]) {
      Section c(e, file, "classes[" + std::to_string(k++) + "]");
      c.allow_only({"name", "diameter_mm", "diameter_spread", "material", "colour"});
      BeadClass bc;
      bc.name = c.text("name");
      for (const auto& other : scene.classes)
        if (other.name == bc.name) c.fail("name", "class name '" + bc.name + "' used twice");
      bc.diameter_m = 1e-3 * c.number("diameter_mm", 0, 1e3, true, false, "mm");
      bc.diameter_spread = c.number_or("diameter_spread", 0, 0, 0.5, false, true);
      bc.material = c.text("material");
      if (scene.material_index(bc.material) < 0) c.fail("material", "unknown material '" + bc.material + "'");
      const std::string col = c.has("colour") ? c.text("colour") : "";
      if (col.empty()) {
        bc.colour = scene.classes.empty() ? std::array<std::uint8_t, 3>{0xe8, 0x73, 0x1c}
                                          : std::array<std::uint8_t, 3>{0x1c, 0x1c, 0x1c};
      } else if (!parse_hex_colour(col, bc.colour)) {
        c.fail("colour", "expected an sRGB colour '#rrggbb', found '" + col + "'");
      }
      scene.classes.push_back(bc);
    }
    if (scene.classes.empty()) top.fail("classes", "at least one bead class is needed");
    for (const auto& bc : scene.classes) {
      const int m = scene.material_index(bc.material);
      for (const std::string& wall : {scene.drum.materials.shell, scene.drum.materials.front, scene.drum.materials.rear})
        if (!scene.pairs.has(m, scene.material_index(wall)))
          top.fail("pairs", "no pair entry for materials [" + bc.material + ", " + wall + "], which touch");
      for (const auto& other : scene.classes)
        if (!scene.pairs.has(m, scene.material_index(other.material)))
          top.fail("pairs", "no pair entry for materials [" + bc.material + ", " + other.material + "], which touch");
      if (scene.drum.baffles > 0 || (scene.drum.files && !scene.drum.files->baffles.empty()))
        if (!scene.pairs.has(m, scene.material_index(scene.drum.materials.baffles)))
          top.fail("pairs", "no pair entry for materials [" + bc.material + ", " + scene.drum.materials.baffles + "]");
    }
    scene.index_class = 0;
    if (top.has("index_class")) {
      const std::string ic = top.text("index_class");
      scene.index_class = -1;
      for (std::size_t c = 0; c < scene.classes.size(); ++c)
        if (scene.classes[c].name == ic) scene.index_class = static_cast<int>(c);
      if (scene.index_class < 0) top.fail("index_class", "names no class: '" + ic + "'");
    }
  }

  // Fill.
  {
    const Section f = top.sub("fill");
    f.allow_only({"ratio", "packing", "volume_shares", "counts", "initial_state", "lattice_spacing", "from_snapshot"});
    if (f.has("from_snapshot")) {
      for (const char* k : {"ratio", "packing", "volume_shares", "counts", "initial_state", "lattice_spacing"})
        if (f.has(k)) f.fail(k, "not allowed with 'from_snapshot' (the snapshot gives the beads and their places)");
      scene.fill.from_snapshot = resolve(base_dir, f.text("from_snapshot"));
      if (!exists(scene.fill.from_snapshot))
        f.fail("from_snapshot", "snapshot file '" + scene.fill.from_snapshot + "' does not exist");
      const Snapshot start = read_snapshot(scene.fill.from_snapshot);  // InputError names its file and line
      std::vector<int> to_scene(start.classes.size(), -1);
      std::string names;
      for (const auto& bc : scene.classes) names += (names.empty() ? "" : ", ") + bc.name;
      for (std::size_t k = 0; k < start.classes.size(); ++k) {
        to_scene[k] = scene.class_index(start.classes[k].name);
        if (to_scene[k] < 0)
          f.fail("from_snapshot", "the snapshot's class '" + start.classes[k].name + "' is not a class of the scene (" + names + ")");
      }
      scene.fill.counts.assign(scene.classes.size(), 0);
      for (const int c : start.cls) ++scene.fill.counts[to_scene[c]];
      if (start.size() == 0) f.fail("from_snapshot", "the snapshot holds no beads");
    } else if (f.has("ratio") == f.has("counts")) f.fail("ratio", "give exactly one of 'ratio' (fill ratio of the drum volume) or 'counts' (beads per class)");
    if (f.has("ratio")) {
      scene.fill.ratio = f.number("ratio", 0, 0.6, true, false);
      scene.fill.packing = f.number_or("packing", 0.6, 0, 0.74, true, false);
      if (f.has("volume_shares")) {
        const Section vs = f.sub("volume_shares");
        double sum = 0;
        for (const auto& c : scene.classes) {
          const double v = vs.number(c.name, 0, 1, false, false);
          scene.fill.volume_shares.push_back(v);
          sum += v;
        }
        if (std::abs(sum - 1) > 1e-9) f.fail("volume_shares", "shares must add up to 1, they add up to " + fmt(sum));
      }
    } else if (f.has("counts")) {
      const Section c = f.sub("counts");
      for (const auto& bc : scene.classes) scene.fill.counts.push_back(c.integer(bc.name, 0, 100000000));
    }
    const std::string init = f.choice("initial_state", {"mixed", "side_by_side"}, "mixed");
    scene.fill.initial = init == "mixed" ? InitialState::Mixed : InitialState::SideBySide;
    scene.fill.lattice_spacing = f.number_or("lattice_spacing", 1.05, 1.0, 2.0, false, false);
  }

  if (top.has("settling")) {
    const Section s = top.sub("settling");
    s.allow_only({"max_time_s", "min_time_s", "kinetic_energy_per_bead_j", "gravity_ramp_s"});
    scene.settling.max_time_s = s.number_or("max_time_s", 2.0, 0, 1e4, false, false, "s");
    scene.settling.min_time_s = s.number_or("min_time_s", 0.1, 0, scene.settling.max_time_s, false, false, "s");
    scene.settling.kinetic_energy_per_bead_j = s.number_or("kinetic_energy_per_bead_j", 1e-9, 0, 1, true, false, "J");
    scene.settling.gravity_ramp_s = s.number_or("gravity_ramp_s", 0, 0, scene.settling.max_time_s, false, false, "s");
  }
  {
    const Section r = top.sub("rotation");
    r.allow_only({"speed_rpm", "ramp_s", "reset_wall_history"});
    scene.rotation.speed_rpm = r.number("speed_rpm", -1000, 1000, false, false, "rev/min");
    scene.rotation.ramp_s = r.number_or("ramp_s", 0, 0, 1e4, false, false, "s");
    scene.rotation.reset_wall_history = r.boolean("reset_wall_history", false);
  }
  if (top.has("time_step")) {
    const Section t = top.sub("time_step");
    t.allow_only({"rayleigh_fraction", "fixed_s", "force", "stability_limit"});
    if (t.has("fixed_s")) scene.time_step.fixed_s = t.number("fixed_s", 0, 1, true, false, "s");
    scene.time_step.rayleigh_fraction = t.number_or("rayleigh_fraction", 0.4, 0, 1, true, false);
    scene.time_step.force = t.boolean("force", false);
    if (t.has("stability_limit")) scene.time_step.stability_limit = t.number("stability_limit", 0, 2, true, false);
  }
  {
    const Section d = top.sub("duration");
    d.allow_only({"revolutions", "seconds"});
    if (d.has("revolutions") == d.has("seconds")) d.fail("revolutions", "give exactly one of 'revolutions' or 'seconds' (of rotation)");
    if (d.has("revolutions")) scene.duration.revolutions = d.number("revolutions", 0, 1e6, false, false);
    else scene.duration.seconds = d.number("seconds", 0, 1e7, false, false, "s");
    if (scene.duration.revolutions && scene.rotation.speed_rpm == 0)
      d.fail("revolutions", "a duration in revolutions needs rotation.speed_rpm != 0");
  }
  if (top.has("output")) {
    const Section o = top.sub("output");
    o.allow_only({"snapshot_interval_s", "timeseries_interval_s", "vtk", "contacts", "checkpoint_interval_s",
                  "checkpoint_wall_interval_s"});
    scene.output.snapshot_interval_s = o.number_or("snapshot_interval_s", 1.0, 0, 1e6, true, false, "s");
    scene.output.timeseries_interval_s = o.number_or("timeseries_interval_s", 0.05, 0, 1e6, true, false, "s");
    scene.output.vtk = o.boolean("vtk", true);
    scene.output.contacts = o.boolean("contacts", true);
    if (o.has("checkpoint_interval_s"))
      scene.output.checkpoint_interval_s = o.number("checkpoint_interval_s", 0, 1e7, true, false, "s");
    scene.output.checkpoint_wall_interval_s = o.number_or("checkpoint_wall_interval_s", 600, 0, 1e7, true, false, "s");
  }
  scene.skin_m = 1e-3 * top.number_or("skin_mm", 0.3, 0, 100, true, false, "mm");
  if (top.has("skin_per_bead")) {
    // Each bead's skin from its speed at every list build (engine/BeadSkins.hpp); skin_mm is
    // then not used.
    const Section k = top.sub("skin_per_bead");
    k.allow_only({"min_mm", "max_mm", "lookahead_ms", "wall_mm", "frame"});
    PerBeadSkinSettings& p = scene.per_bead_skin;
    p.enabled = true;
    p.min_m = 1e-3 * k.number("min_mm", 0, 100, true, false, "mm");
    p.max_m = 1e-3 * k.number("max_mm", 0, 100, true, false, "mm");
    if (p.max_m < p.min_m) k.fail("max_mm", "must be at least min_mm");
    p.lookahead_s = 1e-3 * k.number_or("lookahead_ms", 3, 0, 1e4, false, false, "ms");
    p.wall_m = 1e-3 * k.number_or("wall_mm", 0.225, 0, 100, true, false, "mm");
    p.drum_frame = k.choice("frame", {"drum", "lab"}, "drum") == "drum";
  }
  scene.max_overlap_ratio = 1e-2 * top.number_or("max_overlap_percent", 5, 0, 50, true, false, "%");
  if (top.has("reorder_every_rebuilds"))
    scene.reorder_every_rebuilds = static_cast<int>(top.integer("reorder_every_rebuilds", 0, 1000000));
  if (top.has("seed")) scene.seed = static_cast<std::uint64_t>(top.integer("seed", 0, std::numeric_limits<long long>::max()));
  if (top.has("threads")) scene.threads = static_cast<int>(top.integer("threads", 0, 1024));
  return scene;
}
}  // namespace

// yaml-cpp throws more than ParserException: a key that is itself a list or map, or an
// include entry that is not text, end in a conversion error. Those name the file too.
Scene parse_scene(const std::string& text, const std::string& file, const std::string& base_dir) {
  try {
    return parse_scene_text(text, file, base_dir);
  } catch (const YAML::Exception& e) {
    throw InputError(file, e.mark.line >= 0 ? e.mark.line + 1 : 0, "",
                     "unexpected YAML structure (a key or file name that is not a plain value?): " + e.msg);
  }
}

Scene read_scene(const std::string& path) {
  if (!exists(path)) throw InputError(path, 0, "", "scene file does not exist");
  if (std::error_code ec; fs::is_directory(path, ec)) throw InputError(path, 0, "", "cannot open the file: it is a folder, not a scene file");
  const std::string text = read_text(path);
  return parse_scene(text, path, fs::path(path).parent_path().string());
}

}  // namespace tumble

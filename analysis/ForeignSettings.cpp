#include "analysis/ForeignSettings.hpp"

#include "scenes/InputError.hpp"

#include <Eigen/Geometry>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <sstream>

namespace tumble::analysis {

namespace {

Eigen::Vector3d axis_vector(char a) {
  return Eigen::Vector3d(a == 'x', a == 'y', a == 'z');
}

// "+y" / "-z" / "y" -> unit vector; false on bad text.
bool parse_direction(const std::string& t, Eigen::Vector3d& out) {
  std::string s = t;
  double sign = 1;
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) { sign = s[0] == '-' ? -1 : 1; s = s.substr(1); }
  if (s != "x" && s != "y" && s != "z") return false;
  out = sign * axis_vector(s[0]);
  return true;
}

std::string default_up(char axis) { return axis == 'z' ? "+y" : "+z"; }

template <class T>
T get(const YAML::Node& n, const std::string& file, const std::string& key) {
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    throw InputError(file, n.Mark().line + 1, key, "cannot read this value");
  }
}

}  // namespace

ForeignFrame::ForeignFrame(const ForeignSettings& s) : centre(s.centre), unit_m(s.length_unit_m) {
  Eigen::Vector3d up;
  parse_direction(s.up.value_or(default_up(s.axis)), up);
  const Eigen::Vector3d front = s.front_sign * axis_vector(s.axis);
  rotation.row(0) = up.cross(front).transpose();
  rotation.row(1) = up.transpose();
  rotation.row(2) = front.transpose();
}

void validate(const ForeignSettings& s) {
  const std::string& f = s.source;
  if (!(s.drum_diameter_m > 0)) throw InputError(f, 0, "drum.diameter_m", "drum inner diameter must be > 0 m (--drum-diameter)");
  if (!(s.drum_depth_m > 0)) throw InputError(f, 0, "drum.depth_m", "drum inner depth must be > 0 m (--drum-depth)");
  if (s.axis != 'x' && s.axis != 'y' && s.axis != 'z') throw InputError(f, 0, "drum.axis", "axis must be x, y or z");
  if (s.front_sign != 1 && s.front_sign != -1) throw InputError(f, 0, "drum.front", "front must be + or -");
  Eigen::Vector3d up;
  if (!parse_direction(s.up.value_or(default_up(s.axis)), up)) throw InputError(f, 0, "drum.up", "up must be one of +x -x +y -y +z -z");
  if (std::abs(up.dot(axis_vector(s.axis))) > 0) throw InputError(f, 0, "drum.up", "up must be perpendicular to the drum axis");
  if (!(s.length_unit_m > 0)) throw InputError(f, 0, "length_unit_m", "must be > 0");
  if (s.timestep_s && !(*s.timestep_s > 0)) throw InputError(f, 0, "timestep_s", "must be > 0 s");
  if (s.edem.header_line < 1 || s.edem.header_line > 1000000)
    throw InputError(f, 0, "edem.header_line", "must be a line number in [1, 1e6]");
  std::set<std::string> types, names;
  for (const auto& c : s.classes) {
    if (!types.insert(c.type).second) throw InputError(f, 0, "classes", "type '" + c.type + "' given twice");
    if (c.name.empty() || !names.insert(c.name).second) throw InputError(f, 0, "classes", "class name '" + c.name + "' empty or given twice");
    if (!(c.diameter_m > 0)) throw InputError(f, 0, "classes", "class '" + c.name + "': diameter_m must be > 0");
  }
  if (s.index_class && !s.classes.empty() && !names.count(*s.index_class))
    throw InputError(f, 0, "index_class", "names no class: '" + *s.index_class + "'");
}

ForeignClass parse_class_spec(const std::string& text) {
  std::vector<std::string> part;
  std::stringstream ss(text);
  for (std::string p; std::getline(ss, p, ':');) part.push_back(p);
  ForeignClass c;
  if (part.size() < 3 || part.size() > 4)
    throw InputError("command line", 0, "--class", "expected TYPE:NAME:DIAMETER_M[:MATERIAL], got '" + text + "'");
  c.type = part[0];
  c.name = part[1];
  try {
    std::size_t used = 0;
    c.diameter_m = std::stod(part[2], &used);
    if (used != part[2].size()) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    throw InputError("command line", 0, "--class", "diameter is not a number in '" + text + "'");
  }
  if (part.size() == 4) c.material = part[3];
  return c;
}

namespace {
ForeignSettings load_settings_yaml(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError(path, 0, "", "cannot open drum settings file");
  } catch (const YAML::Exception& e) {
    throw InputError(path, e.mark.line + 1, "", e.msg);
  }
  ForeignSettings s;
  s.source = path;
  if (!root.IsMap()) throw InputError(path, 1, "", "expected a map of settings");
  static const std::set<std::string> top{"drum", "length_unit_m", "timestep_s", "classes", "index_class", "edem"};
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (!top.count(key)) throw InputError(path, kv.first.Mark().line + 1, key, "unknown key (allowed: drum, length_unit_m, timestep_s, classes, index_class, edem)");
  }
  if (const auto d = root["drum"]) {
    for (const auto& kv : d) {
      const std::string key = kv.first.as<std::string>();
      const std::string full = "drum." + key;
      const YAML::Node& v = kv.second;
      const int line = v.Mark().line + 1;
      if (key == "diameter_m") s.drum_diameter_m = get<double>(v, path, full);
      else if (key == "depth_m") s.drum_depth_m = get<double>(v, path, full);
      else if (key == "axis") {
        const auto a = get<std::string>(v, path, full);
        if (a.size() != 1 || (a != "x" && a != "y" && a != "z")) throw InputError(path, line, full, "axis must be x, y or z");
        s.axis = a[0];
      } else if (key == "front") {
        const auto a = get<std::string>(v, path, full);
        if (a != "+" && a != "-") throw InputError(path, line, full, "front must be + or -");
        s.front_sign = a == "-" ? -1 : 1;
      } else if (key == "up") {
        s.up = get<std::string>(v, path, full);
        Eigen::Vector3d u;
        if (!parse_direction(*s.up, u)) throw InputError(path, line, full, "up must be one of +x -x +y -y +z -z");
      } else if (key == "centre" || key == "center") {
        const auto c = get<std::vector<double>>(v, path, full);
        if (c.size() != 3) throw InputError(path, line, full, "expected [x, y, z]");
        s.centre = Eigen::Vector3d(c[0], c[1], c[2]);
      } else {
        throw InputError(path, kv.first.Mark().line + 1, full, "unknown key (allowed: diameter_m, depth_m, axis, front, up, centre)");
      }
    }
  }
  if (const auto v = root["length_unit_m"]) s.length_unit_m = get<double>(v, path, "length_unit_m");
  if (const auto v = root["timestep_s"]) s.timestep_s = get<double>(v, path, "timestep_s");
  if (const auto v = root["index_class"]) s.index_class = get<std::string>(v, path, "index_class");
  if (const auto cl = root["classes"]) {
    if (!cl.IsSequence()) throw InputError(path, cl.Mark().line + 1, "classes", "expected a list");
    for (const auto& c : cl) {
      const int line = c.Mark().line + 1;
      if (!c["type"] || !c["name"] || !c["diameter_m"])
        throw InputError(path, line, "classes", "each class needs type, name and diameter_m");
      ForeignClass k;
      k.type = get<std::string>(c["type"], path, "classes.type");
      k.name = get<std::string>(c["name"], path, "classes.name");
      k.diameter_m = get<double>(c["diameter_m"], path, "classes.diameter_m");
      if (c["material"]) k.material = get<std::string>(c["material"], path, "classes.material");
      s.classes.push_back(k);
    }
  }
  if (const auto e = root["edem"]) {
    if (const auto v = e["delimiter"]) {
      const auto d = get<std::string>(v, path, "edem.delimiter");
      if (d.size() != 1) throw InputError(path, v.Mark().line + 1, "edem.delimiter", "one character expected");
      s.edem.delimiter = d[0];
    }
    if (const auto v = e["header_line"]) s.edem.header_line = get<int>(v, path, "edem.header_line");
    if (const auto cols = e["columns"]) {
      for (const auto& kv : cols) {
        const std::string key = kv.first.as<std::string>();
        if (!s.edem.columns.count(key))
          throw InputError(path, kv.first.Mark().line + 1, "edem.columns." + key, "unknown quantity (allowed: time id type radius diameter x y z vx vy vz wx wy wz)");
        s.edem.columns[key] = kv.second.IsNull() ? "" : get<std::string>(kv.second, path, "edem.columns." + key);
      }
    }
  }
  return s;   // validated by the caller, after command-line overrides
}
}  // namespace

ForeignSettings load_foreign_settings(const std::string& path) {
  try {
    return load_settings_yaml(path);
  } catch (const YAML::Exception& e) {   // a key that is a list or map, a section of the wrong kind
    throw InputError(path, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "unexpected YAML structure: " + e.msg);
  }
}

}  // namespace tumble::analysis

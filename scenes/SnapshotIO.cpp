#include "scenes/SnapshotIO.hpp"

#include "scenes/InputError.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace tumble {

void Snapshot::resize(std::size_t n) {
  id.resize(n);
  cls.resize(n);
  radius.resize(n);
  position.resize(n);
  velocity.resize(n);
  spin.resize(n);
  first_wall_contact_s.resize(n, kNone);
}

std::string colour_to_hex(const std::array<std::uint8_t, 3>& c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c[0], c[1], c[2]);
  return buf;
}

bool parse_hex_colour(const std::string& text, std::array<std::uint8_t, 3>& out) {
  if (text.size() != 7 || text[0] != '#') return false;
  for (int k = 0; k < 3; ++k) {
    unsigned v = 0;
    for (int d = 0; d < 2; ++d) {
      const char ch = text[1 + 2 * k + d];
      v *= 16;
      if (ch >= '0' && ch <= '9') v += ch - '0';
      else if (ch >= 'a' && ch <= 'f') v += ch - 'a' + 10;
      else if (ch >= 'A' && ch <= 'F') v += ch - 'A' + 10;
      else return false;
    }
    out[k] = static_cast<std::uint8_t>(v);
  }
  return true;
}

void write_file_atomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw std::runtime_error("cannot write '" + tmp + "': " + std::strerror(errno));
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      throw std::runtime_error("cannot write '" + path + "': " + std::strerror(err));
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw std::runtime_error("cannot flush '" + path + "': " + std::strerror(err));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw std::runtime_error("cannot rename onto '" + path + "': " + std::strerror(err));
  }
}

namespace {

void put(std::string& out, const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  out += buf;
}

constexpr const char* kFormat = "tumble-snapshot/1";
constexpr const char* kColumns =
    "id,class,radius_m,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,wx_rad_s,wy_rad_s,wz_rad_s,"
    "first_wall_contact_s";

}  // namespace

void write_snapshot(const Snapshot& s, const std::string& path) {
  std::string out;
  out.reserve(64 * 1024 + s.size() * 200);
  out += std::string("format: ") + kFormat + "\n";
  out += "scene: " + s.scene_name + "\n";
  out += "version: " + s.tumble_version + "\n";
  out += "time_s: "; put(out, "%.17g", s.time_s); out += "\n";
  out += "rotation_time_s: "; put(out, "%.17g", s.rotation_time_s); out += "\n";
  out += "step: " + std::to_string(s.step) + "\n";
  out += "drum_inner_diameter_m: "; put(out, "%.17g", s.drum.inner_diameter_m); out += "\n";
  out += "drum_depth_m: "; put(out, "%.17g", s.drum.depth_m); out += "\n";
  out += "drum_baffles: " + std::to_string(s.drum.baffles) + "\n";
  out += "drum_baffle_height_m: "; put(out, "%.17g", s.drum.baffle_height_m); out += "\n";
  out += "drum_baffle_thickness_m: "; put(out, "%.17g", s.drum.baffle_thickness_m); out += "\n";
  out += "drum_angle_rad: "; put(out, "%.17g", s.drum.angle_rad); out += "\n";
  out += "drum_speed_rpm: "; put(out, "%.17g", s.drum.speed_rpm); out += "\n";
  out += "index_class: " + std::to_string(s.index_class) + "\n";
  for (std::size_t c = 0; c < s.classes.size(); ++c) {
    const auto& k = s.classes[c];
    out += "class: " + std::to_string(c) + " " + k.name + " ";
    put(out, "%.17g", k.diameter_m);
    out += " " + k.material + " " + colour_to_hex(k.colour) + "\n";
  }
  out += "beads: " + std::to_string(s.size()) + "\n";
  out += kColumns;
  out += "\n";
  char buf[512];
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto& p = s.position[i];
    const auto& v = s.velocity[i];
    const auto& w = s.spin[i];
    int n = std::snprintf(buf, sizeof buf,
                          "%lld,%d,%.9g,%.12g,%.12g,%.12g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,",
                          static_cast<long long>(s.id[i]), s.cls[i], s.radius[i], p.x(), p.y(),
                          p.z(), v.x(), v.y(), v.z(), w.x(), w.y(), w.z());
    out.append(buf, n);
    if (std::isnan(s.first_wall_contact_s[i])) out += "none\n";
    else { put(out, "%.9g", s.first_wall_contact_s[i]); out += "\n"; }
  }
  out += "contacts: " + std::to_string(s.contacts.size()) + "\n";
  out += "id_i,id_j\n";
  for (const auto& [a, b] : s.contacts) {
    out += std::to_string(a) + "," + std::to_string(b) + "\n";
  }
  write_file_atomic(path, out);
}

namespace {

struct LineReader {
  std::ifstream in;
  std::string file;
  int line = 0;
  std::string text;

  bool next() {
    if (!std::getline(in, text)) return false;
    ++line;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    return true;
  }
  [[noreturn]] void fail(const std::string& key, const std::string& msg) const {
    throw InputError(file, line, key, msg);
  }
  // Reads the next line, which must be "key: value"; returns value.
  std::string expect(const std::string& key) {
    if (!next()) fail(key, "file ends early (truncated snapshot?), expected '" + key + ":'");
    const std::string head = key + ": ";
    if (text.rfind(head, 0) != 0) {
      if (text == key + ":") return "";
      fail(key, "expected a line '" + key + ": ...', found '" + text.substr(0, 60) + "'");
    }
    return text.substr(head.size());
  }
  double number(const std::string& key) {
    const std::string v = expect(key);
    char* end = nullptr;
    errno = 0;
    const double d = std::strtod(v.c_str(), &end);
    if (v.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(d))
      fail(key, "expected a finite number, found '" + v + "'");
    return d;
  }
  long long integer(const std::string& key, long long lo, long long hi) {
    const std::string v = expect(key);
    char* end = nullptr;
    errno = 0;
    const long long n = std::strtoll(v.c_str(), &end, 10);
    if (v.empty() || *end != '\0' || errno == ERANGE)
      fail(key, "expected an integer, found '" + v + "'");
    if (n < lo || n > hi)
      fail(key, "value " + v + " outside the allowed range [" + std::to_string(lo) + ", " +
                    std::to_string(hi) + "]");
    return n;
  }
};

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep) { out.push_back(cur); cur.clear(); }
    else cur += c;
  }
  out.push_back(cur);
  return out;
}

double field_number(LineReader& r, const std::string& text, const char* column) {
  char* end = nullptr;
  const double d = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(d))
    r.fail(column, "expected a finite number, found '" + text + "'");
  return d;
}

}  // namespace

Snapshot read_snapshot(const std::string& path) {
  LineReader r;
  r.file = path;
  r.in.open(path);
  if (!r.in) throw InputError(path, 0, "", std::string("cannot open snapshot: ") + std::strerror(errno));
  Snapshot s;
  const std::string fmt = r.expect("format");
  if (fmt != kFormat) r.fail("format", "expected '" + std::string(kFormat) + "', found '" + fmt + "'");
  s.scene_name = r.expect("scene");
  s.tumble_version = r.expect("version");
  s.time_s = r.number("time_s");
  s.rotation_time_s = r.number("rotation_time_s");
  s.step = r.integer("step", 0, std::numeric_limits<long long>::max());
  s.drum.inner_diameter_m = r.number("drum_inner_diameter_m");
  s.drum.depth_m = r.number("drum_depth_m");
  if (s.drum.inner_diameter_m <= 0) r.fail("drum_inner_diameter_m", "must be > 0");
  if (s.drum.depth_m <= 0) r.fail("drum_depth_m", "must be > 0");
  s.drum.baffles = static_cast<int>(r.integer("drum_baffles", 0, 1000));
  s.drum.baffle_height_m = r.number("drum_baffle_height_m");
  s.drum.baffle_thickness_m = r.number("drum_baffle_thickness_m");
  s.drum.angle_rad = r.number("drum_angle_rad");
  s.drum.speed_rpm = r.number("drum_speed_rpm");
  const long long index_class = r.integer("index_class", 0, 1000);
  // class lines until "beads:"
  long long n = -1;
  while (true) {
    if (!r.next()) r.fail("beads", "file ends before the 'beads:' line (truncated snapshot?)");
    if (r.text.rfind("class: ", 0) == 0) {
      const auto f = split(r.text.substr(7), ' ');
      if (f.size() != 5) r.fail("class", "expected 'class: INDEX NAME DIAMETER_M MATERIAL #RRGGBB'");
      if (std::to_string(s.classes.size()) != f[0])
        r.fail("class", "classes must be numbered 0, 1, ... in order; found '" + f[0] + "'");
      SnapshotClass c;
      c.name = f[1];
      c.diameter_m = field_number(r, f[2], "class diameter");
      if (c.diameter_m <= 0) r.fail("class", "diameter must be > 0");
      c.material = f[3];
      if (!parse_hex_colour(f[4], c.colour)) r.fail("class", "colour must be #RRGGBB, found '" + f[4] + "'");
      s.classes.push_back(c);
      continue;
    }
    if (r.text.rfind("beads: ", 0) == 0) {
      char* end = nullptr;
      n = std::strtoll(r.text.c_str() + 7, &end, 10);
      if (*end != '\0' || n < 0 || n > 100000000) r.fail("beads", "expected a bead count in [0, 1e8]");
      break;
    }
    r.fail("", "expected 'class: ...' or 'beads: N', found '" + r.text.substr(0, 60) + "'");
  }
  if (s.classes.empty()) r.fail("class", "a snapshot needs at least one class line");
  if (index_class >= static_cast<long long>(s.classes.size()))
    throw InputError(path, 0, "index_class", "index_class names no class line");
  s.index_class = static_cast<int>(index_class);
  if (!r.next() || r.text != kColumns) r.fail("columns", std::string("expected the column line '") + kColumns + "'");
  // Grown as the lines come: a corrupt count must not allocate before the lines exist.
  for (long long i = 0; i < n; ++i) {
    if (!r.next()) r.fail("beads", "file ends after " + std::to_string(i) + " of " + std::to_string(n) + " beads (truncated snapshot)");
    s.resize(static_cast<std::size_t>(i) + 1);
    if (r.text.rfind("contacts: ", 0) == 0)
      r.fail("beads", "the contacts line comes after " + std::to_string(i) + " of " + std::to_string(n) +
                          " beads: the bead count is wrong or bead rows are missing");
    const auto f = split(r.text, ',');
    if (f.size() != 13) r.fail("beads", "expected 13 comma-separated fields, found " + std::to_string(f.size()));
    char* end = nullptr;
    s.id[i] = std::strtoll(f[0].c_str(), &end, 10);
    if (f[0].empty() || *end != '\0') r.fail("id", "expected an integer id, found '" + f[0] + "'");
    const long long c = std::strtoll(f[1].c_str(), &end, 10);
    if (f[1].empty() || *end != '\0' || c < 0 || c >= static_cast<long long>(s.classes.size()))
      r.fail("class", "class must be an integer in [0, " + std::to_string(s.classes.size() - 1) + "], found '" + f[1] + "'");
    s.cls[i] = static_cast<int>(c);
    s.radius[i] = field_number(r, f[2], "radius_m");
    if (s.radius[i] <= 0) r.fail("radius_m", "radius must be > 0");
    for (int k = 0; k < 3; ++k) {
      s.position[i][k] = field_number(r, f[3 + k], "position");
      s.velocity[i][k] = field_number(r, f[6 + k], "velocity");
      s.spin[i][k] = field_number(r, f[9 + k], "spin");
    }
    s.first_wall_contact_s[i] = f[12] == "none" ? Snapshot::kNone : field_number(r, f[12], "first_wall_contact_s");
  }
  const long long m = r.integer("contacts", 0, 1000000000);
  if (!r.next() || r.text != "id_i,id_j") r.fail("contacts", "expected the column line 'id_i,id_j'");
  for (long long k = 0; k < m; ++k) {
    if (!r.next()) r.fail("contacts", "file ends after " + std::to_string(k) + " of " + std::to_string(m) + " contacts (truncated snapshot)");
    s.contacts.emplace_back();
    const auto f = split(r.text, ',');
    char* e1 = nullptr;
    char* e2 = nullptr;
    if (f.size() != 2) r.fail("contacts", "expected 'id_i,id_j'");
    s.contacts[k].first = std::strtoll(f[0].c_str(), &e1, 10);
    s.contacts[k].second = std::strtoll(f[1].c_str(), &e2, 10);
    if (f[0].empty() || f[1].empty() || *e1 != '\0' || *e2 != '\0') r.fail("contacts", "expected two integer ids");
  }
  return s;
}

void write_snapshot_vtk(const Snapshot& s, const std::string& path) {
  std::string out;
  out.reserve(s.size() * 160 + 1024);
  out += "# vtk DataFile Version 3.0\n";
  out += "tumble snapshot " + s.scene_name + " t=" + std::to_string(s.time_s) + "\n";
  out += "ASCII\nDATASET POLYDATA\n";
  const std::size_t n = s.size();
  out += "POINTS " + std::to_string(n) + " double\n";
  char buf[256];
  for (std::size_t i = 0; i < n; ++i) {
    int k = std::snprintf(buf, sizeof buf, "%.9g %.9g %.9g\n", s.position[i].x(), s.position[i].y(), s.position[i].z());
    out.append(buf, k);
  }
  out += "VERTICES " + std::to_string(n) + " " + std::to_string(2 * n) + "\n";
  for (std::size_t i = 0; i < n; ++i) out += "1 " + std::to_string(i) + "\n";
  out += "POINT_DATA " + std::to_string(n) + "\n";
  out += "SCALARS id int 1\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < n; ++i) out += std::to_string(s.id[i]) + "\n";
  out += "SCALARS class int 1\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < n; ++i) out += std::to_string(s.cls[i]) + "\n";
  out += "SCALARS radius double 1\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < n; ++i) { put(out, "%.9g", s.radius[i]); out += "\n"; }
  out += "VECTORS velocity double\n";
  for (std::size_t i = 0; i < n; ++i) {
    int k = std::snprintf(buf, sizeof buf, "%.9g %.9g %.9g\n", s.velocity[i].x(), s.velocity[i].y(), s.velocity[i].z());
    out.append(buf, k);
  }
  out += "VECTORS spin double\n";
  for (std::size_t i = 0; i < n; ++i) {
    int k = std::snprintf(buf, sizeof buf, "%.9g %.9g %.9g\n", s.spin[i].x(), s.spin[i].y(), s.spin[i].z());
    out.append(buf, k);
  }
  write_file_atomic(path, out);
}

}  // namespace tumble

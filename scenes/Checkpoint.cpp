#include "scenes/Checkpoint.hpp"

#include "scenes/InputError.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <type_traits>

namespace tumble {

namespace fs = std::filesystem;

namespace {

constexpr char kMagic[8] = {'T', 'U', 'M', 'B', 'L', 'E', 'C', 'K'};

// Appends plain values and arrays of them to a byte string.
struct Writer {
  std::string out;
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void put_string(const std::string& s) {
    put<std::uint64_t>(s.size());
    out += s;
  }
  void put_vec3(const Eigen::Vector3d& v) { put(v.x()); put(v.y()); put(v.z()); }
  void put_history(const ContactHistory& h) { put_vec3(h.tangential_spring); put_vec3(h.rolling_spring); }
  template <class T>
  void put_array(const std::vector<T>& a) {
    put<std::uint64_t>(a.size());
    for (const auto& v : a) put(v);
  }
  void put_vec3_array(const std::vector<Eigen::Vector3d>& a) {
    put<std::uint64_t>(a.size());
    for (const auto& v : a) put_vec3(v);
  }
};

// Reads them back, bounds-checked: a malformed payload throws, never reads past the end.
struct Reader {
  const std::string& in;
  std::size_t at;
  std::size_t end;
  const std::string& file;

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(file, 0, "", "corrupt checkpoint: " + what + " (at byte " + std::to_string(at) + ")");
  }
  template <class T>
  T get(const char* what) {
    static_assert(std::is_trivially_copyable_v<T>);
    if (end - at < sizeof(T)) fail(std::string("payload ends inside ") + what);
    T v;
    std::memcpy(&v, in.data() + at, sizeof v);
    at += sizeof v;
    return v;
  }
  std::uint64_t count(std::size_t element_bytes, const char* what) {
    const auto n = get<std::uint64_t>(what);
    if (element_bytes && n > (end - at) / element_bytes) fail(std::string("length of ") + what + " exceeds the payload");
    return n;
  }
  std::string get_string(const char* what) {
    const auto n = count(1, what);
    std::string s = in.substr(at, n);
    at += n;
    return s;
  }
  Eigen::Vector3d get_vec3(const char* what) {
    const double x = get<double>(what), y = get<double>(what), z = get<double>(what);
    return {x, y, z};
  }
  ContactHistory get_history(const char* what) {
    ContactHistory h;
    h.tangential_spring = get_vec3(what);
    h.rolling_spring = get_vec3(what);
    return h;
  }
  template <class T>
  std::vector<T> get_array(const char* what) {
    std::vector<T> a(count(sizeof(T), what));
    for (auto& v : a) v = get<T>(what);
    return a;
  }
  std::vector<Eigen::Vector3d> get_vec3_array(const char* what) {
    std::vector<Eigen::Vector3d> a(count(3 * sizeof(double), what));
    for (auto& v : a) v = get_vec3(what);
    return a;
  }
};

void put_payload(Writer& w, const Checkpoint& c) {
  w.put_string(c.tumble_version);
  w.put(c.scene_hash);
  w.put_string(c.scene_file);
  const WorldState& s = c.world;
  w.put(s.time_s);
  w.put(s.step);
  w.put(s.time_step_s);
  w.put(s.motion.speed_rpm);
  w.put(s.motion.start_time_s);
  w.put(s.motion.ramp_time_s);
  const BeadState& b = s.beads;
  w.put_vec3_array(b.x);
  w.put_vec3_array(b.v);
  w.put_vec3_array(b.w);
  w.put_vec3_array(b.force);
  w.put_vec3_array(b.torque);
  w.put_array(b.radius);
  w.put_array(b.mass);
  w.put_array(b.inv_mass);
  w.put_array(b.inv_inertia);
  w.put_array(b.material);
  w.put_array(b.id);
  w.put_array(b.cls);
  w.put_array(b.first_wall_contact_s);
  w.put<std::uint64_t>(s.pairs.size());
  for (std::size_t k = 0; k < s.pairs.size(); ++k) {
    w.put<std::int32_t>(s.pairs[k].first);
    w.put<std::int32_t>(s.pairs[k].second);
    w.put_history(s.pair_history[k]);
  }
  w.put<std::uint64_t>(s.walls.size());
  for (std::size_t k = 0; k < s.walls.size(); ++k) {
    w.put<std::int32_t>(s.walls[k].first);
    w.put<std::int32_t>(s.walls[k].second);
    for (const WallContactSlot& slot : s.wall_slots[k]) {
      w.put_vec3(slot.normal);
      w.put_history(slot.history);
      w.put<std::uint8_t>(slot.active ? 1 : 0);
    }
  }
  w.put_array(s.lost_ids);
  w.put(s.last_max_overlap);
  w.put(s.rebuilds);
  w.put_vec3_array(s.x_at_build);
  w.put(s.angle_at_build);
  w.put<std::uint8_t>(c.rotation_started ? 1 : 0);
  w.put(c.rotation_start_s);
  const RunCounters& r = c.run;
  w.put(r.snapshot_index);
  w.put(r.snapshots_written);
  w.put(r.next_timeseries_s);
  w.put(r.next_snapshot_s);
  w.put(r.next_checkpoint_s);
  w.put(r.timeseries_bytes);
}

Checkpoint get_payload(Reader& r) {
  Checkpoint c;
  c.tumble_version = r.get_string("the Tumble version");
  c.scene_hash = r.get<std::uint64_t>("the scene hash");
  c.scene_file = r.get_string("the scene file");
  WorldState& s = c.world;
  s.time_s = r.get<double>("the time");
  s.step = r.get<std::int64_t>("the step");
  s.time_step_s = r.get<double>("the time step");
  if (!(s.time_step_s > 0) || !std::isfinite(s.time_step_s)) r.fail("time step " + std::to_string(s.time_step_s) + " s (must be > 0)");
  s.motion.speed_rpm = r.get<double>("the drum motion");
  s.motion.start_time_s = r.get<double>("the drum motion");
  s.motion.ramp_time_s = r.get<double>("the drum motion");
  BeadState& b = s.beads;
  b.x = r.get_vec3_array("bead positions");
  b.v = r.get_vec3_array("bead velocities");
  b.w = r.get_vec3_array("bead spins");
  b.force = r.get_vec3_array("bead forces");
  b.torque = r.get_vec3_array("bead torques");
  b.radius = r.get_array<double>("bead radii");
  b.mass = r.get_array<double>("bead masses");
  b.inv_mass = r.get_array<double>("bead inverse masses");
  b.inv_inertia = r.get_array<double>("bead inverse inertias");
  b.material = r.get_array<int>("bead materials");
  b.id = r.get_array<std::int64_t>("bead ids");
  b.cls = r.get_array<int>("bead classes");
  b.first_wall_contact_s = r.get_array<double>("bead first wall contacts");
  const std::size_t n = b.x.size();
  for (std::size_t m : {b.v.size(), b.w.size(), b.force.size(), b.torque.size(), b.radius.size(), b.mass.size(),
                        b.inv_mass.size(), b.inv_inertia.size(), b.material.size(), b.id.size(), b.cls.size(),
                        b.first_wall_contact_s.size()})
    if (m != n) r.fail("bead arrays of unequal length (" + std::to_string(n) + " positions, " + std::to_string(m) + " of another)");
  const auto np = r.count(8 + 6 * sizeof(double), "contact pairs");
  for (std::uint64_t k = 0; k < np; ++k) {
    const int i = r.get<std::int32_t>("a contact pair"), j = r.get<std::int32_t>("a contact pair");
    if (i < 0 || j <= i || static_cast<std::size_t>(j) >= n) r.fail("contact pair (" + std::to_string(i) + ", " + std::to_string(j) + ") of " + std::to_string(n) + " beads");
    s.pairs.emplace_back(i, j);
    s.pair_history.push_back(r.get_history("a contact history"));
  }
  const auto nw = r.count(8 + WallCandidateList::kSlots * (9 * sizeof(double) + 1), "wall contacts");
  for (std::uint64_t k = 0; k < nw; ++k) {
    const int i = r.get<std::int32_t>("a wall contact"), body = r.get<std::int32_t>("a wall contact");
    if (i < 0 || static_cast<std::size_t>(i) >= n || body < 0) r.fail("wall contact of bead " + std::to_string(i) + " with body " + std::to_string(body));
    s.walls.emplace_back(i, body);
    auto& slots = s.wall_slots.emplace_back();
    for (WallContactSlot& slot : slots) {
      slot.normal = r.get_vec3("a wall contact normal");
      slot.history = r.get_history("a wall contact history");
      const auto a = r.get<std::uint8_t>("a wall contact flag");
      if (a > 1) r.fail("wall contact flag " + std::to_string(a));
      slot.active = a == 1;
    }
  }
  s.lost_ids = r.get_array<std::int64_t>("lost bead ids");
  s.last_max_overlap = r.get<double>("the last overlap");
  s.rebuilds = r.get<std::int64_t>("the rebuild count");
  s.x_at_build = r.get_vec3_array("positions at the last list build");
  if (!s.x_at_build.empty() && s.x_at_build.size() != n) r.fail("positions at the last list build: count differs from the beads");
  s.angle_at_build = r.get<double>("the drum angle at the last list build");
  const auto rot = r.get<std::uint8_t>("the rotation state");
  if (rot > 1) r.fail("rotation flag " + std::to_string(rot));
  c.rotation_started = rot == 1;
  c.rotation_start_s = r.get<double>("the rotation start");
  RunCounters& rc = c.run;
  rc.snapshot_index = r.get<std::int32_t>("the snapshot index");
  rc.snapshots_written = r.get<std::int32_t>("the snapshot count");
  rc.next_timeseries_s = r.get<double>("the next time-series time");
  rc.next_snapshot_s = r.get<double>("the next snapshot time");
  rc.next_checkpoint_s = r.get<double>("the next checkpoint time");
  rc.timeseries_bytes = r.get<std::uint64_t>("the time-series length");
  if (rc.snapshot_index < 0 || rc.snapshots_written < 0) r.fail("negative snapshot counter");
  if (r.at != r.end) r.fail(std::to_string(r.end - r.at) + " unread bytes at the end of the payload");
  return c;
}

}  // namespace

std::uint64_t fnv1a64(const void* data, std::size_t bytes, std::uint64_t h) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
  return h;
}

std::uint64_t scene_hash(const Scene& scene) {
  std::uint64_t h = fnv1a64(nullptr, 0);
  std::istringstream in(scene.resolved_text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("# ---- included from ", 0) == 0) continue;
    line += '\n';
    h = fnv1a64(line.data(), line.size(), h);
  }
  return h;
}

std::string encode_checkpoint(const Checkpoint& c) {
  Writer payload;
  put_payload(payload, c);
  Writer w;
  w.out.append(kMagic, sizeof kMagic);
  w.put<std::uint32_t>(kCheckpointFormat);
  w.put<std::uint64_t>(payload.out.size());
  w.out += payload.out;
  w.put<std::uint64_t>(fnv1a64(payload.out.data(), payload.out.size()));
  return w.out;
}

Checkpoint decode_checkpoint(const std::string& bytes, const std::string& file) {
  const std::size_t header = sizeof kMagic + 4 + 8;
  if (bytes.size() < sizeof kMagic || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throw InputError(file, 0, "", "not a Tumble checkpoint (no 'TUMBLECK' magic at the start)");
  if (bytes.size() < header + 8)
    throw InputError(file, 0, "", "truncated checkpoint: " + std::to_string(bytes.size()) + " bytes, shorter than its header");
  std::uint32_t format;
  std::uint64_t size;
  std::memcpy(&format, bytes.data() + sizeof kMagic, 4);
  std::memcpy(&size, bytes.data() + sizeof kMagic + 4, 8);
  if (format != kCheckpointFormat)
    throw InputError(file, 0, "", "checkpoint format " + std::to_string(format) + ", this Tumble (" TUMBLE_VERSION ") reads format " +
                                      std::to_string(kCheckpointFormat));
  if (size > bytes.size() - header - 8)
    throw InputError(file, 0, "", "truncated checkpoint: the payload should be " + std::to_string(size) + " bytes, the file has " +
                                      std::to_string(bytes.size() - header - 8));
  if (size < bytes.size() - header - 8)
    throw InputError(file, 0, "", "corrupt checkpoint: " + std::to_string(bytes.size() - header - 8 - size) + " bytes after the end");
  std::uint64_t sum;
  std::memcpy(&sum, bytes.data() + header + size, 8);
  if (sum != fnv1a64(bytes.data() + header, size))
    throw InputError(file, 0, "", "corrupt checkpoint: the checksum does not match its content");
  Reader r{bytes, header, header + size, file};
  return get_payload(r);
}

void write_checkpoint(const Checkpoint& c, const std::string& dir) {
  const std::string bytes = encode_checkpoint(c);
  const std::string path = (fs::path(dir) / "checkpoint.bin").string();
  const std::string prev = (fs::path(dir) / "checkpoint.prev.bin").string();
  const std::string tmp = path + ".tmp";
  const auto failed = [&](const std::string& what, const std::string& p) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw std::runtime_error("cannot " + what + " '" + p + "': " + std::strerror(err) +
                             " (the previous checkpoint, if any, is kept)");
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) failed("write the checkpoint", tmp);
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      errno = err;
      failed("write the checkpoint", tmp);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    errno = err;
    failed("flush the checkpoint", tmp);
  }
  if (::close(fd) != 0) failed("flush the checkpoint", tmp);
  std::error_code ec;
  if (fs::exists(path, ec) && std::rename(path.c_str(), prev.c_str()) != 0) failed("keep the previous checkpoint as", prev);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) failed("rename the checkpoint onto", path);
  const int dfd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (dfd >= 0) {  // make the renames durable
    ::fsync(dfd);
    ::close(dfd);
  }
}

Checkpoint read_checkpoint(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw InputError(path, 0, "", "checkpoint file does not exist");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", std::string("cannot read the checkpoint: ") + std::strerror(errno));
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw InputError(path, 0, "", "cannot read the checkpoint");
  return decode_checkpoint(s.str(), path);
}

std::string checkpoint_to_resume(const std::string& dir) {
  std::error_code ec;
  const fs::path d(dir);
  if (!fs::is_directory(d, ec)) throw InputError(dir, 0, "", "no such run folder to resume");
  if (fs::exists(d / "checkpoint.bin", ec)) return (d / "checkpoint.bin").string();
  if (fs::exists(d / "checkpoint.prev.bin", ec)) return (d / "checkpoint.prev.bin").string();
  throw InputError((d / "checkpoint.bin").string(), 0, "",
                   "no checkpoint to resume from (the run wrote none yet: see output.checkpoint_interval_s)");
}

void require_resumable(const Checkpoint& c, const Scene& scene, const std::string& path) {
  if (c.tumble_version != TUMBLE_VERSION)
    throw InputError(path, 0, "", "checkpoint written by Tumble " + c.tumble_version + ", this is Tumble " TUMBLE_VERSION
                                  ": a run resumes only with the version that wrote it (rerun it, or use that version)");
  if (c.scene_hash != scene_hash(scene)) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%016llx, the scene has %016llx", static_cast<unsigned long long>(c.scene_hash),
                  static_cast<unsigned long long>(scene_hash(scene)));
    throw InputError(path, 0, "", "checkpoint written for another scene than " + scene.file + " (scene hash " + buf +
                                      "): the scene file was changed or is not the run's");
  }
}

}  // namespace tumble

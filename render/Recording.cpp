#include "render/Recording.hpp"

#include "render/Camera.hpp"
#include "render/ImageIO.hpp"
#include "render/LayerImage.hpp"
#include "render/PhotoImage.hpp"
#include "scenes/InputError.hpp"
#include "scenes/SnapshotIO.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace tumble::render {
namespace {

std::string num(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

std::string quoted(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o + "\"";
}

}  // namespace

double estimate_fill_ratio(const Snapshot& s) {
  double v = 0;
  for (double r : s.radius) v += 4.0 / 3.0 * M_PI * r * r * r;
  const double drum = M_PI * 0.25 * s.drum.inner_diameter_m * s.drum.inner_diameter_m * s.drum.depth_m;
  return drum > 0 ? v / (0.62 * drum) : 0;
}

RecordingInfo recording_info_from_run(const std::string& run_dir) {
  RecordingInfo info;
  std::ifstream in(std::filesystem::path(run_dir) / "scene.resolved.yaml");
  std::string line;
  bool have_fill = false, have_state = false;
  while (in && std::getline(in, line)) {
    // Keys of the scene, or of the "derived by tumble" comment block ("# key: value").
    auto first = line.find_first_not_of(' ');
    if (first == std::string::npos) continue;
    if (line.compare(first, 2, "# ") == 0) first += 2;
    auto take = [&](const std::string& key) -> std::string {
      if (line.compare(first, key.size() + 1, key + ":") != 0) return {};
      std::string v = line.substr(first + key.size() + 1);
      if (const auto h = v.find('#'); h != std::string::npos) v.resize(h);
      const auto a = v.find_first_not_of(" \t\"'"), b = v.find_last_not_of(" \t\"'\r");
      return a == std::string::npos ? std::string() : v.substr(a, b - a + 1);
    };
    if (!have_fill) if (auto v = take("fill_ratio"); !v.empty()) { info.fill_ratio = std::atof(v.c_str()); have_fill = true; }
    if (!have_state) if (auto v = take("initial_state"); v == "side_by_side" || v == "mixed") { info.initial_state = v; have_state = true; }
  }
  return info;
}

int write_recording(const std::vector<SnapshotEntry>& snapshots, const std::string& out_dir,
                    const PhotoSettings& photo, const RecordingInfo& info, Renderer* renderer) {
  namespace fs = std::filesystem;
  validate(photo);
  if (photo.jpeg_quality > 0 && !jpeg_available())
    throw InputError("", 0, "jpeg_quality", "this build has no JPEG library; use PNG frames (jpeg_quality 0)");
  fs::create_directories(fs::path(out_dir) / "frames");
  std::string frames;
  Snapshot first;
  int count = 0;
  for (const SnapshotEntry& e : snapshots) {
    if (e.rotation_time_s < 0) continue;   // recordings count time from the start of rotation
    const Snapshot s = read_snapshot(e.path);
    if (count == 0) first = s;
    char stem[64];
    std::snprintf(stem, sizeof stem, "frames/frame_%06d", count);
    PhotoSettings p = photo;
    p.seed = photo.seed + static_cast<std::uint64_t>(count);   // independent noise per frame
    const Image img = render_photo(s, p, renderer);
    const std::string image = std::string(stem) + (p.jpeg_quality > 0 ? ".jpg" : ".png");
    const std::string target = (fs::path(out_dir) / image).string();
    if (p.jpeg_quality > 0) write_jpeg(img, target, p.jpeg_quality);
    else write_png(img, target, {{"time_s", num(s.time_s)}, {"rotation_time_s", num(s.rotation_time_s)},
                                 {"scene", s.scene_name}, {"layer", "photo"}, {"Software", "Tumble " TUMBLE_VERSION}});
    std::string csv = "x_mm,y_mm,class\n";
    for (std::size_t i : select_layer(s, Layer::Front))
      csv += num(1e3 * s.position[i].x()) + "," + num(1e3 * s.position[i].y()) + "," + s.classes.at(s.cls[i]).name + "\n";
    write_file_atomic((fs::path(out_dir) / (std::string(stem) + ".csv")).string(), csv);
    frames += "  - time_s: " + num(s.rotation_time_s) + "\n    image: " + image + "\n    points: " + stem + ".csv\n";
    ++count;
  }
  if (count == 0) throw InputError(out_dir, 0, "", "no snapshot has rotation_time_s >= 0: nothing to record");

  const ImageGeometry geo = image_geometry(first, photo.px_per_mm, photo.margin_mm);
  const auto& d = first.drum;
  std::string y = "format: tumble-recording/1\n";
  y += "description: " + quoted(info.description.empty() ? first.scene_name + ", synthetic recording rendered by Tumble " TUMBLE_VERSION
                                                         : info.description) + "\n";
  y += "drum:\n";
  y += "  inner_diameter_mm: " + num(1e3 * d.inner_diameter_m) + "\n";
  y += "  depth_mm: " + num(1e3 * d.depth_m) + "\n";
  y += "  baffles: " + std::to_string(d.baffles) + "\n";
  y += "  baffle_height_mm: " + num(1e3 * d.baffle_height_m) + "\n";
  y += "  speed_rpm: " + num(std::abs(d.speed_rpm)) + "\n";
  y += std::string("  rotation: ") + (d.speed_rpm >= 0 ? "counterclockwise" : "clockwise") + "\n";
  y += "initial_state: " + info.initial_state + "\n";
  y += "fill_ratio: " + num(info.fill_ratio > 0 ? info.fill_ratio : estimate_fill_ratio(first)) + "\n";
  y += "camera:\n";
  y += "  pixels_per_mm: " + num(geo.px_per_mm) + "\n";
  y += "  axis_px: [" + num(geo.axis_px.x()) + ", " + num(geo.axis_px.y()) + "]\n";
  y += "  distance_mm: " + num(photo.lens_distance_mm) + "\n";
  y += "classes:\n";
  for (const auto& c : first.classes)
    y += "  - name: " + c.name + "\n    diameter_mm: " + num(1e3 * c.diameter_m) + "\n    colour: \"" + colour_to_hex(c.colour) + "\"\n";
  y += "index_class: " + first.classes.at(first.index_class).name + "\n";
  y += "frames:\n" + frames;
  write_file_atomic((fs::path(out_dir) / "recording.yaml").string(), y);
  return count;
}

}  // namespace tumble::render

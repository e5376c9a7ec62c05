// tumble render: layer images, triptychs, frame folders and synthetic recordings of a run.
// A thin layer over render/ (LayerImage.hpp, PhotoImage.hpp, Recording.hpp).
#include "app/Command.hpp"
#include "render/ImageIO.hpp"
#include "render/LayerImage.hpp"
#include "render/PhotoImage.hpp"
#include "render/Provenance.hpp"
#include "render/Recording.hpp"
#include "render/RunSnapshots.hpp"
#include "scenes/InputError.hpp"
#include "scenes/SnapshotIO.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

namespace tumble::cli {
namespace {

struct RenderOptions {
  std::string input;
  double time_s = NAN;
  std::string layer = "all";
  double px_per_mm = 5.0;
  std::string style = "figure";
  std::uint64_t seed = 1;
  double lens_mm = 1000;
  int jpeg_quality = 0;
  std::string out, frames_dir, recording_dir;
};

render::Image render_one(const Snapshot& s, const RenderOptions& o) {
  if (o.style == "photo") {
    render::PhotoSettings p;
    p.px_per_mm = o.px_per_mm;
    p.seed = o.seed;
    p.lens_distance_mm = o.lens_mm;
    return render::render_photo(s, p);
  }
  render::RenderSettings r;
  r.px_per_mm = o.px_per_mm;
  if (o.layer == "all") return render::render_triptych(s, r);
  parse_layer(o.layer, r.layer);
  return render::render_layer(s, r);
}

void save(const render::Image& img, const Snapshot& s, const RenderOptions& o, const std::string& path) {
  const std::string layer = o.style == "photo" ? "photo" : o.layer;
  if (o.jpeg_quality > 0) render::write_jpeg(img, path, o.jpeg_quality);
  else render::write_png(img, path, render::image_text(s, layer, o.style));
}

int run_render(const RenderOptions& o) {
  namespace fs = std::filesystem;
  Layer dummy;
  if (o.layer != "all" && !parse_layer(o.layer, dummy))
    throw InputError("", 0, "--layer", "expected front, centre, rear, whole or all (got '" + o.layer + "')");
  if (o.style != "figure" && o.style != "photo")
    throw InputError("", 0, "--style", "expected figure or photo (got '" + o.style + "')");
  if (!(o.px_per_mm > 0) || o.px_per_mm > 100)
    throw InputError("", 0, "--px-per-mm", "expected a value in (0, 100] px/mm");
  if (o.jpeg_quality > 0 && !render::jpeg_available())
    throw InputError("", 0, "--jpeg", "this build has no JPEG library; write PNG");
  const int modes = !o.out.empty() + !o.frames_dir.empty() + !o.recording_dir.empty();
  if (modes != 1) throw InputError("", 0, "--out", "give exactly one of --out FILE, --frames DIR, --recording DIR");
  std::error_code ec;
  const bool is_file = fs::is_regular_file(o.input, ec);
  if (!is_file && !fs::is_directory(o.input, ec)) throw InputError(o.input, 0, "", "no such run directory or snapshot file");

  if (!o.recording_dir.empty()) {
    if (is_file) throw InputError(o.input, 0, "--recording", "needs a run directory, not a snapshot file");
    render::PhotoSettings p;
    p.px_per_mm = o.px_per_mm;
    p.seed = o.seed;
    p.lens_distance_mm = o.lens_mm;
    p.jpeg_quality = o.jpeg_quality;
    const int n = render::write_recording(render::list_run_snapshots(o.input), o.recording_dir, p,
                                          render::recording_info_from_run(o.input));
    std::printf("wrote %s/recording.yaml with %d frames\n", o.recording_dir.c_str(), n);
    return 0;
  }
  if (!o.frames_dir.empty()) {
    const auto list = is_file ? std::vector<render::SnapshotEntry>{render::read_snapshot_header(o.input)}
                              : render::list_run_snapshots(o.input);
    fs::create_directories(o.frames_dir);
    int k = 0;
    for (const auto& e : list) {
      const Snapshot s = read_snapshot(e.path);
      char name[64];
      std::snprintf(name, sizeof name, "frame_%06d.%s", k++, o.jpeg_quality > 0 ? "jpg" : "png");
      save(render_one(s, o), s, o, (fs::path(o.frames_dir) / name).string());
      std::fprintf(stderr, "\rrender: %d / %zu frames", k, list.size());
    }
    std::fprintf(stderr, "\n");
    std::printf("wrote %d frames to %s\n", k, o.frames_dir.c_str());
    return 0;
  }
  const std::string path = is_file ? o.input : render::nearest_snapshot(render::list_run_snapshots(o.input), o.time_s).path;
  const Snapshot s = read_snapshot(path);
  save(render_one(s, o), s, o, o.out);
  std::printf("wrote %s (%s, t = %g s, from %s)\n", o.out.c_str(), o.style == "photo" ? "photo" : o.layer.c_str(),
              s.time_s, path.c_str());
  return 0;
}

const RegisterCommand kRegister([](CLI::App& app, int& exit_status) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand("render", "Draw layer images (the paper's Figs. 3, 6, 8) or synthetic photographs of a run");
  cmd->add_option("input", o->input, "RUN_DIR (snapshots/snap_*.txt) or a snapshot file")->required();
  cmd->add_option("--time", o->time_s, "time since the run started, s: the snapshot nearest to it (default: the last)");
  cmd->add_option("--layer", o->layer, "front, centre, rear, whole, or all (the triptych)")->capture_default_str();
  cmd->add_option("--px-per-mm", o->px_per_mm, "image scale at the front panel, px/mm")->capture_default_str();
  cmd->add_option("--style", o->style, "figure (orthographic, flat layer) or photo (camera model)")->capture_default_str();
  cmd->add_option("--seed", o->seed, "photo style: sensor-noise seed")->capture_default_str();
  cmd->add_option("--lens-mm", o->lens_mm, "photo style: lens to front panel distance, mm")->capture_default_str();
  cmd->add_option("--jpeg", o->jpeg_quality, "write JPEG of this quality (1-100) instead of PNG");
  cmd->add_option("--out", o->out, "output image FILE.png");
  cmd->add_option("--frames", o->frames_dir, "render every snapshot of the run into this folder");
  cmd->add_option("--recording", o->recording_dir, "render the run as a synthetic recording (recording.yaml, photo style)");
  cmd->callback([o, &exit_status] {
    try {
      exit_status = run_render(*o);
    } catch (const InputError& e) {
      std::fprintf(stderr, "tumble render: error: %s\n", e.what());
      exit_status = 2;
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "tumble render: error: %s\n", e.what());
      exit_status = 2;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "tumble render: error: %s\n", e.what());
      exit_status = 1;
    }
  });
});

}  // namespace
}  // namespace tumble::cli

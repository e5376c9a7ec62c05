// tumble run SCENE --out DIR [--threads N] [--until SECONDS]
#include "app/Command.hpp"
#include "scenes/RunFolder.hpp"
#include "scenes/SceneReader.hpp"

#include <unistd.h>

#include <cstdio>
#include <memory>

namespace {

std::string clock_text(double s) {
  char buf[32];
  const long t = static_cast<long>(s + 0.5);
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  return buf;
}

struct RunArgs {
  std::string scene;
  std::string out;
  int threads = -1;
  double until = -1;
};

const tumble::cli::RegisterCommand reg([](CLI::App& app, int& status) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "Run a scene file: settle, rotate, write snapshots and a time series");
  cmd->add_option("scene", args->scene, "scene file (YAML, docs/scene-format.md)")->required();
  cmd->add_option("--out", args->out, "output folder (created)")->required();
  cmd->add_option("--threads", args->threads, "OpenMP threads (default: the scene's, else all cores)")->check(CLI::Range(1, 1024));
  cmd->add_option("--until", args->until, "stop at this simulated time, s since the start")->check(CLI::PositiveNumber);
  cmd->callback([args, &status]() {
    const tumble::Scene scene = tumble::read_scene(args->scene);
    tumble::RunOptions opt;
    opt.out_dir = args->out;
    opt.threads = args->threads;
    opt.until_s = args->until;
    const bool tty = ::isatty(STDERR_FILENO);
    opt.log = [tty](const std::string& line) { std::fprintf(stderr, "%s%s\n", tty ? "\r\033[K" : "", line.c_str()); };
    auto reports = std::make_shared<long>(0);
    opt.progress = [tty, reports](const tumble::RunProgress& p) {
      char buf[256];
      if (p.settling)
        std::snprintf(buf, sizeof buf, "settling  t = %.3f s  %.0f steps/s  %zu beads", p.time_s, p.steps_per_second, p.beads);
      else
        std::snprintf(buf, sizeof buf, "t = %.3f s  rotation %.3f s  %.3f rev  %.0f steps/s  %.2f M bead-steps/s  ETA %s",
                      p.time_s, p.rotation_time_s, p.revolutions, p.steps_per_second,
                      p.steps_per_second * p.beads / 1e6, clock_text(p.eta_s).c_str());
      if (tty) {
        std::fprintf(stderr, "\r\033[K%s", buf);
      } else if ((*reports)++ % 10 == 0) {  // plain lines, about every 10 s
        std::fprintf(stderr, "%s\n", buf);
      }
    };
    const tumble::RunOutcome r = tumble::run_scene(scene, opt);
    if (tty) std::fprintf(stderr, "\n");
    status = r.ok ? 0 : 1;
  });
});

}  // namespace

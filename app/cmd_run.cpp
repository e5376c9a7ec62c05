// tumble run SCENE --out DIR [--threads N] [--until SECONDS]
// tumble run --resume DIR [SCENE] [--threads N] [--until SECONDS]
// SIGINT and SIGTERM write a checkpoint at the end of the current step and exit with 128 + signal.
#include "app/Command.hpp"
#include "scenes/RunFolder.hpp"
#include "scenes/SceneReader.hpp"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <memory>

namespace {

std::atomic<int> g_stop{0};  // the signal that asked the run to stop
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void on_stop_signal(int sig) { g_stop.store(sig); }

// SA_RESETHAND: a second signal while the checkpoint is written kills at once (the checkpoint
// is written to a temporary file and renamed, so nothing is torn).
void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

std::string clock_text(double s) {
  char buf[32];
  const long t = static_cast<long>(s + 0.5);
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  return buf;
}

struct RunArgs {
  std::string scene;
  std::string out;
  std::string resume;
  int threads = -1;
  double until = -1;
};

const tumble::cli::RegisterCommand reg([](CLI::App& app, int& status) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "Run a scene file: settle, rotate, write snapshots, a time series and checkpoints");
  cmd->add_option("scene", args->scene, "scene file (YAML, docs/scene-format.md); with --resume: instead of the one recorded in the checkpoint");
  CLI::Option* out = cmd->add_option("--out", args->out, "output folder (created)");
  CLI::Option* resume = cmd->add_option("--resume", args->resume, "continue the run in this folder from its checkpoint");
  out->excludes(resume);
  cmd->add_option("--threads", args->threads, "OpenMP threads (default: the scene's, else all cores)")->check(CLI::Range(1, 1024));
  cmd->add_option("--until", args->until, "stop at this simulated time, s since the start")->check(CLI::PositiveNumber);
  cmd->callback([args, &status]() {
    if (args->resume.empty() && (args->out.empty() || args->scene.empty()))
      throw CLI::ValidationError("run", "give SCENE --out DIR, or --resume DIR");
    tumble::RunOptions opt;
    opt.out_dir = args->resume.empty() ? args->out : args->resume;
    opt.threads = args->threads;
    opt.until_s = args->until;
    opt.stop = &g_stop;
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
    install_stop_handlers();
    const tumble::RunOutcome r = args->resume.empty() ? tumble::run_scene(tumble::read_scene(args->scene), opt)
                                                      : tumble::resume_run(opt, args->scene);
    if (tty) std::fprintf(stderr, "\n");
    status = r.stopped_by_signal ? 128 + r.stopped_by_signal : r.ok ? 0 : 1;
  });
});

}  // namespace

// tumble run SCENE --out DIR [--threads N] [--until SECONDS]
// tumble run SCENE SCENE... --out DIR [--jobs N] [--threads N] [--until SECONDS]
//   (several scenes: each into DIR/<its file's name>, N at once, scenes/RunBatch.hpp)
// tumble run --resume DIR [SCENE] [--threads N] [--until SECONDS]
// SIGINT and SIGTERM write a checkpoint at the end of the current step and exit with 128 + signal.
#include "app/Command.hpp"
#include "scenes/RunBatch.hpp"
#include "scenes/RunFolder.hpp"
#include "scenes/SceneReader.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <cstdio>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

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
  std::vector<std::string> scenes;
  std::string out;
  std::string resume;
  int threads = -1;
  int jobs = 1;
  double until = -1;
};

std::string progress_text(const tumble::RunProgress& p) {
  char buf[256];
  if (p.settling)
    std::snprintf(buf, sizeof buf, "settling  t = %.3f s  %.0f steps/s  %zu beads", p.time_s, p.steps_per_second, p.beads);
  else
    std::snprintf(buf, sizeof buf, "t = %.3f s  rotation %.3f s  %.3f rev  %.0f steps/s  %.2f M bead-steps/s  ETA %s",
                  p.time_s, p.rotation_time_s, p.revolutions, p.steps_per_second, p.steps_per_second * p.beads / 1e6,
                  clock_text(p.eta_s).c_str());
  return buf;
}

// Several scenes, each into out/<its file's name>, `jobs` at once: plain lines, each named by
// its run; a summary line per run at the end. Returns the exit status.
int run_several(const RunArgs& args) {
  const std::vector<std::string> folders = tumble::batch_folders(args.scenes, args.out);
  std::vector<tumble::BatchRun> runs;
  std::vector<std::string> names;
  for (std::size_t k = 0; k < args.scenes.size(); ++k) {
    runs.push_back({tumble::read_scene(args.scenes[k]), folders[k]});  // every scene read before any run starts
    names.push_back(std::filesystem::path(folders[k]).filename().string());
  }
  tumble::BatchOptions b;
  b.jobs = args.jobs;
  const int at_once = std::min<int>(args.jobs, static_cast<int>(runs.size()));
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  b.threads_per_run = args.threads > 0 ? args.threads : std::max(1, cores / at_once);
  b.until_s = args.until;
  b.stop = &g_stop;
  std::mutex out;
  std::vector<long> reports(runs.size(), 0);
  b.log = [&](std::size_t k, const std::string& line) {
    const std::lock_guard<std::mutex> lock(out);
    std::fprintf(stderr, "[%s] %s\n", names[k].c_str(), line.c_str());
  };
  b.progress = [&](std::size_t k, const tumble::RunProgress& p) {
    const std::lock_guard<std::mutex> lock(out);
    if (reports[k]++ % 10 == 0) std::fprintf(stderr, "[%s] %s\n", names[k].c_str(), progress_text(p).c_str());  // about every 10 s
  };
  {
    const std::lock_guard<std::mutex> lock(out);
    std::fprintf(stderr, "%zu runs, %d at once, %d threads each, under %s\n", runs.size(), at_once, b.threads_per_run,
                 args.out.c_str());
  }
  install_stop_handlers();
  const std::vector<tumble::BatchOutcome> done = tumble::run_batch(runs, b);
  bool all_ok = true;
  for (std::size_t k = 0; k < done.size(); ++k) {
    const tumble::BatchOutcome& d = done[k];
    std::string what;
    if (!d.started) what = "not started (stopped by a signal first)";
    else if (!d.error.empty()) what = "error: " + d.error;
    else if (d.outcome.stopped_by_signal) what = "stopped by signal " + std::to_string(d.outcome.stopped_by_signal) +
                                                 ", checkpoint written: tumble run --resume " + folders[k];
    else if (!d.outcome.ok) what = "failed: " + d.outcome.message;
    else what = "finished, " + std::to_string(d.outcome.snapshots) + " snapshots";
    all_ok = all_ok && d.started && d.error.empty() && d.outcome.ok && !d.outcome.stopped_by_signal;
    std::fprintf(stderr, "[%s] %s\n", names[k].c_str(), what.c_str());
  }
  if (const int sig = g_stop.load()) return 128 + sig;
  return all_ok ? 0 : 1;
}

const tumble::cli::RegisterCommand reg([](CLI::App& app, int& status) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "Run a scene file: settle, rotate, write snapshots, a time series and checkpoints");
  cmd->add_option("scene", args->scenes,
                  "scene file (YAML, docs/scene-format.md), or several, each run into --out/<its file's name>; with "
                  "--resume: one, instead of the one recorded in the checkpoint");
  CLI::Option* out = cmd->add_option("--out", args->out, "output folder (created); with several scenes, the folder of their run folders");
  CLI::Option* resume = cmd->add_option("--resume", args->resume, "continue the run in this folder from its checkpoint");
  out->excludes(resume);
  cmd->add_option("--threads", args->threads, "OpenMP threads (default: the scene's, else all cores)")->check(CLI::Range(1, 1024));
  cmd->add_option("--until", args->until, "stop at this simulated time, s since the start")->check(CLI::PositiveNumber);
  cmd->add_option("--jobs", args->jobs,
                  "with several scenes: how many run at once, each from a thread of its own (default 1; --threads "
                  "defaults to the cores over the runs at once)")
      ->check(CLI::Range(1, 64));
  cmd->callback([args, &status]() {
    if (args->resume.empty() && (args->out.empty() || args->scenes.empty()))
      throw CLI::ValidationError("run", "give SCENE --out DIR, or --resume DIR");
    if (!args->resume.empty() && args->scenes.size() > 1)
      throw CLI::ValidationError("run", "--resume takes one run folder and at most one scene file");
    if (args->scenes.size() > 1) {
      status = run_several(*args);
      return;
    }
    const std::string scene = args->scenes.empty() ? std::string() : args->scenes.front();
    tumble::RunOptions opt;
    opt.out_dir = args->resume.empty() ? args->out : args->resume;
    opt.threads = args->threads;
    opt.until_s = args->until;
    opt.stop = &g_stop;
    const bool tty = ::isatty(STDERR_FILENO);
    opt.log = [tty](const std::string& line) { std::fprintf(stderr, "%s%s\n", tty ? "\r\033[K" : "", line.c_str()); };
    auto reports = std::make_shared<long>(0);
    opt.progress = [tty, reports](const tumble::RunProgress& p) {
      const std::string text = progress_text(p);
      if (tty) {
        std::fprintf(stderr, "\r\033[K%s", text.c_str());
      } else if ((*reports)++ % 10 == 0) {  // plain lines, about every 10 s
        std::fprintf(stderr, "%s\n", text.c_str());
      }
    };
    install_stop_handlers();
    const tumble::RunOutcome r = args->resume.empty() ? tumble::run_scene(tumble::read_scene(scene), opt)
                                                      : tumble::resume_run(opt, scene);
    if (tty) std::fprintf(stderr, "\n");
    status = r.stopped_by_signal ? 128 + r.stopped_by_signal : r.ok ? 0 : 1;
  });
});

}  // namespace

// Several cases at once in one process, against one case on a team of threads: what a driver
// that runs many small beds (a sweep, a diagnosis's fits) gets from stepping them side by side,
// each on one thread of its own, instead of one after another on all the cores.
//
// Usage: bench_cases SCENE [--cases K] [--steps N] [--warmup-steps W] [--repeats R] [--settle S]
//        [--bead-skins MIN_MM,MAX_MM,LOOKAHEAD_MS] (per-bead skins after the settling, as bench_engine)
// Sets up K + 1 copies of the scene (the same seed, so the same bed): one built for a team of K
// threads, K built for 1 thread each (settled at once, each from a thread of its own). Every
// round then times, in turn:
//   - one case on the team of K threads (N steps);
//   - one case alone on 1 thread (N steps);
//   - the K cases at once, each stepped N steps from a std::thread of its own (World::step keeps
//     each world's own thread count, whichever thread steps it), timed from the threads' start to
//     the last one's end.
// and prints particle-steps per second (beads x steps / wall time) for each, with the ratios
// of the cases at once against the team and against K times the case alone, medians of the
// rounds and every round. Reported, never asserted (docs/performance.md).
#include "bench/Median.hpp"
#include "bench/SceneOverrides.hpp"
#include "engine/OpenMpRuntime.hpp"
#include "scenes/SceneReader.hpp"
#include "scenes/Simulation.hpp"

#include <CLI/CLI.hpp>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

using namespace tumble;

namespace {

struct Options {
  std::string scene_file;
  int cases = 2;
  int steps = 5000;
  int warmup_steps = 1000;
  int repeats = 3;
  double settle_max_s = -1;  // s; < 0: the scene's
  std::vector<double> bead_skins;  // MIN_MM, MAX_MM, LOOKAHEAD_MS; empty: the scene's skins
  PerBeadSkinSettings per_bead;  // from bead_skins
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Steps the world n times; throws with the scene's name on a problem.
void run_steps(World& w, int n, const std::string& what) {
  for (int s = 0; s < n; ++s)
    if (const StepProblem p = w.step()) throw std::runtime_error(what + ": " + p.message);
}

// A copy of the scene built for `threads` threads, settled and warmed up in the rotating state.
// With per_bead enabled, its skins from the end of the settling on (as bench_engine sets them).
std::unique_ptr<Simulation> ready_case(const Scene& scene, int threads, int warmup_steps,
                                       const PerBeadSkinSettings& per_bead) {
  auto sim = std::make_unique<Simulation>(scene, threads);
  const Simulation::SettleResult settled = sim->settle();
  if (settled.problem) throw std::runtime_error(scene.name + ": settling failed: " + settled.problem.message);
  if (per_bead.enabled) sim->world().set_per_bead_skin(per_bead);
  run_steps(sim->world(), warmup_steps, scene.name + ": warm-up");
  return sim;
}

// Calls fn(c) for c = 0..k-1, each from a std::thread of its own, and waits for all; then throws
// the first error any of them threw.
template <class Fn>
void each_on_own_thread(int k, Fn&& fn) {
  std::vector<std::thread> threads;
  std::vector<std::string> errors(static_cast<std::size_t>(k));
  for (int c = 0; c < k; ++c)
    threads.emplace_back([&, c] {
      try {
        fn(c);
      } catch (const std::exception& e) {
        errors[c] = e.what();
      }
    });
  for (std::thread& t : threads) t.join();
  for (const std::string& e : errors)
    if (!e.empty()) throw std::runtime_error(e);
}

// The idle threads of the OpenMP runtime spin a while after a team's last region (libomp:
// 200 ms); the next measurement waits them out so that none shares a CPU with it.
void let_idle_threads_sleep() { std::this_thread::sleep_for(std::chrono::milliseconds(300)); }

std::string rounds_of(const std::vector<double>& v, double scale) {
  std::string s;
  for (const double x : v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%s%.3f", s.empty() ? "" : " ", x * scale);
    s += buf;
  }
  return s;
}

int run(const Options& o) {
  Scene scene = read_scene(o.scene_file);  // (an error names the file, the line and the key)
  override_settling(scene, o.settle_max_s);
  const int k = o.cases;
  const auto t0 = std::chrono::steady_clock::now();
  std::unique_ptr<Simulation> team = ready_case(scene, k, o.warmup_steps, o.per_bead);
  std::vector<std::unique_ptr<Simulation>> cases(static_cast<std::size_t>(k));
  each_on_own_thread(k, [&](int c) { cases[c] = ready_case(scene, 1, o.warmup_steps, o.per_bead); });
  const double n = static_cast<double>(team->world().beads().size());
  std::printf("# %s: %.0f beads, dt %.4g s, %d cases, set up in %.1f s wall (the %d one-thread cases at once); skins: %s\n",
              scene.name.c_str(), n, team->world().settings().time_step_s, k, seconds_since(t0), k,
              o.per_bead.enabled ? "per bead" : "the scene's");
  std::fflush(stdout);
  std::vector<double> on_team, alone, at_once, against_team, against_alone;
  for (int r = 0; r < o.repeats; ++r) {
    let_idle_threads_sleep();
    auto a = std::chrono::steady_clock::now();
    run_steps(team->world(), o.steps, scene.name + ": the team's run");
    on_team.push_back(n * o.steps / seconds_since(a));

    let_idle_threads_sleep();
    a = std::chrono::steady_clock::now();
    run_steps(cases[0]->world(), o.steps, scene.name + ": the case alone");
    alone.push_back(n * o.steps / seconds_since(a));

    let_idle_threads_sleep();
    a = std::chrono::steady_clock::now();
    each_on_own_thread(k, [&](int c) { run_steps(cases[c]->world(), o.steps, scene.name + ": case " + std::to_string(c)); });
    const double sec = seconds_since(a);
    at_once.push_back(k * n * o.steps / sec);
    against_team.push_back(at_once.back() / on_team.back());
    against_alone.push_back(at_once.back() / (k * alone.back()));
  }
  std::printf(
      "| scene | beads | cases | one case on %d threads, M/s | one case on 1 thread, M/s | %d cases at once, each "
      "on 1 thread: all together, M/s | at once against one case on %d threads | at once against %d x one case "
      "alone |\n|---|---|---|---|---|---|---|---|\n",
      k, k, k, k);
  std::printf("| %s | %.0f | %d | %.3f | %.3f | %.3f | %.3f | %.3f |\n", scene.name.c_str(), n, k,
              1e-6 * median_of(on_team), 1e-6 * median_of(alone), 1e-6 * median_of(at_once), median_of(against_team),
              median_of(against_alone));
  std::printf("# rounds (M/s): team %s; alone %s; at once %s\n", rounds_of(on_team, 1e-6).c_str(),
              rounds_of(alone, 1e-6).c_str(), rounds_of(at_once, 1e-6).c_str());
  std::printf("# rounds' ratios: against the team %s; against %d x alone %s\n", rounds_of(against_team, 1).c_str(), k,
              rounds_of(against_alone, 1).c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Tumble: several cases at once in one process against one case on a team of threads"};
  Options o;
  app.add_option("scene", o.scene_file, "scene file")->required();
  app.add_option("--cases", o.cases, "cases stepped at once, each on 1 thread; also the team's size")
      ->check(CLI::Range(1, 64));
  app.add_option("--steps", o.steps, "rotating steps per measurement")->check(CLI::Range(1, 100000000));
  app.add_option("--warmup-steps", o.warmup_steps, "rotating steps before the first measurement")
      ->check(CLI::Range(0, 100000000));
  app.add_option("--repeats", o.repeats, "rounds")->check(CLI::Range(1, 1000));
  app.add_option("--settle", o.settle_max_s, "override settling.max_time_s, s")->check(CLI::Range(0.0, 1e6));
  app.add_option("--bead-skins", o.bead_skins, "per-bead skins after the settling: MIN_MM,MAX_MM,LOOKAHEAD_MS")
      ->delimiter(',')
      ->expected(3);
  CLI11_PARSE(app, argc, argv);
  std::printf("# OpenMP runtime: %s\n", openmp_runtime_name(openmp_runtime()));
  try {
    if (!o.bead_skins.empty()) o.per_bead = per_bead_skins(o.bead_skins[0], o.bead_skins[1], o.bead_skins[2]);
    return run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_cases: %s\n", e.what());
    return 2;
  }
}

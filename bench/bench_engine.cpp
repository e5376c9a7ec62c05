// Engine throughput on a settled, rotating bed: particle-steps per second with 1 and 2
// threads, alternating (1 2 1 2 ...), median of the repeats, and each stage's share of the
// step. Usage: bench_engine SCENE [--steps N] [--repeats R] [--threads 1,2] [--settle S]
#include "scenes/SceneReader.hpp"
#include "scenes/Simulation.hpp"

#include <CLI/CLI.hpp>
#include <omp.h>
#include <sys/resource.h>
#include <unistd.h>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <numeric>
#include <random>
#include <vector>

using namespace tumble;

namespace {
// Resident set now and at its peak, MiB (Linux: /proc/self/statm, getrusage).
double resident_mib() {
  long pages = 0, resident = 0;
  if (std::FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
    std::fclose(f);
  }
  return resident * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}
double peak_mib() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_maxrss / 1024.0;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Tumble engine benchmark"};
  std::string scene_file;
  int steps = 2000, repeats = 3;
  std::vector<int> threads{1, 2};
  double settle_max = -1;
  bool shuffle = false;
  int reorder = -1;
  double rayleigh_fraction = -1;
  double skin_mm = -1;
  app.add_option("scene", scene_file)->required();
  app.add_option("--steps", steps, "rotating steps per measurement");
  app.add_option("--repeats", repeats, "measurements per thread count");
  app.add_option("--threads", threads, "thread counts")->delimiter(',');
  app.add_option("--settle", settle_max, "override settling.max_time_s, s");
  app.add_flag("--shuffle", shuffle, "put the settled beads in a random memory order before timing (what lost locality costs)");
  app.add_option("--reorder", reorder, "override reorder_every_rebuilds (0 = never sort by cell)");
  app.add_option("--rayleigh-fraction", rayleigh_fraction, "override time_step.rayleigh_fraction (same step for every size)")
      ->check(CLI::Range(1e-3, 1.0));
  app.add_option("--skin-mm", skin_mm, "override skin_mm, the Verlet skin (candidates only: same physics), mm")
      ->check(CLI::Range(1e-3, 100.0));
  CLI11_PARSE(app, argc, argv);

  Scene scene = read_scene(scene_file);
  if (settle_max >= 0) {
    scene.settling.max_time_s = settle_max;
    scene.settling.min_time_s = std::min(scene.settling.min_time_s, settle_max);
  }
  if (reorder >= 0) scene.reorder_every_rebuilds = reorder;
  if (rayleigh_fraction > 0) scene.time_step.rayleigh_fraction = rayleigh_fraction;
  if (skin_mm > 0) scene.skin_m = 1e-3 * skin_mm;
  const auto t0 = std::chrono::steady_clock::now();
  Simulation sim(scene, threads.back());
  const double rss_built = resident_mib(), peak_built = peak_mib();
  const auto settled = sim.settle();
  const double rss_settled = resident_mib(), peak_settled = peak_mib();
  if (settled.problem) {
    std::fprintf(stderr, "settling failed: %s\n", settled.problem.message.c_str());
    return 1;
  }
  World& w = sim.world();
  if (shuffle) {
    std::vector<int> order(w.beads().size());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), std::mt19937(12345));
    w.reorder_beads(order);
  }
  // One warm-up stretch in the rotating state.
  for (int s = 0; s < std::min(steps, 500); ++s) w.step();
  const double setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double n = static_cast<double>(w.beads().size());
  std::printf("# %s: %zu beads, dt %.4g s, settled in %.3f s simulated (%s), setup %.1f s wall\n", scene.name.c_str(),
              w.beads().size(), w.settings().time_step_s, settled.time_s, settled.converged ? "converged" : "max time", setup);
  std::map<int, std::vector<double>> rate, cpu_rate;
  const auto cpu_now = [] {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
  };
  std::map<int, StageTimes> stage_sum;
  for (int r = 0; r < repeats; ++r)
    for (int t : threads) {
      omp_set_num_threads(t);
      const StageTimes before = w.stage_times();
      const auto a = std::chrono::steady_clock::now();
      const double cpu0 = cpu_now();
      for (int s = 0; s < steps; ++s) {
        const StepProblem p = w.step();
        if (p) {
          std::fprintf(stderr, "run failed: %s\n", p.message.c_str());
          return 1;
        }
      }
      const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
      rate[t].push_back(n * steps / sec);
      cpu_rate[t].push_back(n * steps / (cpu_now() - cpu0));  // per CPU-second of all threads
      const StageTimes after = w.stage_times();
      StageTimes& d = stage_sum[t];
      d.integrate += after.integrate - before.integrate;
      d.detect += after.detect - before.detect;
      d.forces += after.forces - before.forces;
      d.accumulate += after.accumulate - before.accumulate;
      d.observe += after.observe - before.observe;
    }
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  const WorldDiagnostics diag = w.diagnostics();
  std::printf("| scene | beads | threads | M particle-steps/s (median of %d) | runs | M per CPU-s | detect | forces | accumulate | integrate | observe |\n", repeats);
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (int t : threads) {
    auto v = rate[t];
    std::sort(v.begin(), v.end());
    const double med = v[v.size() / 2];
    std::string runs;
    for (double x : rate[t]) { char b[32]; std::snprintf(b, sizeof b, "%s%.2f", runs.empty() ? "" : " ", x / 1e6); runs += b; }
    auto c = cpu_rate[t];
    std::sort(c.begin(), c.end());
    const StageTimes& d = stage_sum[t];
    const double tot = d.integrate + d.detect + d.forces + d.accumulate + d.observe;
    std::printf("| %s | %.0f | %d | %.3f | %s | %.3f | %.0f %% | %.0f %% | %.0f %% | %.0f %% | %.0f %% |\n", scene.name.c_str(), n, t, med / 1e6,
                runs.c_str(), c[c.size() / 2] / 1e6, 100 * d.detect / tot, 100 * d.forces / tot, 100 * d.accumulate / tot, 100 * d.integrate / tot,
                100 * d.observe / tot);
  }
  std::printf("# peak RSS %.1f MiB (%.0f bytes per bead, whole process); contacts %lld bead, %lld wall; rebuilds %lld; %.2f revolutions\n",
              ru.ru_maxrss / 1024.0, ru.ru_maxrss * 1024.0 / n, static_cast<long long>(diag.bead_contacts),
              static_cast<long long>(diag.wall_contacts), static_cast<long long>(diag.rebuilds), sim.revolutions());
  std::printf("# resident MiB (peak so far): built %.1f (%.1f), settled %.1f (%.1f), end %.1f (%.1f); candidates %zu bead pairs (%.2f per bead), %zu bead-wall\n",
              rss_built, peak_built, rss_settled, peak_settled, resident_mib(), peak_mib(), w.bead_pairs().size(),
              w.bead_pairs().size() / n, w.wall_candidates().size());
  return 0;
}

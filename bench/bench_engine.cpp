// Engine throughput on a settled, rotating bed: particle-steps per second with 1 and 2
// threads, alternating (1 2 1 2 ...), median of the repeats, and each stage's share of the
// step. Usage: bench_engine SCENE [SCENE...] [--steps N] [--repeats R] [--threads 1,2]
// [--settle S] [--warmup-steps W] [--skins-mm a,b,c] [--bead-skins MIN,MAX,LOOKAHEAD].
// - --skins-mm: every repeat measures each skin in turn (a b c a b c ...) on the same rotating
//   bed, and each row says how often it rebuilt. --bead-skins adds per-bead skins
//   (engine/BeadSkins.hpp: MIN_MM, MAX_MM, LOOKAHEAD_MS) to the skins measured in turn.
// - Several scenes: all are set up first (in one process), then every repeat measures each
//   scene in turn for each thread count and skin, so the scenes of one round meet the same
//   phase of a noisy machine. A second table gives each scene's cost per bead-step against the
//   first scene's, as the median over rounds of the ratio within a round (the flatness target
//   of issue 5, docs/performance.md).
// - --one-thread-cpus 0,1: each 1-thread measurement runs once on each listed CPU, the thread
//   held there (bench/CpuAffinity.hpp), and a third table gives every team's speed-up against
//   each CPU's 1-thread rate and against their mean, round by round: on a machine whose cores
//   differ in speed, the speed-up against one unpinned 1-thread run depends on the core it got.
// - Before each measurement of a team of two or more, the round trip of one cache line between
//   the first two CPUs (bench/LineRoundTrip.hpp), printed per round beside the waits and the
//   speed-ups: a VM's host may move its virtual CPUs near each other or apart between rounds,
//   and a small bed's speed-up follows (bench/speedup_by_distance.awk splits the rounds by it).
//   At the end, what the last team's cut moved per step (bench/CutTraffic.hpp).
#include "bench/CpuAffinity.hpp"
#include "bench/CutTraffic.hpp"
#include "bench/LineRoundTrip.hpp"
#include "bench/Median.hpp"
#include "bench/SceneOverrides.hpp"
#include "engine/OpenMpRuntime.hpp"
#include "scenes/SceneReader.hpp"
#include "scenes/Simulation.hpp"

#include <CLI/CLI.hpp>
#include <omp.h>
#include <sys/resource.h>
#include <unistd.h>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <numeric>
#include <string>
#include <tuple>
#include <random>
#include <thread>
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
double cpu_now() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}
// One scene, settled and warmed up, with what its setup cost in memory.
struct Bed {
  Scene scene;
  std::unique_ptr<Simulation> sim;
  double rss_before = 0, rss_built = 0, peak_built = 0, rss_settled = 0, peak_settled = 0, rss_ready = 0;
};

// What one bench_engine run measures (the command line; a negative override leaves the scene's).
struct BenchOptions {
  std::vector<std::string> scene_files;
  int steps = 2000;                 // rotating steps per measurement
  int repeats = 3;                  // measurements per thread count, scene and skin
  std::vector<int> threads{1, 2};   // thread counts, measured in turn
  double settle_max_s = -1;         // settling.max_time_s, s
  bool shuffle = false;             // random memory order before timing
  int reorder = -1;                 // reorder_every_rebuilds
  double rayleigh_fraction = -1;    // time_step.rayleigh_fraction
  double skin_mm = -1;              // the Verlet skin, mm
  int warmup_steps = 500;           // rotating steps before the first measurement
  std::vector<double> skins_mm;     // skins compared in every repeat, mm
  std::vector<double> bead_skins;   // per-bead skins compared too: min mm, max mm, lookahead ms
  std::vector<std::string> bead_skin_frames{"drum"};  // each per-bead setting in these frames
  std::vector<std::string> prefetch;  // the force stage's partner prefetch, on and/or off, in turn
  std::vector<std::string> second_sides;  // where the force stage sums second sides, in turn: sweep, slots
  std::vector<std::string> step_sweeps;   // how a step that builds no lists runs, in turn: pipelined, staged
  std::vector<int> reorders;              // reorder_every_rebuilds values measured in turn (none: the scene's)
  std::vector<int> one_thread_cpus;  // each 1-thread measurement once on each of these CPUs (none: unpinned)
};

// A team measured in turn: its thread count, and the CPU a team of one is held to (-1: none).
struct TeamChoice {
  int threads = 1;
  int cpu = -1;
  std::string label() const { return cpu < 0 ? std::to_string(threads) : "1 on cpu " + std::to_string(cpu); }
};

// One skin setting measured in turn: a uniform skin, or per-bead skins.
struct SkinChoice {
  double skin_m = 0;
  PerBeadSkinSettings per_bead;
  std::string label;
  bool prefetch = true;               // WorldSettings::prefetch_partners
  bool second_sides_in_sweep = true;  // WorldSettings::second_sides_in_sweep
  bool pipelined = true;              // WorldSettings::pipelined_sweep
  int reorder = -1;                   // WorldSettings::reorder_every_rebuilds (-1: the scene's)
};

// A measurement's key: (scene, team, skin choice), indices into run()'s lists.
using RateKey = std::tuple<std::size_t, int, std::size_t>;

// Reads, builds, settles and warms up one bed; 0, or 1 when settling or the warm-up failed.
int set_up(const BenchOptions& o, const std::string& file, Bed& bed);
int run(BenchOptions o);
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Tumble engine benchmark"};
  BenchOptions o;
  app.add_option("scenes", o.scene_files, "scene files; several are measured in turn, round by round")->required();
  app.add_option("--steps", o.steps, "rotating steps per measurement");
  app.add_option("--repeats", o.repeats, "measurements per thread count");
  app.add_option("--threads", o.threads, "thread counts")->delimiter(',');
  app.add_option("--settle", o.settle_max_s, "override settling.max_time_s, s");
  app.add_flag("--shuffle", o.shuffle, "put the settled beads in a random memory order before timing (what lost locality costs)");
  app.add_option("--reorder", o.reorder, "override reorder_every_rebuilds (0 = never sort by cell)");
  app.add_option("--rayleigh-fraction", o.rayleigh_fraction, "override time_step.rayleigh_fraction (same step for every size)")
      ->check(CLI::Range(1e-3, 1.0));
  app.add_option("--skin-mm", o.skin_mm, "override skin_mm, the Verlet skin (candidates only: same physics), mm")
      ->check(CLI::Range(1e-3, 100.0));
  app.add_option("--warmup-steps", o.warmup_steps,
                 "rotating steps before the first measurement (the flowing regime of a slow drum needs tens of thousands)")
      ->check(CLI::Range(0, 100000000));
  app.add_option("--skins-mm", o.skins_mm, "skins to compare, mm, measured in turn in every repeat (same physics)")
      ->delimiter(',')
      ->check(CLI::Range(1e-3, 100.0));
  app.add_option("--bead-skins", o.bead_skins,
                 "per-bead skins to compare with the uniform ones: MIN_MM,MAX_MM,LOOKAHEAD_MS[,MIN_MM,...] "
                 "(same physics)")
      ->delimiter(',')
      ->expected(3, 300);
  app.add_option("--bead-skin-frames", o.bead_skin_frames,
                 "the frames each --bead-skins setting is measured in, in turn: drum (the default), lab")
      ->delimiter(',')
      ->check(CLI::IsMember({"drum", "lab"}));
  app.add_option("--prefetch", o.prefetch,
                 "the force stage's partner prefetch, measured in turn with every skin setting: on, off or on,off "
                 "(speed only; the engine's default is on)")
      ->delimiter(',')
      ->check(CLI::IsMember({"on", "off"}));
  app.add_option("--second-sides", o.second_sides,
                 "where the force stage sums the pairs' second sides, measured in turn with every other setting: "
                 "sweep (into the beads as the sweep meets them, the engine's default), slots (every bead's in its "
                 "slots, summed by the accumulation stage), or sweep,slots (the same bits)")
      ->delimiter(',')
      ->check(CLI::IsMember({"sweep", "slots"}));
  app.add_option("--step-sweep", o.step_sweeps,
                 "how a step that builds no lists runs, measured in turn with every other setting: pipelined (the "
                 "drift just ahead of the force stage, the closing kick right behind it, in one pass; the engine's "
                 "default), staged (the stages one pass each), or pipelined,staged (the same bits)")
      ->delimiter(',')
      ->check(CLI::IsMember({"pipelined", "staged"}));
  app.add_option("--reorders", o.reorders,
                 "how often the beads are sorted by cell (every this many list builds), measured in turn with every "
                 "other setting: e.g. 50,1 (the same physics; a setting's measurement starts from the order the one "
                 "before left)")
      ->delimiter(',')
      ->check(CLI::Range(0, 1000000));
  app.add_option("--one-thread-cpus", o.one_thread_cpus,
                 "run each 1-thread measurement once on each of these CPUs, held there (e.g. 0,1), and give every "
                 "team's speed-up against each and against their mean")
      ->delimiter(',')
      ->check(CLI::NonNegativeNumber);
  CLI11_PARSE(app, argc, argv);
  std::printf("# OpenMP runtime: %s\n", openmp_runtime_name(openmp_runtime()));
  try {
    return run(o);
  } catch (const std::exception& e) {  // a scene file's error names its file, line and key
    std::fprintf(stderr, "bench_engine: %s\n", e.what());
    return 2;
  }
}

namespace {
int set_up(const BenchOptions& o, const std::string& file, Bed& bed) {
  bed.scene = read_scene(file);
  Scene& scene = bed.scene;
  override_settling(scene, o.settle_max_s);
  if (o.reorder >= 0) scene.reorder_every_rebuilds = o.reorder;
  if (o.rayleigh_fraction > 0) scene.time_step.rayleigh_fraction = o.rayleigh_fraction;
  if (o.skin_mm > 0) scene.skin_m = 1e-3 * o.skin_mm;
  const auto t0 = std::chrono::steady_clock::now();
  bed.rss_before = resident_mib();
  // Built with threads 0, so that each measurement's omp_set_num_threads decides its team (a
  // world built with a count of its own keeps it, whichever thread steps it); it settles on the
  // largest team.
  omp_set_num_threads(o.threads.back());
  bed.sim = std::make_unique<Simulation>(scene, 0);
  bed.rss_built = resident_mib();
  bed.peak_built = peak_mib();
  const auto settled = bed.sim->settle();
  bed.rss_settled = resident_mib();
  bed.peak_settled = peak_mib();
  if (settled.problem) {
    std::fprintf(stderr, "%s: settling failed: %s\n", file.c_str(), settled.problem.message.c_str());
    return 1;
  }
  World& w = bed.sim->world();
  if (o.shuffle) {
    std::vector<int> order(w.beads().size());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), std::mt19937(12345));
    w.reorder_beads(order);
  }
  // One warm-up stretch in the rotating state.
  for (int s = 0; s < o.warmup_steps; ++s)
    if (const StepProblem p = w.step()) {
      std::fprintf(stderr, "%s: warm-up failed: %s\n", file.c_str(), p.message.c_str());
      return 1;
    }
  bed.rss_ready = resident_mib();
  const double setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("# %s: %zu beads, dt %.4g s, settled in %.3f s simulated (%s), setup %.1f s wall\n", scene.name.c_str(),
              w.beads().size(), w.settings().time_step_s, settled.time_s, settled.converged ? "converged" : "max time",
              setup);
  std::fflush(stdout);
  return 0;
}

// The rounds' CPU round trips of key (bench/LineRoundTrip.hpp), ns, space-separated; "-" if
// none were measured (a team of one, or one CPU).
std::string trips_of(const std::map<RateKey, std::vector<double>>& trip_ns, const RateKey& key) {
  std::string trips;
  const auto found = trip_ns.find(key);
  if (found != trip_ns.end())
    for (const double ns : found->second) trips += (trips.empty() ? "" : " ") + std::to_string(std::lround(ns));
  return trips.empty() ? "-" : trips;
}

// With teams of one held to CPUs: every larger team's speed-up, round by round, against each
// CPU's 1-thread rate and against their mean (what the speed-up is on cores of equal speed,
// when the team uses the CPUs measured alone).
void print_speedups(const std::vector<Bed>& beds, const std::vector<TeamChoice>& teams,
                    const std::vector<SkinChoice>& skins, const std::map<RateKey, std::vector<double>>& rate,
                    const std::map<RateKey, std::vector<double>>& trip_ns) {
  std::vector<int> pinned;  // team indices
  for (std::size_t team = 0; team < teams.size(); ++team)
    if (teams[team].cpu >= 0) pinned.push_back(static_cast<int>(team));
  const bool teams_of_more =
      std::any_of(teams.begin(), teams.end(), [](const TeamChoice& team) { return team.threads >= 2; });
  if (pinned.empty() || !teams_of_more) return;
  std::printf("\n| scene | beads | threads | skin mm |");
  for (const int p : pinned) std::printf(" speed-up against %s (median) |", teams[p].label().c_str());
  std::printf(" against their mean (median) | the rounds' speed-ups against the mean | the rounds' CPU round trips, ns "
              "(bench/LineRoundTrip.hpp) |\n|---|---|---|---|");
  for (std::size_t k = 0; k <= pinned.size(); ++k) std::printf("---|");
  std::printf("---|---|\n");
  for (std::size_t b = 0; b < beds.size(); ++b)
    for (std::size_t c = 0; c < skins.size(); ++c)
      for (std::size_t team = 0; team < teams.size(); ++team) {
        if (teams[team].threads < 2) continue;
        const std::vector<double>& mine = rate.at(RateKey{b, static_cast<int>(team), c});
        std::printf("| %s | %zu | %d | %s |", beds[b].scene.name.c_str(), beds[b].sim->world().beads().size(),
                    teams[team].threads, skins[c].label.c_str());
        std::vector<double> against_mean(mine.size(), 0.0);
        for (const int p : pinned) {
          const std::vector<double>& alone = rate.at(RateKey{b, p, c});
          std::vector<double> ratio;
          for (std::size_t r = 0; r < mine.size(); ++r) {
            ratio.push_back(mine[r] / alone[r]);
            against_mean[r] += alone[r] / static_cast<double>(pinned.size());
          }
          std::printf(" %.3f |", median_of(ratio));
        }
        std::string list;
        for (std::size_t r = 0; r < mine.size(); ++r) {
          against_mean[r] = mine[r] / against_mean[r];
          char buf[32];
          std::snprintf(buf, sizeof buf, "%s%.3f", list.empty() ? "" : " ", against_mean[r]);
          list += buf;
        }
        std::printf(" %.3f | %s | %s |\n", median_of(against_mean), list.c_str(),
                    trips_of(trip_ns, RateKey{b, static_cast<int>(team), c}).c_str());
      }
}

int run(BenchOptions o) {
  const std::vector<std::string>& scene_files = o.scene_files;
  const int steps = o.steps, repeats = o.repeats;
  // The teams measured in turn: a team of one on each --one-thread-cpus CPU, or unpinned.
  std::vector<TeamChoice> teams;
  const std::vector<int> allowed = CpuPin::allowed();
  for (const int cpu : o.one_thread_cpus)
    if (std::find(allowed.begin(), allowed.end(), cpu) == allowed.end())
      throw std::invalid_argument("--one-thread-cpus: CPU " + std::to_string(cpu) +
                                  " is not among the CPUs this process may use (" + std::to_string(allowed.size()) +
                                  " allowed, from " + std::to_string(allowed.front()) + ")");
  for (const int t : o.threads) {
    if (t == 1 && !o.one_thread_cpus.empty())
      for (const int cpu : o.one_thread_cpus) teams.push_back({1, cpu});
    else
      teams.push_back({t, -1});
  }
  // The per-bead settings are checked before any bed is set up (a bad one fails at once).
  if (o.bead_skins.size() % 3 != 0) throw std::invalid_argument("--bead-skins: give MIN_MM,MAX_MM,LOOKAHEAD_MS triples");
  std::vector<PerBeadSkinSettings> per_bead;
  for (std::size_t k = 0; k < o.bead_skins.size(); k += 3)
    for (const std::string& frame : o.bead_skin_frames)
      per_bead.push_back(per_bead_skins(o.bead_skins[k], o.bead_skins[k + 1], o.bead_skins[k + 2], frame == "drum"));
  std::vector<Bed> beds(scene_files.size());
  for (std::size_t b = 0; b < beds.size(); ++b)
    if (const int failed = set_up(o, scene_files[b], beds[b])) return failed;
  // Measurement keys: (scene, threads, skin choice); the first scene's skin setting when
  // neither --skins-mm nor --bead-skins is given.
  using Key = RateKey;
  std::vector<SkinChoice> skins;
  const auto label_of = [](const SkinChoice& c) {
    char buf[96];
    if (c.per_bead.enabled)
      std::snprintf(buf, sizeof buf, "per bead %.3g-%.3g, %.3g ms%s", 1e3 * c.per_bead.min_m, 1e3 * c.per_bead.max_m,
                    1e3 * c.per_bead.lookahead_s, c.per_bead.drum_frame ? "" : ", lab");
    else
      std::snprintf(buf, sizeof buf, "%.3g", 1e3 * c.skin_m);
    return std::string(buf);
  };
  const WorldSettings& first_settings = beds[0].sim->world().settings();
  for (double mm : o.skins_mm) skins.push_back({1e-3 * mm, {}, ""});
  for (const PerBeadSkinSettings& p : per_bead) skins.push_back({first_settings.finder.skin_m, p, ""});
  if (skins.empty()) skins.push_back({first_settings.finder.skin_m, first_settings.per_bead_skin, ""});
  // Every setting so far with each of values, in turn (an empty list leaves them alone).
  const auto cross = [&skins](const auto& values, auto&& apply) {  // (a vector of any value type)
    if (values.empty()) return;
    std::vector<SkinChoice> each;
    for (const SkinChoice& c : skins)
      for (const auto& v : values) {
        each.push_back(c);
        apply(each.back(), v);
      }
    skins = each;
  };
  cross(o.prefetch, [](SkinChoice& c, const std::string& v) { c.prefetch = v == "on"; });
  cross(o.second_sides, [](SkinChoice& c, const std::string& v) { c.second_sides_in_sweep = v == "sweep"; });
  cross(o.step_sweeps, [](SkinChoice& c, const std::string& v) { c.pipelined = v == "pipelined"; });
  cross(o.reorders, [](SkinChoice& c, int v) { c.reorder = v; });
  const auto sort_label = [](int reorder) -> std::string {  // (-1: the scene's, not named)
    if (reorder < 0) return "";
    return reorder == 0 ? ", never sorted" : ", sorted every " + std::to_string(reorder) + " builds";
  };
  for (SkinChoice& c : skins)
    c.label = label_of(c) + (c.prefetch ? "" : ", no prefetch") +
              (c.second_sides_in_sweep ? "" : ", second sides in slots") + (c.pipelined ? "" : ", staged") +
              sort_label(c.reorder);
  std::map<Key, std::vector<double>> rate, cpu_rate;
  std::map<Key, std::int64_t> builds;
  std::map<Key, StageTimes> stage_sum;
  std::map<Key, double> wall;  // s, the timed steps' wall time
  // The two CPUs' distance right before each team's measurement (a team of 2 or more on a
  // process with 2 CPUs or more): the round trip of one cache line between the first two.
  std::map<Key, std::vector<double>> trip_ns;
  for (int r = 0; r < repeats; ++r)
    for (std::size_t team = 0; team < teams.size(); ++team)
      for (std::size_t c = 0; c < skins.size(); ++c)
        for (std::size_t b = 0; b < beds.size(); ++b) {
          World& w = beds[b].sim->world();
          const int t = teams[team].threads;
          const Key key{b, static_cast<int>(team), c};
          if (skins.size() > 1 || w.settings().finder.skin_m != skins[c].skin_m ||
              w.settings().per_bead_skin.enabled != skins[c].per_bead.enabled) {
            w.set_skin(skins[c].skin_m);
            w.set_per_bead_skin(skins[c].per_bead);
          }
          w.set_prefetch_partners(skins[c].prefetch);
          w.set_second_sides_in_sweep(skins[c].second_sides_in_sweep);
          w.set_pipelined_sweep(skins[c].pipelined);
          if (skins[c].reorder >= 0) w.set_reorder_every_rebuilds(skins[c].reorder);
          omp_set_num_threads(t);
          std::unique_ptr<CpuPin> pin;
          if (t >= 2 && allowed.size() >= 2) {
            // (after the runtime's idle threads have gone to sleep, as below: a spinning one
            // would share a CPU with the measurement)
            std::this_thread::sleep_for(std::chrono::milliseconds(300));
            trip_ns[key].push_back(line_round_trip_ns(allowed[0], allowed[1], 2000));
          }
          if (teams[team].cpu >= 0) {
            // The runtime's idle threads spin a while after a team's last region (libomp: 200 ms);
            // let them go to sleep before the one thread is timed.
            std::this_thread::sleep_for(std::chrono::milliseconds(300));
            pin = std::make_unique<CpuPin>(teams[team].cpu);
          }
          const std::int64_t builds0 = w.diagnostics().rebuilds;
          const StageTimes before = w.stage_times();
          const auto a = std::chrono::steady_clock::now();
          const double cpu0 = cpu_now();
          for (int s = 0; s < steps; ++s) {
            const StepProblem p = w.step();
            if (p) {
              std::fprintf(stderr, "%s: run failed: %s\n", scene_files[b].c_str(), p.message.c_str());
              return 1;
            }
          }
          const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
          const double n = static_cast<double>(w.beads().size());
          rate[key].push_back(n * steps / sec);
          cpu_rate[key].push_back(n * steps / (cpu_now() - cpu0));  // per CPU-second of all threads
          builds[key] += w.diagnostics().rebuilds - builds0;
          const StageTimes after = w.stage_times();
          StageTimes& d = stage_sum[key];
          d.integrate += after.integrate - before.integrate;
          d.detect += after.detect - before.detect;
          d.forces += after.forces - before.forces;
          d.accumulate += after.accumulate - before.accumulate;
          d.observe += after.observe - before.observe;
          d.team_wait += after.team_wait - before.team_wait;
          d.building += after.building - before.building;
          wall[key] += sec;
          pin.reset();
        }
  std::printf("| scene | beads | threads | M particle-steps/s (median of %d) | runs | M per CPU-s | detect | forces | accumulate | integrate | observe | skin mm | steps per build | us per building step | building steps' share of the time |\n", repeats);
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (std::size_t b = 0; b < beds.size(); ++b)
    for (std::size_t c = 0; c < skins.size(); ++c)
      for (std::size_t team = 0; team < teams.size(); ++team) {
        const Key key{b, static_cast<int>(team), c};
        std::string runs;
        for (double x : rate[key]) {
          char buf[32];
          std::snprintf(buf, sizeof buf, "%s%.2f", runs.empty() ? "" : " ", x / 1e6);
          runs += buf;
        }
        const StageTimes& d = stage_sum[key];
        const double tot = d.integrate + d.detect + d.forces + d.accumulate + d.observe;
        const double per_build = builds[key] > 0 ? static_cast<double>(repeats) * steps / builds[key] : 0.0;
        std::printf("| %s | %zu | %s | %.3f | %s | %.3f | %.0f %% | %.0f %% | %.0f %% | %.0f %% | %.0f %% | %s | %.1f | %.1f | %.1f %% |\n",
                    beds[b].scene.name.c_str(), beds[b].sim->world().beads().size(), teams[team].label().c_str(),
                    median_of(rate[key]) / 1e6,
                    runs.c_str(), median_of(cpu_rate[key]) / 1e6, 100 * d.detect / tot, 100 * d.forces / tot,
                    100 * d.accumulate / tot, 100 * d.integrate / tot, 100 * d.observe / tot, skins[c].label.c_str(),
                    per_build, builds[key] > 0 ? 1e6 * d.building / builds[key] : 0.0,
                    wall[key] > 0 ? 100 * d.building / wall[key] : 0.0);
      }
  // The teams' waits (World::stage_times().team_wait): per step and thread, and as a share of
  // the team's thread-time.
  bool any_team = false;
  for (const TeamChoice& tc : teams) any_team = any_team || tc.threads > 1;
  if (any_team) {
    std::printf("\n| scene | beads | threads | skin mm | waiting on each other, us per thread-step | share of the team's time | "
                "the rounds' CPU round trips, ns |\n");
    std::printf("|---|---|---|---|---|---|---|\n");
    for (std::size_t b = 0; b < beds.size(); ++b)
      for (std::size_t c = 0; c < skins.size(); ++c)
        for (std::size_t team = 0; team < teams.size(); ++team) {
          if (teams[team].threads < 2) continue;
          const Key key{b, static_cast<int>(team), c};
          const double thread_steps = static_cast<double>(repeats) * steps * teams[team].threads;
          const double thread_seconds = wall[key] * teams[team].threads;
          std::printf("| %s | %zu | %s | %s | %.2f | %.1f %% | %s |\n", beds[b].scene.name.c_str(),
                      beds[b].sim->world().beads().size(), teams[team].label().c_str(), skins[c].label.c_str(),
                      thread_steps > 0 ? 1e6 * stage_sum[key].team_wait / thread_steps : 0.0,
                      thread_seconds > 0 ? 100 * stage_sum[key].team_wait / thread_seconds : 0.0,
                      trips_of(trip_ns, key).c_str());
        }
  }
  if (beds.size() > 1) {
    std::printf("\n| scene | beads | threads | skin mm | us per bead-step (median) | against %s: median of the rounds' ratios | the rounds' ratios |\n",
                beds[0].scene.name.c_str());
    std::printf("|---|---|---|---|---|---|---|\n");
    for (std::size_t team = 0; team < teams.size(); ++team)
      for (std::size_t c = 0; c < skins.size(); ++c)
        for (std::size_t b = 0; b < beds.size(); ++b) {
          const auto& mine = rate[Key{b, static_cast<int>(team), c}];
          const auto& first = rate[Key{0, static_cast<int>(team), c}];
          std::vector<double> ratios;
          std::string list;
          for (std::size_t r = 0; r < mine.size(); ++r) {
            ratios.push_back(first[r] / mine[r]);  // cost per bead-step, this scene over the first
            char buf[32];
            std::snprintf(buf, sizeof buf, "%s%.3f", list.empty() ? "" : " ", ratios.back());
            list += buf;
          }
          std::printf("| %s | %zu | %s | %s | %.4f | %.3f | %s |\n", beds[b].scene.name.c_str(),
                      beds[b].sim->world().beads().size(), teams[team].label().c_str(), skins[c].label.c_str(),
                      1e6 / median_of(mine),
                      median_of(ratios), list.c_str());
        }
  }
  print_speedups(beds, teams, skins, rate, trip_ns);
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  for (const Bed& bed : beds) {
    const World& w = bed.sim->world();
    const double n = static_cast<double>(w.beads().size());
    const WorldDiagnostics diag = w.diagnostics();
    if (beds.size() == 1) {
      std::printf("# peak RSS %.1f MiB (%.0f bytes per bead, whole process); contacts %lld bead, %lld wall; rebuilds %lld; %.2f revolutions\n",
                  ru.ru_maxrss / 1024.0, ru.ru_maxrss * 1024.0 / n, static_cast<long long>(diag.bead_contacts),
                  static_cast<long long>(diag.wall_contacts), static_cast<long long>(diag.rebuilds), bed.sim->revolutions());
      std::printf("# steps run as one pipelined sweep: %lld of %lld\n", static_cast<long long>(diag.pipelined_steps),
                  static_cast<long long>(w.step_count()));
      std::printf("# resident MiB (peak so far): built %.1f (%.1f), settled %.1f (%.1f), end %.1f (%.1f); candidates %zu bead pairs (%.2f per bead), %zu bead-wall (%zu of them flat patches)\n",
                  bed.rss_built, bed.peak_built, bed.rss_settled, bed.peak_settled, resident_mib(), peak_mib(),
                  w.bead_pairs().size(), w.bead_pairs().size() / n, w.wall_candidates().size(),
                  w.wall_candidates().flat_patches());
    } else {  // one process holds every bed: its growth over the setup, not a peak of its own
      std::printf("# %s: resident growth over its setup %.1f MiB (%.0f bytes per bead); contacts %lld bead, %lld wall; rebuilds %lld; %.2f revolutions; candidates %zu bead pairs (%.2f per bead), %zu bead-wall (%zu of them flat patches)\n",
                  bed.scene.name.c_str(), bed.rss_ready - bed.rss_before, (bed.rss_ready - bed.rss_before) * 1048576.0 / n,
                  static_cast<long long>(diag.bead_contacts), static_cast<long long>(diag.wall_contacts),
                  static_cast<long long>(diag.rebuilds), bed.sim->revolutions(), w.bead_pairs().size(),
                  w.bead_pairs().size() / n, w.wall_candidates().size(), w.wall_candidates().flat_patches());
    }
  }
  if (beds.size() > 1) std::printf("# peak RSS %.1f MiB, the whole process with every bed\n", ru.ru_maxrss / 1024.0);
  for (const Bed& bed : beds) {
    std::printf("# %s: each thread's share of the force stage's work at the end (learned from its speed):",
                bed.scene.name.c_str());
    for (const double share : bed.sim->world().thread_shares()) std::printf(" %.3f", share);
    std::printf("\n");
    const World& w = bed.sim->world();
    const CutTraffic cut = cut_traffic(w.bead_pairs(), w.thread_run_firsts());
    if (cut.team > 1)  // (bench/CutTraffic.hpp; bench/bench_lines prices a line)
      std::printf("# %s: the cut of its last team (%d threads), per step: %lld candidate pairs across (%lld touching), "
                  "%lld beads read from a run above (%lld lines), %lld beads summed from slots (%lld slot lines "
                  "written across); %lld lines each way\n",
                  bed.scene.name.c_str(), cut.team, static_cast<long long>(cut.cross_candidates),
                  static_cast<long long>(cut.cross_touching), static_cast<long long>(cut.far_beads),
                  static_cast<long long>(cut.far_lines), static_cast<long long>(cut.beads_in_slots),
                  static_cast<long long>(cut.slot_lines), static_cast<long long>(cut.lines()));
  }
  return 0;
}
}  // namespace

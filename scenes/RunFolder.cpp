#include "scenes/RunFolder.hpp"

#include "scenes/Simulation.hpp"
#include "scenes/SnapshotIO.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace tumble {

namespace fs = std::filesystem;

namespace {

class RunLog {
 public:
  RunLog(const std::string& path, std::function<void(const std::string&)> sink) : sink_(std::move(sink)) {
    out_.open(path, std::ios::app);
    if (!out_) throw std::runtime_error("cannot write the run log '" + path + "'");
  }
  void line(const std::string& s) {
    out_ << s << "\n";
    out_.flush();
    if (sink_) sink_(s);
  }

 private:
  std::ofstream out_;
  std::function<void(const std::string&)> sink_;
};

std::string snapshot_name(int k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "snap_%06d", k);
  return buf;
}

}  // namespace

RunOutcome run_scene(const Scene& scene, const RunOptions& options) {
  using clock = std::chrono::steady_clock;
  const auto t_start = clock::now();
  RunOutcome out;
  const fs::path dir(options.out_dir);
  std::error_code ec;
  fs::create_directories(dir / "snapshots", ec);
  if (ec) throw std::runtime_error("cannot create the output folder '" + (dir / "snapshots").string() + "': " + ec.message());
  if (scene.output.vtk) {
    fs::create_directories(dir / "vtk", ec);
    if (ec) throw std::runtime_error("cannot create '" + (dir / "vtk").string() + "': " + ec.message());
  }
  RunLog log((dir / "run.log").string(), options.log);

  Simulation sim(scene, options.threads);
  World& w = sim.world();
  {
    std::ostringstream s;
    s << scene.resolved_text << "\n# ---- derived by tumble " << TUMBLE_VERSION << "\n";
    s << "# time_step_s: " << sim.time_step().time_step_s << "\n# rayleigh_time_step_s: " << sim.time_step().rayleigh_s << "\n";
    for (std::size_t c = 0; c < scene.classes.size(); ++c) s << "# beads_" << scene.classes[c].name << ": " << sim.counts()[c] << "\n";
    s << "# drum_inner_diameter_m: " << scene.drum.inner_diameter_m << "\n# drum_depth_m: " << scene.drum.depth_m << "\n";
    write_file_atomic((dir / "scene.resolved.yaml").string(), s.str());
  }
  {
    std::ostringstream s;
    s << "scene " << scene.name << " (" << scene.file << "), tumble " << TUMBLE_VERSION << ", " << w.beads().size() << " beads";
    for (std::size_t c = 0; c < scene.classes.size(); ++c) s << ", " << sim.counts()[c] << " " << scene.classes[c].name;
    log.line(s.str());
    std::ostringstream t;
    t << "time step " << sim.time_step().time_step_s << " s (Rayleigh " << sim.time_step().rayleigh_s << " s, Hertz contact time "
      << sim.time_step().hertz_time_s << " s), skin " << scene.skin_m * 1e3 << " mm, threads " << omp_get_max_threads();
    log.line(t.str());
    for (const auto& warn : sim.time_step().warnings) log.line("warning: " + warn);
  }

  const std::string ts_path = (dir / "timeseries.csv").string();
  std::ofstream ts(ts_path);
  if (!ts) throw std::runtime_error("cannot write '" + ts_path + "'");
  ts << "time_s,rotation_time_s,revolutions,kinetic_energy_j,bead_contacts,wall_contacts,unlike_contact_share,"
        "max_overlap_ratio,beads,beads_lost,rebuilds\n";
  const auto write_timeseries = [&]() {
    const WorldDiagnostics d = w.diagnostics();
    char buf[512];
    std::snprintf(buf, sizeof buf, "%.9g,%.9g,%.9g,%.9g,%lld,%lld,%.6g,%.6g,%zu,%lld,%lld\n", w.time(), sim.rotation_time_s(),
                  sim.revolutions(), d.kinetic_energy_j, static_cast<long long>(d.bead_contacts),
                  static_cast<long long>(d.wall_contacts),
                  d.bead_contacts ? static_cast<double>(d.unlike_contacts) / d.bead_contacts : 0.0, d.max_overlap_ratio,
                  w.beads().size(), static_cast<long long>(d.beads_lost), static_cast<long long>(d.rebuilds));
    ts << buf;
    ts.flush();
    if (!ts) throw std::runtime_error("cannot write '" + ts_path + "' (disk full?)");
  };
  int snap_index = 0;
  const auto write_snap = [&]() {
    const Snapshot s = sim.snapshot(scene.output.contacts);
    const std::string name = snapshot_name(snap_index++);
    write_snapshot(s, (dir / "snapshots" / (name + ".txt")).string());
    if (scene.output.vtk) write_snapshot_vtk(s, (dir / "vtk" / (name + ".vtk")).string());
    ++out.snapshots;
  };

  // Progress, about once a second of wall time.
  auto last_report = clock::now();
  std::int64_t last_steps = 0;
  double end_time = 0;
  const auto report = [&](bool settling) {
    const auto now = clock::now();
    const double dt_wall = std::chrono::duration<double>(now - last_report).count();
    if (dt_wall < 1.0 || !options.progress) return;
    RunProgress p;
    p.time_s = w.time();
    p.rotation_time_s = sim.rotation_time_s();
    p.revolutions = sim.revolutions();
    p.settling = settling;
    p.end_time_s = end_time;
    p.steps_per_second = (w.step_count() - last_steps) / dt_wall;
    p.beads = w.beads().size();
    if (!settling && p.steps_per_second > 0) p.eta_s = (end_time - w.time()) / w.settings().time_step_s / p.steps_per_second;
    options.progress(p);
    last_report = now;
    last_steps = w.step_count();
  };
  const double ts_every = scene.output.timeseries_interval_s;
  double next_ts = 0;
  const auto fail = [&](const StepProblem& p) {
    out.ok = false;
    out.message = p.message;
    log.line("error: " + p.message);
    const std::string failed = (dir / ("failed_step_" + std::to_string(p.step) + ".txt")).string();
    write_snapshot(sim.snapshot(false), failed);
    log.line("the state of the failing step is in " + failed + "; the last good snapshot is " +
             (snap_index ? snapshot_name(snap_index - 1) : std::string("(none)")));
  };

  // Settling.
  write_timeseries();
  next_ts = ts_every;
  const double until = options.until_s;
  const auto settle = sim.settle([&]() {
    if (w.time() >= next_ts) { write_timeseries(); next_ts += ts_every; }
    report(true);
  });
  if (settle.problem) {
    fail(settle.problem);
  } else {
    std::ostringstream s;
    s << "settled at t = " << settle.time_s << " s, kinetic energy per bead " << settle.kinetic_energy_per_bead_j << " J"
      << (settle.converged ? "" : " (threshold not reached within settling.max_time_s)");
    log.line(s.str());
    end_time = sim.end_time_s();
    if (until >= 0) end_time = std::min(end_time, until);
    write_snap();
    const double snap_every = scene.output.snapshot_interval_s;
    double next_snap = sim.rotation_start_s() + snap_every;
    const double dt = w.settings().time_step_s;
    while (w.time() + 0.5 * dt < end_time) {
      const StepProblem p = w.step();
      if (p) { fail(p); break; }
      if (w.time() + 0.5 * dt >= next_ts) { write_timeseries(); next_ts += ts_every; }
      if (w.time() + 0.5 * dt >= next_snap) { write_snap(); next_snap += snap_every; }
      report(false);
    }
    if (out.ok && std::abs(w.time() - (next_snap - snap_every)) > 0.5 * dt) write_snap();  // the final state
  }
  const WorldDiagnostics d = w.diagnostics();
  for (auto id : w.lost_bead_ids()) log.line("bead " + std::to_string(id) + " left the drum and was removed");
  out.time_s = w.time();
  out.steps = w.step_count();
  out.beads_lost = d.beads_lost;
  out.wall_seconds = std::chrono::duration<double>(clock::now() - t_start).count();
  out.particle_steps_per_second = out.wall_seconds > 0 ? w.step_count() * static_cast<double>(w.beads().size()) / out.wall_seconds : 0;
  const StageTimes& st = w.stage_times();
  std::ostringstream s;
  s << (out.ok ? "finished" : "stopped") << " at t = " << w.time() << " s after " << w.step_count() << " steps, "
    << sim.revolutions() << " revolutions, " << out.snapshots << " snapshots, " << d.beads_lost << " beads lost, "
    << out.wall_seconds << " s wall, " << out.particle_steps_per_second / 1e6 << " M particle-steps/s; stages (s): integrate "
    << st.integrate << ", detect " << st.detect << ", forces " << st.forces << ", accumulate " << st.accumulate << ", observe "
    << st.observe;
  log.line(s.str());
  return out;
}

}  // namespace tumble

#include "scenes/RunFolder.hpp"

#include "scenes/Checkpoint.hpp"
#include "scenes/InputError.hpp"
#include "scenes/SceneReader.hpp"
#include "scenes/Simulation.hpp"
#include "scenes/SnapshotIO.hpp"

#include <fcntl.h>
#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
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

// Makes what was written to path durable (fsync through a second descriptor).
void sync_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_WRONLY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

RunOutcome run_impl(const Scene& scene, const RunOptions& options, const Checkpoint* resume, const std::string& resume_path);

}  // namespace

RunOutcome run_scene(const Scene& scene, const RunOptions& options) { return run_impl(scene, options, nullptr, ""); }

RunOutcome resume_run(const RunOptions& options, const std::string& scene_path) {
  const std::string path = checkpoint_to_resume(options.out_dir);
  const Checkpoint c = read_checkpoint(path);
  const Scene scene = read_scene(scene_path.empty() ? c.scene_file : scene_path);
  require_resumable(c, scene, path);
  return run_impl(scene, options, &c, path);
}

namespace {

RunOutcome run_impl(const Scene& scene, const RunOptions& options, const Checkpoint* resume, const std::string& resume_path) {
  using clock = std::chrono::steady_clock;
  const auto t_start = clock::now();
  RunOutcome out;
  out.resumed = resume != nullptr;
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
  if (resume) {
    try {
      sim.restore(resume->world, resume->rotation_started, resume->rotation_start_s);
    } catch (const std::invalid_argument& e) {
      throw InputError(resume_path, 0, "", std::string(e.what()) + " of scene " + scene.file);
    }
    std::ostringstream s;
    s << "resumed from " << resume_path << " at t = " << w.time() << " s, step " << w.step_count() << ", tumble "
      << TUMBLE_VERSION << ", threads " << omp_get_max_threads();
    log.line(s.str());
  } else {
    for (const char* name : {"checkpoint.bin", "checkpoint.prev.bin"})  // a fresh run: older checkpoints are stale
      if (fs::remove(dir / name, ec)) log.line(std::string("removed the previous run's ") + name);
    std::ostringstream s;
    s << scene.resolved_text << "\n# ---- derived by tumble " << TUMBLE_VERSION << "\n";
    s << "# time_step_s: " << sim.time_step().time_step_s << "\n# rayleigh_time_step_s: " << sim.time_step().rayleigh_s << "\n";
    for (std::size_t c = 0; c < scene.classes.size(); ++c) s << "# beads_" << scene.classes[c].name << ": " << sim.counts()[c] << "\n";
    s << "# drum_inner_diameter_m: " << scene.drum.inner_diameter_m << "\n# drum_depth_m: " << scene.drum.depth_m << "\n";
    // Bed volume over drum volume at the fill's packing (the ratio itself when one was given).
    double solid = 0;
    for (std::size_t c = 0; c < scene.classes.size(); ++c) {
      const double d = scene.classes[c].diameter_m, sp = scene.classes[c].diameter_spread;
      solid += sim.counts()[c] * M_PI / 6 * d * d * d * (1 + sp * sp);
    }
    const double r = 0.5 * scene.drum.inner_diameter_m;
    const double fill = scene.fill.ratio ? *scene.fill.ratio : solid / scene.fill.packing / (M_PI * r * r * scene.drum.depth_m);
    s << "# fill_ratio: " << fill << "\n# initial_state: "
      << (scene.fill.from_snapshot.empty() ? (scene.fill.initial == InitialState::Mixed ? "mixed" : "side_by_side")
                                           : "from_snapshot " + scene.fill.from_snapshot)
      << "\n";
    write_file_atomic((dir / "scene.resolved.yaml").string(), s.str());
  }
  if (!resume) {
    std::ostringstream s;
    s << "scene " << scene.name << " (" << scene.file << "), tumble " << TUMBLE_VERSION << ", " << w.beads().size() << " beads";
    for (std::size_t c = 0; c < scene.classes.size(); ++c) s << ", " << sim.counts()[c] << " " << scene.classes[c].name;
    log.line(s.str());
    std::ostringstream t;
    t << "time step " << sim.time_step().time_step_s << " s (Rayleigh " << sim.time_step().rayleigh_s << " s, Hertz contact time "
      << sim.time_step().hertz_time_s << " s), ";
    if (const PerBeadSkinSettings& p = scene.per_bead_skin; p.enabled)
      t << "per-bead skins " << p.min_m * 1e3 << " to " << p.max_m * 1e3 << " mm (lookahead " << p.lookahead_s * 1e3
        << " ms, walls " << p.wall_m * 1e3 << " mm)";
    else
      t << "skin " << scene.skin_m * 1e3 << " mm";
    t << ", threads " << omp_get_max_threads();
    log.line(t.str());
    for (const auto& warn : sim.warnings()) log.line("warning: " + warn);
  }

  const std::int64_t first_step = w.step_count();
  const std::string ts_path = (dir / "timeseries.csv").string();
  std::uint64_t ts_bytes = 0;
  std::ofstream ts;
  if (resume) {
    // Cut the rows written after the checkpoint: they are written again, identically.
    ts_bytes = resume->run.timeseries_bytes;
    const auto size = fs::file_size(ts_path, ec);
    if (ec || size < ts_bytes)
      throw InputError(ts_path, 0, "", "shorter (" + std::to_string(ec ? 0 : size) + " bytes) than at the checkpoint " +
                                           resume_path + " (" + std::to_string(ts_bytes) + " bytes): cannot resume");
    fs::resize_file(ts_path, ts_bytes, ec);
    if (ec) throw std::runtime_error("cannot cut '" + ts_path + "' back to the checkpoint: " + ec.message());
    ts.open(ts_path, std::ios::binary | std::ios::app);
  } else {
    ts.open(ts_path, std::ios::binary | std::ios::trunc);
  }
  if (!ts) throw std::runtime_error("cannot write '" + ts_path + "'");
  const auto ts_put = [&](const char* text) {
    ts << text;
    ts.flush();
    if (!ts) throw std::runtime_error("cannot write '" + ts_path + "' (disk full?)");
    ts_bytes += std::strlen(text);
  };
  if (!resume)
    ts_put("time_s,rotation_time_s,revolutions,kinetic_energy_j,bead_contacts,wall_contacts,unlike_contact_share,"
           "max_overlap_ratio,beads,beads_lost,rebuilds,contact_stability,time_step_s\n");
  bool stability_warned = false;
  const auto stability_text = [&](const ContactStability& st) {
    std::ostringstream s;
    s << "the stiffest contacts (bead " << st.bead_id << ") give a stability bound of " << st.bound
      << " (dt * omega_max / 2; at most 1 is stable for every contact mode): a time step of at most "
      << st.step_limit_s << " s, " << st.step_limit_s / sim.time_step().rayleigh_s
      << " of Rayleigh, would be; above it the stiffest beads may jitter and spin (docs/performance.md, \"The 113k bed\")"
      << (scene.time_step.stability_limit ? "" : "; time_step.stability_limit (1 for certain stability) cuts the step when this happens");
    return s.str();
  };
  const auto write_timeseries = [&]() {
    const WorldDiagnostics d = w.diagnostics();
    const std::optional<double>& limit = scene.time_step.stability_limit;
    if (!limit && d.stability.bound > 1 && !stability_warned) {  // with a limit, its cuts are logged instead
      stability_warned = true;
      log.line("warning: at t = " + std::to_string(w.time()) + " s " + stability_text(d.stability));
    }
    char buf[512];
    std::snprintf(buf, sizeof buf, "%.9g,%.9g,%.9g,%.9g,%lld,%lld,%.6g,%.6g,%zu,%lld,%lld,%.4g,%.9g\n", w.time(), sim.rotation_time_s(),
                  sim.revolutions(), d.kinetic_energy_j, static_cast<long long>(d.bead_contacts),
                  static_cast<long long>(d.wall_contacts),
                  d.bead_contacts ? static_cast<double>(d.unlike_contacts) / d.bead_contacts : 0.0, d.max_overlap_ratio,
                  w.beads().size(), static_cast<long long>(d.beads_lost), static_cast<long long>(d.rebuilds),
                  d.stability.bound, w.settings().time_step_s);
    ts_put(buf);
  };
  int snap_index = resume ? resume->run.snapshot_index : 0;
  if (resume) out.snapshots = resume->run.snapshots_written;
  const auto write_snap = [&]() {
    const Snapshot s = sim.snapshot(scene.output.contacts);
    const std::string name = snapshot_name(snap_index++);
    write_snapshot(s, (dir / "snapshots" / (name + ".txt")).string());
    if (scene.output.vtk) write_snapshot_vtk(s, (dir / "vtk" / (name + ".vtk")).string());
    ++out.snapshots;
  };

  // Progress, about once a second of wall time.
  auto last_report = clock::now();
  std::int64_t last_steps = w.step_count();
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
  const double snap_every = scene.output.snapshot_interval_s;
  // The step in use: the stability limit may cut it between steps.
  const auto dt = [&w] { return w.settings().time_step_s; };
  std::size_t cuts_logged = 0;
  const auto log_cuts = [&]() {
    const auto& cuts = sim.time_step().cuts;
    for (; cuts_logged < cuts.size(); ++cuts_logged) {
      const TimeStepCut& c = cuts[cuts_logged];
      std::ostringstream s;
      s << "time step cut at t = " << c.time_s << " s from " << c.from_s << " to " << c.to_s << " s ("
        << c.to_s / sim.time_step().rayleigh_s << " of Rayleigh): the stability bound was " << c.bound
        << " (bead " << c.bead_id << "), above time_step.stability_limit " << *scene.time_step.stability_limit;
      log.line(s.str());
    }
  };
  const double until = options.until_s;
  const auto run_end = [&]() {
    const double e = sim.end_time_s();
    return until >= 0 ? std::min(e, until) : e;
  };
  double next_ts = resume ? resume->run.next_timeseries_s : 0;
  double next_snap = resume ? resume->run.next_snapshot_s : 0;
  const std::optional<double> ck_every = scene.output.checkpoint_interval_s;
  double next_ck = resume ? resume->run.next_checkpoint_s : (ck_every ? *ck_every : 0);
  const auto ck_wall_every = std::chrono::duration<double>(scene.output.checkpoint_wall_interval_s);
  auto last_ck_wall = clock::now();
  const auto checkpoint = [&]() {
    ts.flush();
    sync_file(ts_path);
    Checkpoint c;
    c.tumble_version = TUMBLE_VERSION;
    c.scene_hash = scene_hash(scene);
    c.scene_file = fs::absolute(scene.file, ec).string();
    c.world = w.export_state();
    c.rotation_started = sim.rotating();
    c.rotation_start_s = sim.rotation_start_s();
    c.run.snapshot_index = snap_index;
    c.run.snapshots_written = out.snapshots;
    c.run.next_timeseries_s = next_ts;
    c.run.next_snapshot_s = next_snap;
    c.run.next_checkpoint_s = next_ck;
    c.run.timeseries_bytes = ts_bytes;
    write_checkpoint(c, dir.string());
    ++out.checkpoints;
    last_ck_wall = clock::now();
  };
  const auto fail = [&](const StepProblem& p) {
    out.ok = false;
    out.message = p.message;
    log.line("error: " + p.message);
    log.line("at the failing step " + stability_text(w.contact_stability()));
    const std::string failed = (dir / ("failed_step_" + std::to_string(p.step) + ".txt")).string();
    write_snapshot(sim.snapshot(false), failed);
    log.line("the state of the failing step is in " + failed + "; the last good snapshot is " +
             (snap_index ? snapshot_name(snap_index - 1) : std::string("(none)")));
  };

  if (!resume) {
    write_timeseries();
    next_ts = ts_every;
  }
  if (sim.rotating()) end_time = run_end();
  // One step per pass, settling first; checkpoints only between passes, so a resumed run
  // takes exactly the steps (and writes exactly the rows and snapshots) the uninterrupted one does.
  while (true) {
    if (!sim.rotating()) {
      const Simulation::SettleStep r = sim.settle_step();
      log_cuts();
      if (r.stepped) {
        if (w.time() >= next_ts) { write_timeseries(); next_ts += ts_every; }
        report(true);
      }
      if (r.result.problem) { fail(r.result.problem); break; }
      if (r.done) {
        std::ostringstream s;
        s << "settled at t = " << r.result.time_s << " s, kinetic energy per bead " << r.result.kinetic_energy_per_bead_j << " J"
          << (r.result.converged ? "" : " (threshold not reached within settling.max_time_s)");
        log.line(s.str());
        end_time = run_end();
        write_snap();
        next_snap = sim.rotation_start_s() + snap_every;
      }
    } else {
      if (!(w.time() + 0.5 * dt() < end_time)) break;
      const StepProblem p = sim.rotate_step();
      log_cuts();
      if (p) { fail(p); break; }
      if (w.time() + 0.5 * dt() >= next_ts) { write_timeseries(); next_ts += ts_every; }
      if (w.time() + 0.5 * dt() >= next_snap) { write_snap(); next_snap += snap_every; }
      report(false);
    }
    if (options.stop && options.stop->load(std::memory_order_relaxed)) {
      out.stopped_by_signal = options.stop->load();
      checkpoint();
      log.line("stopped by signal " + std::to_string(out.stopped_by_signal) + " at t = " + std::to_string(w.time()) +
               " s, step " + std::to_string(w.step_count()) + "; checkpoint written, continue with: tumble run --resume " +
               dir.string());
      break;
    }
    if (ck_every && w.time() + 0.5 * dt() >= next_ck) {
      while (w.time() + 0.5 * dt() >= next_ck) next_ck += *ck_every;
      checkpoint();
    } else if (clock::now() - last_ck_wall >= ck_wall_every) {
      checkpoint();
    }
  }
  if (out.ok && !out.stopped_by_signal) {
    if (std::abs(w.time() - (next_snap - snap_every)) > 0.5 * dt()) write_snap();  // the final state
    checkpoint();
  }
  const WorldDiagnostics d = w.diagnostics();
  for (auto id : w.lost_bead_ids()) log.line("bead " + std::to_string(id) + " left the drum and was removed");
  out.time_s = w.time();
  out.steps = w.step_count();
  out.beads_lost = d.beads_lost;
  out.wall_seconds = std::chrono::duration<double>(clock::now() - t_start).count();
  out.particle_steps_per_second = out.wall_seconds > 0 ? (w.step_count() - first_step) * static_cast<double>(w.beads().size()) / out.wall_seconds : 0;
  const StageTimes& st = w.stage_times();
  std::ostringstream s;
  s << (out.ok && !out.stopped_by_signal ? "finished" : "stopped") << " at t = " << w.time() << " s after " << w.step_count()
    << " steps, " << sim.revolutions() << " revolutions, " << out.snapshots << " snapshots, " << out.checkpoints
    << " checkpoints, " << d.beads_lost << " beads lost, " << out.wall_seconds << " s wall, "
    << out.particle_steps_per_second / 1e6 << " M particle-steps/s; stages (s): integrate " << st.integrate << ", detect "
    << st.detect << ", forces " << st.forces << ", accumulate " << st.accumulate << ", observe " << st.observe
    << "; threads waiting on each other " << st.team_wait << " thread-s";
  log.line(s.str());
  return out;
}

}  // namespace

}  // namespace tumble

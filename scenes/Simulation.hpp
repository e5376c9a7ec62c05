#pragma once
// A scene made into a running simulation: the World with its drum bodies and beads, the
// time step, settling, and snapshots. The library API that tumble run, tests and later
// drivers (sweeps, diagnosis) call in-process.
#include "engine/World.hpp"
#include "scenes/SceneSettings.hpp"
#include "scenes/Snapshot.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace tumble {

// A cut of the time step by the stability limit (time_step.stability_limit).
struct TimeStepCut {
  double time_s = 0;        // s, simulated time of the cut
  double from_s = 0;        // s, the step before
  double to_s = 0;          // s, the step after
  double bound = 0;         // 1, contact_stability().bound that triggered it (at the old step)
  std::int64_t bead_id = -1;  // the bead with the stiffest contacts
};

struct TimeStepChoice {
  double time_step_s = 0;      // s, used now (cuts included)
  double rayleigh_s = 0;       // s, Rayleigh time step of the smallest bead
  double hertz_time_s = 0;     // s, Hertz contact time at the largest expected impact speed
  std::vector<std::string> warnings;
  std::vector<TimeStepCut> cuts;  // in this process (a resumed run starts with the checkpoint's step)
};

// Throws InputError when a fixed step exceeds the Rayleigh bound and force is not set.
TimeStepChoice choose_time_step(const Scene& scene);

class Simulation {
 public:
  // threads < 0: the scene's setting.
  explicit Simulation(const Scene& scene, int threads = -1);

  World& world() { return *world_; }
  const World& world() const { return *world_; }
  const Scene& scene() const { return scene_; }
  const TimeStepChoice& time_step() const { return dt_; }
  // Every warning of the set-up, in one list (tumble run logs them): the time step's
  // (time_step().warnings, first), then what the scene's bodies made the engine do other than
  // asked: a baffle that is not a closed convex polyhedron is taken as the convex hull of its
  // vertices, through Bullet's GJK/EPA at every step.
  const std::vector<std::string>& warnings() const { return warnings_; }
  const std::vector<std::int64_t>& counts() const { return counts_; }

  // Settling: steps with the drum at rest until the mean kinetic energy per bead falls below
  // the threshold (after the minimum time) or the maximum time is reached; then starts the
  // rotation. on_step is called after every step; a problem stops it and is returned.
  struct SettleResult {
    double time_s = 0;
    double kinetic_energy_per_bead_j = 0;
    bool converged = false;
    StepProblem problem;
  };
  SettleResult settle(const std::function<void()>& on_step = {});
  // One step of settle(), for drivers that stop between steps (checkpoints): steps unless the
  // maximum time is reached, checks the threshold, and starts the rotation when done. A
  // driver that calls it until done gets the state settle() gives.
  struct SettleStep {
    bool stepped = false;  // a step was taken
    bool done = false;     // settling ended; the rotation has started
    SettleResult result;   // when done (or a problem)
  };
  SettleStep settle_step();
  void start_rotation();  // at the current time (settle() calls it)
  // One step of the rotating drum (after settling), with the step's stability check.
  StepProblem rotate_step();
  // The stability limit (time_step.stability_limit): every 0.01 s of simulated time, cuts the
  // step to 0.9 limit / bound of itself when the bound is above the limit. Returns whether
  // it cut. settle_step() and rotate_step() call it; without a limit it does nothing.
  bool apply_stability_limit();

  bool rotating() const { return rotation_started_; }
  double rotation_start_s() const { return rotation_start_s_; }
  double rotation_time_s() const { return rotation_started_ ? world_->time() - rotation_start_s_ : 0.0; }
  double revolutions() const { return world_->drum_motion().revolutions(world_->time()); }
  // Simulated time (since the run started) at which the scene's duration ends; needs the rotation started.
  double end_time_s() const;

  Snapshot snapshot(bool with_contacts = true) const;

  // Puts the simulation back into a saved state (a checkpoint of the same scene): the
  // world's state and the rotation state. Throws std::invalid_argument for a state that does
  // not fit this world.
  void restore(const WorldState& state, bool rotation_started, double rotation_start_s);

 private:
  Scene scene_;
  TimeStepChoice dt_;
  std::vector<std::string> warnings_;
  std::vector<std::int64_t> counts_;
  std::unique_ptr<World> world_;
  Eigen::Vector3d full_gravity_{0.0, -9.81, 0.0};  // m/s^2, the World's gravity after settling
  bool rotation_started_ = false;
  double rotation_start_s_ = 0;
};

}  // namespace tumble

#pragma once
// The simulated world: beads, kinematic wall bodies, the contact table, and the step.
//
// One step (velocity Verlet, double precision) is a list of named stages, each callable alone:
//   integrate_positions      v += F/m dt/2, x += v dt  (and the same for spin)
//   move_kinematic_bodies    t += dt; wall transforms from the prescribed drum motion
//   detect                   rebuild the candidate lists through Bullet when the skin is used up
//                            (the two largest moves add up to the skin: engine/LargestMoves.hpp)
//   update_contacts_and_forces  contact geometry, laws, history; each bead's total force, its
//                            pairs' second sides summed in pair order as the sweep meets them
//   accumulate_forces        the same sum for the beads near a cut between threads' runs, from
//                            their slots (same result for any thread count; engine/SecondSideSink.hpp)
//   integrate_velocities     v += F/m dt/2 (and spin)
//   observe                  NaN, overlap and escape checks; lost beads removed
// Velocity-dependent laws see the half-step velocities.
// step() runs a step that builds no lists as one pipelined sweep over the beads (the drift a
// slab ahead of the force stage, the closing kick right behind it; run_stages_of_step), with
// the same operations per bead as the stages called one by one: the same bits.
#include "contact/Material.hpp"
#include "contact/PairTable.hpp"
#include "engine/BeadState.hpp"
#include "engine/BulletContactFinder.hpp"
#include "engine/ContactLists.hpp"
#include "engine/ContactStability.hpp"
#include "engine/DrumMotion.hpp"
#include "engine/LargestMoves.hpp"
#include "engine/ThreadRuns.hpp"
#include "engine/VerletKicks.hpp"
#include "engine/WallBatch.hpp"
#include "engine/PackedPosition.hpp"
#include "engine/RunFlags.hpp"
#include "engine/WorldSettings.hpp"
#include "engine/WorldState.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace tumble {

struct WallBody {
  std::string name;
  int material = 0;         // index into the world's materials
  bool peripheral = false;  // the drum's peripheral wall: its first contacts are recorded
  WallShape shape = WallShape::TriangleMesh;
};

// What went wrong in a step, with the bead and the step, and a hint.
struct StepProblem {
  enum class Kind { None, NotANumber, ExcessiveOverlap };
  Kind kind = Kind::None;
  std::int64_t step = 0;
  std::int64_t bead_id = -1;
  double value = 0;  // the overlap ratio, for ExcessiveOverlap
  std::string message;
  explicit operator bool() const { return kind != Kind::None; }
};

struct WorldDiagnostics {
  double kinetic_energy_j = 0;      // translational + rotational, J
  std::int64_t bead_contacts = 0;   // touching bead pairs
  std::int64_t wall_contacts = 0;   // touching bead-wall pairs
  std::int64_t unlike_contacts = 0; // touching bead pairs of different classes
  double max_overlap_ratio = 0;     // largest overlap over the smaller diameter, last step
  std::int64_t beads_lost = 0;      // removed since the start
  std::int64_t rebuilds = 0;        // candidate-list rebuilds since the start
  std::int64_t pipelined_steps = 0; // steps run as one pipelined sweep since the start (World.hpp)
  ContactStability stability;       // the step against the stiffest contacts (ContactStability.hpp)
};

struct StageTimes {  // s, wall clock, accumulated
  double integrate = 0, detect = 0, forces = 0, accumulate = 0, observe = 0;
  // Thread-seconds that a team's threads spent waiting on each other in the steps that built no
  // lists (the drift's barrier, the slots' writers, the region's end), summed over the team; 0
  // on one thread. Inside the stages above, not beside them.
  double team_wait = 0;
  // The steps that built lists, each whole (its drift, the build, its forces and kicks): also
  // inside the stages above. On 2 threads these steps scale worse than the others (drum100:
  // 1.33x against 1.68x with the CPUs apart, 22 December), so their share is shown apart.
  double building = 0;
};

class World {
 public:
  World(const WorldSettings& settings, std::vector<Material> materials, PairTable pairs);
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  int add_wall(const WallBody& body, const TriangleMesh& mesh);
  void add_bead(const BeadSpec& bead);
  void set_drum_motion(const DrumMotion& motion);

  // Advances one step; returns a problem if the state became invalid (the state is then
  // that of the failing step; callers keep the last good snapshot).
  //
  // Threads: a World built with WorldSettings::threads > 0 runs every stage on that many,
  // whichever thread calls it (step() and the stages set the calling thread's OpenMP team size
  // to it first). So a driver may step several worlds at once, each from a thread of its own,
  // and each keeps the count it was built with. With threads = 0 the caller's OpenMP setting
  // (omp_set_num_threads, OMP_NUM_THREADS) decides, as the benchmarks and tests use it.
  StepProblem step();

  // The stages, in order (see the top of this file).
  void integrate_positions();
  void move_kinematic_bodies();
  void detect();
  void update_contacts_and_forces();
  void accumulate_forces();
  void integrate_velocities();
  StepProblem observe();

  const BeadState& beads() const { return beads_; }
  const WorldSettings& settings() const { return settings_; }
  const std::vector<Material>& materials() const { return materials_; }
  const DrumMotion& drum_motion() const { return motion_; }
  double time() const { return time_; }
  std::int64_t step_count() const { return step_; }
  double drum_angle() const { return motion_.angle(time_); }
  double drum_omega() const { return motion_.omega(time_); }
  WorldDiagnostics diagnostics() const;  // computes kinetic energy (serial, deterministic)
  // The step against the stiffness of the present contacts (one pass over the contact lists;
  // ContactStability.hpp). Part of diagnostics().
  ContactStability contact_stability() const;
  const StageTimes& stage_times() const { return times_; }
  // Each thread's share of the force stage's counted work at the next cut (ThreadRuns).
  const std::vector<double>& thread_shares() const { return runs_.shares(); }
  // The cut in force: each thread's first bead, then the bead count (so a team of t threads
  // gives t + 1 entries; empty before the first cut or after the lists changed).
  std::vector<std::size_t> thread_run_firsts() const;
  std::vector<std::pair<std::int64_t, std::int64_t>> touching_bead_pairs() const;  // by id
  const BeadPairList& bead_pairs() const { return pairs_; }
  const WallCandidateList& wall_candidates() const { return walls_; }
  const std::vector<std::int64_t>& lost_bead_ids() const { return lost_ids_; }
  const std::vector<WallBody>& wall_bodies() const { return wall_bodies_; }
  // Whether a hull body's per-step contacts are the exact closest point (BulletContactFinder).
  bool wall_exact_hull(int body) const;
  // Gravity may change between steps (a settling ramp); m/s^2.
  void set_gravity(const Eigen::Vector3d& g) { settings_.gravity_m_s2 = g; }
  // The time step may change between steps (Simulation cuts it to keep contact_stability
  // below a limit); s, > 0. Each step stays a velocity-Verlet step of its own length.
  void set_time_step(double dt_s);
  // The Verlet skin may change between steps (a driver tuning it for a bed, bench_engine's
  // --skins-mm); m, > 0. The lists are rebuilt at the next step; the contacts do not change.
  void set_skin(double skin_m);
  // Per-bead skins on or off (engine/BeadSkins.hpp), between steps like set_skin; the lists
  // are rebuilt at the next step; the contacts do not change. Throws on a setting out of range.
  void set_per_bead_skin(const PerBeadSkinSettings& skins);
  // The force stage's partner prefetch on or off (engine/PartnerPrefetch.hpp); speed only.
  void set_prefetch_partners(bool on) { settings_.prefetch_partners = on; }
  // The second sides summed in the sweep, or all in their slots (engine/SecondSideSink.hpp);
  // the same bits either way.
  void set_second_sides_in_sweep(bool on) { settings_.second_sides_in_sweep = on; }
  // The pipelined sweep on or off (WorldSettings::pipelined_sweep); the same bits either way.
  void set_pipelined_sweep(bool on) {
    settings_.pipelined_sweep = on;
    next_moves_known_ = false;  // (found, or not, under the other setting)
  }
  // Zeroes the history (tangential and rolling springs) of every bead-wall contact; the
  // contacts stay, and build their springs anew from the next step.
  void forget_wall_histories();

  // How often the engine sorts the beads by grid cell (WorldSettings::reorder_every_rebuilds):
  // at every this many list builds, counted from the first; 0 = never. Between steps, for a
  // driver or a benchmark; changes only the order of sums. Throws on a negative count.
  void set_reorder_every_rebuilds(int every);

  // Reorders the beads in memory (bead order[k] becomes bead k; ids stay) and remaps every
  // contact and its history. The engine does this itself by grid cell (settings); public for
  // benchmarks that measure what memory order costs.
  void reorder_beads(const std::vector<int>& order);
  // The beads' order by cell of the contact search's grid (CellGridPairFinder::cell_order),
  // ties by index: the order the grid scans them, so its rows are runs of consecutive beads.
  std::vector<int> cell_order() const;

  // Checkpoints: the full dynamic state. import_state needs a World built the same way
  // (same materials, walls and settings); it throws std::invalid_argument otherwise.
  WorldState export_state() const;
  void import_state(const WorldState& state);

 private:
  // Material-pair part of the contact constants (radius and mass are per contact).
  const ContactConstants& coefficients(int mat_a, int mat_b) const {
    return coeff_[static_cast<std::size_t>(mat_a) * materials_.size() + mat_b];
  }
  bool skin_used_up() const;
  // The same with the moves since the last build known (nullptr: found here, in a region).
  bool skin_used_up(const LargestMoves* known) const;
  bool outside_drum(const Eigen::Vector3d& x, double radius) const;
  // Takes the finder's candidates (scratch_pairs_, scratch_walls_) as the contact lists,
  // carrying the history over.
  void adopt_found_lists();
  // The stages of one step (step()): in one parallel region unless the step builds its lists.
  void run_stages_of_step();
  // The calling thread's OpenMP team size set to settings_.threads when that is > 0 (step()).
  void use_own_thread_count() const;
  // Each per-bead stage as run by thread me of a team of team threads (its run of beads,
  // runs_); the stage functions above call them in a region of their own, run_stages_of_step()
  // in one region for the whole step.
  // centres: where to write the force stage's copy of the new centres (nullptr: nowhere).
  // t_end: the time at the step's end, s (the drum's frame of the move check).
  LargestMoves integrate_positions_run(int me, int team, PackedPosition* centres, double t_end);
  void adopt_moves(const LargestMoves& moves);  // the team's two largest moves, for detect()
  void prepare_force_stage(int threads);        // per-thread scratch and the centres' copy sized
  // Returns the largest overlap ratio. centres_copied: the team wrote packed_ for the present
  // centres and passed a barrier since (else it copies them and holds a barrier).
  // The pipelined sweep of thread me's run (run_stages_of_step): first its head (its beads
  // that the pairs of the threads below read) is drifted, then before each block's pairs the
  // beads up to the block's reach (find_block_reach), and right after each bead's sum, if it
  // is complete (not in slots), its closing kick. One pass over the beads where the stages
  // one by one make three (in a bed larger than the caches, three reads from memory).
  struct SweepPipeline {
    std::uint64_t token = 0;     // the step's, for heads_drifted_
    double waited = 0;           // s, waiting for the heads of the threads above
    VelocityChecks checks;       // the closing kicks' (ClosingKick)
    LargestMoves next_moves;     // ... and the next step's move check
  };
  // pipe: the pipelined sweep's drift and closing kick in the force stage (nullptr: neither).
  // heads_token: the step's token for heads_summed_, raised once the run's head is summed (0:
  // not raised, outside a step's region).
  double forces_run(int me, int team, bool centres_copied, SweepPipeline* pipe = nullptr, std::uint64_t heads_token = 0);
  template <class Rolling, class Cohesion>
  double forces_run_with(const Rolling& rolling, const Cohesion& cohesion, int me, int team, bool centres_copied,
                         SweepPipeline* pipe, std::uint64_t heads_token);
  // Thread t's head: its run's first beads, those that pairs of the runs below can reach
  // (below the reach of the block before the run; empty for the first run). Its beads in slots
  // lie there when the second sides are summed in the sweep.
  std::pair<std::size_t, std::size_t> run_head(int t, int team) const;
  // One past the farthest second bead of the pairs of blocks [0, block] (blocks of kForceBlock
  // beads; a prefix maximum, found once per list build): the drift must have reached it before
  // the force stage evaluates that block's pairs.
  void find_block_reach();
  void accumulate_run(int me, int team);
  // The sums of beads [first, last) whose second sides are in their slots (the others skipped).
  void sum_slots(std::size_t first, std::size_t last);
  // The closing kick of thread me's run (integrate_velocities_run: every bead, or those whose
  // sums were complete after the force stage) or of beads [first, last) (kick_beads: also those
  // summed from their slots, finish_beads_in_slots).
  enum class KickBeads { All, SumsComplete, InSlots };
  // next_moves: where the next step's move check goes (VerletKicks.hpp, ClosingKick).
  VelocityChecks integrate_velocities_run(int me, int team, LargestMoves& next_moves, KickBeads which = KickBeads::All);
  VelocityChecks kick_beads(std::size_t first, std::size_t last, KickBeads which, LargestMoves& next_moves);
  // Beads [first, last) in slots summed and kicked by thread me (its seconds): a run's own, or
  // the run above's head (run_stages_of_step).
  VelocityChecks finish_beads_in_slots(int me, std::size_t first, std::size_t last, LargestMoves& next_moves);
  ClosingKick closing_kick();  // for the beads' present state, lists and drum
  void adopt_next_moves(const LargestMoves& next);  // the team's, merged: next_moves_
  // Whether the beads' moves can be measured: the lists have build positions (and skins).
  bool moves_measurable() const;
  bool predicts_next_moves() const;  // the closing kicks find the next step's move check
  void adopt_checks(const VelocityChecks& checks);
  // Cuts runs_ for a team of threads, unless it is cut for them and the present lists.
  void cut_thread_runs(int threads);
  // Bead i's wall contacts found and queued for the laws (engine/WallBatch.hpp); returns the
  // largest overlap over the diameter.
  double queue_wall_contacts(const Eigen::Vector3d& wall_spin, std::size_t i, WallLawQueue& queue);
  void remove_lost_beads(const std::vector<std::uint8_t>& keep);

  WorldSettings settings_;
  std::vector<Material> materials_;
  PairTable pair_table_;
  std::vector<ContactConstants> coeff_;
  BeadState beads_;
  std::vector<WallBody> wall_bodies_;
  std::unique_ptr<BulletContactFinder> finder_;
  DrumMotion motion_;
  BeadPairList pairs_;
  WallCandidateList walls_;
  std::vector<std::pair<int, int>> scratch_pairs_;  // rebuild buffers, reused
  WallCandidates scratch_walls_;
  std::vector<Eigen::Vector3d> x_at_build_;
  MoveFrame move_frame(double t) const;  // per-bead skins: the frame the moves are measured in at t
  double walls_skin() const;  // the gap kept to walls, m: the skin, or the per-bead mode's allowance
  std::vector<double> bead_skin_;  // per-bead skins: each bead's at the last build, m
  double angle_at_build_ = 0;
  LargestMoves moves_;            // the two largest moves since the last build ...
  bool moves_known_ = false;   // ... as found by the last integrate_positions()
  // The next step's move check, found by the last closing kick (ClosingKick), and whether it
  // holds: anything that changes the state, the lists, the step or the drum since forgets it.
  LargestMoves next_moves_;
  bool next_moves_known_ = false;
  std::vector<std::size_t> block_reach_;  // find_block_reach(), for these lists
  std::int64_t first_non_finite_ = std::numeric_limits<std::int64_t>::max();  // from integrate_velocities()
  bool any_outside_ = false;      // a bead left the drum (integrate_velocities())
  double max_wall_reach_ = 0;
  bool rebuild_needed_ = true;
  double time_ = 0;
  std::int64_t step_ = 0;
  double last_max_overlap_ = 0;
  std::int64_t rebuilds_ = 0;
  std::int64_t pipelined_steps_ = 0;
  std::vector<std::int64_t> lost_ids_;
  StageTimes times_;
  // Per thread, the force stage's block buffers (touching pairs of a block of beads and their
  // results on the first bead); they only grow.
  static constexpr std::size_t kForceBlock = 64;  // beads per block of the force stage
  struct alignas(64) ForceScratch {  // a cache line each: each thread writes its own at once
    std::vector<int> touching;
    std::vector<Eigen::Vector3d> force, torque;
    // A block's wall contacts queued for the laws, their forces and torques on the beads, and
    // per bead of the block one past its last one.
    WallLawQueue walls;
    std::vector<Eigen::Vector3d> wall_force, wall_torque;
    int wall_end[kForceBlock] = {};
    double seconds = 0;  // s, in its run's per-bead stages since the last cut of the runs
    // Its last force stage's run of beads [run_first, run_last), and one past the last of them
    // whose sums are in slots (run_first if none): the stages that finish those beads scan no
    // further (slots_end()).
    std::size_t run_first = 0, run_last = 0, slots_end = 0;
  };
  // The end of the beads [first, last) that thread me must look at for beads summed from
  // slots: its last force stage's slots_end when that stage had this run, else last.
  std::size_t slots_end(int me, std::size_t first, std::size_t last) const;
  std::vector<ForceScratch> force_scratch_;
  // Adds a per-bead stage's seconds in thread me's run to what the next cut learns from (the
  // drift, the force stage, the accumulation and the closing kick: every stage cut by runs_,
  // and the run above's beads in slots that a step's region finishes on this thread).
  void add_run_seconds(int me, double seconds);
  ThreadRuns runs_;  // each thread's beads in every per-bead stage, cut once per list build
  std::vector<double> run_seconds_;  // cut_thread_runs()'s scratch
  std::vector<LargestMoves> run_moves_;  // run_stages_of_step(): each thread's two largest moves
  // ... and each thread's results of a step's region, in lines of its own (thread 0 reads them
  // after the region: in one place, where four, a lock and the region's start moved between the
  // CPUs each step). Each is written whole by its thread at the end of its stages.
  struct alignas(64) StepResult {
    LargestMoves next_moves;  // its beads' next move check
    double worst = 0;         // its largest overlap ratio
    VelocityChecks checks;    // its closing kicks'
    double wait = 0, done = 0;  // s: its waits in the region, and when it was done
  };
  std::vector<StepResult> step_results_;
  RunFlags heads_drifted_;               // ... each thread's head drifted (SweepPipeline)
  RunFlags forces_done_;                 // ... each thread's force stage done, this step
  RunFlags heads_summed_;                // ... each thread's own sides of its head's beads summed
  // ... the step's token for forces_done_: a count of its own, not step_, which a restored
  // state can set back (a flag left from a later step must never read as raised).
  std::uint64_t stage_token_ = 0;
  std::vector<PackedPosition> packed_;  // centres and radii, copied at the start of the force stage
                                        // (or by the drift, in run_stages_of_step)
  std::vector<std::uint8_t> sums_in_slots_;  // per bead, set by the force stage: its second sides
                                            // are in its slots (engine/SecondSideSink.hpp)
};

}  // namespace tumble

#include "engine/World.hpp"

#include "engine/CellGridPairFinder.hpp"
#include "engine/LargestMoves.hpp"

#include "contact/EffectiveProperties.hpp"
#include "engine/PairBatch.hpp"
#include "engine/PartnerPrefetch.hpp"
#include "engine/SecondSideSink.hpp"

#include <omp.h>

#include <algorithm>
#include <utility>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <variant>

namespace tumble {

namespace {

constexpr double kSlotMatchCos = 0.7071;  // a wall contact keeps its history if its normal
                                          // turned less than 45 degrees since the last step

}  // namespace

World::World(const WorldSettings& settings, std::vector<Material> materials, PairTable pairs)
    : settings_(settings), materials_(std::move(materials)), pair_table_(std::move(pairs)),
      finder_(std::make_unique<BulletContactFinder>(settings.finder)) {
  validate(settings_);
  finder_->set_skin(walls_skin());
  if (pair_table_.materials() != materials_.size())
    throw std::invalid_argument("pair table size differs from the number of materials");
  const std::size_t nm = materials_.size();
  coeff_.resize(nm * nm);
  for (std::size_t a = 0; a < nm; ++a)
    for (std::size_t b = 0; b < nm; ++b) {
      ContactConstants& c = coeff_[a * nm + b];
      c.youngs_star = effective_youngs(materials_[a], materials_[b]);
      c.shear_star = effective_shear(materials_[a], materials_[b]);
      if (pair_table_.has(a, b)) {
        const PairProperties& p = pair_table_.get(a, b);
        c.beta = damping_beta(p.restitution);
        c.sliding_friction = p.sliding_friction;
        c.rolling_friction = p.rolling_friction;
      } else {
        c.beta = std::numeric_limits<double>::quiet_NaN();  // a pair the scene reader let through
      }
      c = with_stiffness_ratios(c);
    }
  pairs_.keeps_rolling_spring = keeps_rolling_spring_of(settings_.model.rolling);
  use_own_thread_count();
}

World::~World() = default;

void World::use_own_thread_count() const {
  // (The team size is the calling thread's own setting in OpenMP, so a world stepped from
  // another thread than the one that built it would otherwise take that thread's.)
  if (settings_.threads > 0 && omp_get_max_threads() != settings_.threads) omp_set_num_threads(settings_.threads);
}

World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

int World::add_wall(const WallBody& body, const TriangleMesh& mesh) {
  next_moves_known_ = false;  // (the next move check no longer holds)
  if (body.material < 0 || static_cast<std::size_t>(body.material) >= materials_.size())
    throw std::invalid_argument("wall '" + body.name + "': material index out of range");
  const int index = finder_->add_wall(mesh, body.shape);
  finder_->set_wall_transform(index, motion_.transform(time_));
  max_wall_reach_ = std::max(max_wall_reach_, finder_->wall_reach(index));
  wall_bodies_.push_back(body);
  rebuild_needed_ = true;
  return index;
}

bool World::wall_exact_hull(int body) const { return finder_->exact_hull(body); }

void World::add_bead(const BeadSpec& bead) {
  next_moves_known_ = false;  // (the next move check no longer holds)
  if (bead.material < 0 || static_cast<std::size_t>(bead.material) >= materials_.size())
    throw std::invalid_argument("bead " + std::to_string(bead.id) + ": material index out of range");
  if (!(bead.radius_m > 0) || !(bead.density_kg_m3 > 0))
    throw std::invalid_argument("bead " + std::to_string(bead.id) + ": radius and density must be > 0");
  beads_.add(bead);
  rebuild_needed_ = true;
}

void World::set_time_step(double dt_s) {
  next_moves_known_ = false;  // (the next move check no longer holds)
  if (!(dt_s > 0) || !std::isfinite(dt_s)) throw std::invalid_argument("time step must be finite and > 0");
  settings_.time_step_s = dt_s;
}

void World::set_skin(double skin_m) {
  next_moves_known_ = false;  // (the next move check no longer holds)
  if (!(skin_m > 0) || !std::isfinite(skin_m)) throw std::invalid_argument("skin must be finite and > 0");
  settings_.finder.skin_m = skin_m;
  finder_->set_skin(walls_skin());
  rebuild_needed_ = true;
}

void World::set_per_bead_skin(const PerBeadSkinSettings& skins) {
  next_moves_known_ = false;  // (the next move check no longer holds)
  validate(skins);
  settings_.per_bead_skin = skins;
  finder_->set_skin(walls_skin());
  rebuild_needed_ = true;
}

MoveFrame World::move_frame(double t) const {
  // Per-bead skins measure moves in the drum's frame (or the lab's): the rotation the drum has
  // turned through since the last build, at time t.
  if (!settings_.per_bead_skin.drum_frame) return MoveFrame{};
  return MoveFrame::turned(motion_.angle(t) - angle_at_build_);
}

double World::walls_skin() const {
  const PerBeadSkinSettings& p = settings_.per_bead_skin;
  return p.enabled ? p.wall_m : settings_.finder.skin_m;
}

void World::set_reorder_every_rebuilds(int every) {
  if (every < 0) throw std::invalid_argument("set_reorder_every_rebuilds: " + reorder_interval_error(every));
  settings_.reorder_every_rebuilds = every;
}

void World::forget_wall_histories() {
  for (auto& slots : walls_.slots)
    for (auto& slot : slots) slot.history = ContactHistory{};
}

void World::set_drum_motion(const DrumMotion& motion) {
  next_moves_known_ = false;  // (the next move check no longer holds)
  motion_ = motion;
  for (int b = 0; b < finder_->wall_count(); ++b) finder_->set_wall_transform(b, motion_.transform(time_));
}

StepProblem World::step() {
  use_own_thread_count();
  if (step_ == 0 && time_ == 0) {
    // F(0) for the first half kick.
    detect();
    update_contacts_and_forces();
    accumulate_forces();
  }
  run_stages_of_step();
  ++step_;
  return observe();
}

void World::run_stages_of_step() {
  // The stages of a step that builds no lists (most steps) run in one parallel region: the
  // same work per bead in the same order (the same bits) as the stage functions called one by
  // one, without opening a region per stage (3.1 us each on the 2-core development VM: 6 % of
  // drum100's 2-thread step, docs/performance.md). Whether the lists must be built is known
  // only after the drift; a step that builds them leaves the region there and runs detect()
  // and the later stages one by one.
  //
  // Under GCC's libgomp each OpenMP barrier costs a system call on the development VM (its last
  // thread to arrive wakes the others through a futex, 1.4-1.6 us there, even in a team of one;
  // bench/bench_sync.cpp; LLVM's libomp, which the default build links, spins instead, 0.84 us
  // on 2 threads), so the step holds as few as it can: the drum's new transform is set
  // before the region (the drift does not read it), every thread then merges the moves and
  // answers the move check itself (no single and its barrier), and a team of one runs the
  // same code outside any region (orphaned barriers return at once).
  //
  // A step whose move check the last closing kick has found (ClosingKick: the centres the
  // drift will give, before it runs) and which builds no lists runs pipelined: each thread
  // drifts its beads just ahead of its force stage's need and kicks each complete bead right
  // after its sum (SweepPipeline), without the barrier after the drift.
  const double t0 = omp_get_wtime();
  const int threads = omp_get_max_threads();
  const std::size_t n = beads_.size();
  cut_thread_runs(threads);
  prepare_force_stage(threads);
  if (run_moves_.size() < static_cast<std::size_t>(threads)) run_moves_.resize(threads);
  if (step_results_.size() < static_cast<std::size_t>(threads)) step_results_.resize(threads);
  const bool predicted = next_moves_known_;
  const LargestMoves next_moves = next_moves_;
  move_kinematic_bodies();  // (forgets them: the time moves on)
  const bool pipelined = predicted && settings_.pipelined_sweep && !rebuild_needed_ &&
                         block_reach_.size() == (n + kForceBlock - 1) / kForceBlock && !skin_used_up(&next_moves);
  if (pipelined) {
    moves_known_ = false;  // (as detect() leaves it)
    ++pipelined_steps_;
  }
  bool rebuild = false;
  forces_done_.reserve(threads);
  heads_drifted_.reserve(threads);
  heads_summed_.reserve(threads);
  const std::uint64_t token = ++stage_token_;  // this step's, for forces_done_, heads_drifted_ and heads_summed_
  const double t_decided = omp_get_wtime();
  double t_moved = t_decided, t_forces = t_decided, t_kicked = t_decided, t_accumulated = t_decided;  // thread 0's clock, s (the move check in t_moved)
  int team_size = 1;  // (the team the region got)
  const auto stages = [&](int me, int team) {
    // Its start, from the decision on this thread 0's clock: the region's fork, which reaches a
    // thread late when the CPUs are apart (1.1-1.6 us against 0.4, drum100, 22 December). It
    // counts for the cut, which so balances when the threads finish (ThreadRuns::learn).
    if (team > 1) add_run_seconds(me, std::max(0.0, omp_get_wtime() - t_decided));
    double waited = 0, worst = 0;
    VelocityChecks mine;
    LargestMoves next;
    if (pipelined) {
      SweepPipeline pipe;
      pipe.token = token;
      worst = forces_run(me, team, true, &pipe, token);
      forces_done_.raise(me, token);
      mine = pipe.checks;
      next = pipe.next_moves;
      waited = pipe.waited;
      if (me == 0) t_forces = t_kicked = omp_get_wtime();
    } else {
      // The drift also writes the force stage's copy of the centres, so that the barrier below
      // serves both (one barrier less per step).
      run_moves_[me] = integrate_positions_run(me, team, packed_.data(), time_);
      const double arrived = omp_get_wtime();  // (a team's waits: StageTimes::team_wait)
#pragma omp barrier
      waited = omp_get_wtime() - arrived;
      LargestMoves moves;  // every thread merges them, in the same order: the same answer
      for (int t = 0; t < team; ++t) moves.merge(run_moves_[t]);
      // (untracked moves, right after a build was asked for: skin_used_up answers yes at once)
      const bool build = rebuild_needed_ || skin_used_up(&moves);
      if (me == 0) {  // (read after the region only)
        rebuild = build;
        adopt_moves(moves);
        if (!build) moves_known_ = false;  // as detect() leaves it
        t_moved = omp_get_wtime();
      }
      if (build) return;
      worst = forces_run(me, team, true, nullptr, token);
      // No barrier: this thread's beads whose sums are complete (not in slots) are kicked at
      // once; those in slots wait for the slots' writers, the threads below (engine/RunFlags.hpp).
      // Neither kick writes a bead that a thread still in its force stage reads: a thread below
      // reads only this run's beads whose first partner lies below the run, which are in slots,
      // and this run reads none of those after its head is summed.
      forces_done_.raise(me, token);
      if (me == 0) t_forces = omp_get_wtime();
      mine = integrate_velocities_run(me, team, next, KickBeads::SumsComplete);
      if (me == 0) t_kicked = omp_get_wtime();
    }
    // The beads whose sums are in slots. Those of the run above's head are finished here, by the
    // thread whose force stage wrote their slots last, as soon as it and the threads below are
    // done and the run above has summed its own sides of them (heads_summed_): the run above
    // then ends with its force stage, and no thread waits for another's sums of slots. (When
    // its own run finished them, the upper thread waited for the lower one's force stage, then
    // summed and kicked them while the lower one waited for it: 4-5 us a step on drum100's
    // 2-thread step with the CPUs apart, 22 December.) A run's beads in slots beyond its head
    // (only when every second side goes to slots) are its own, after the threads below. The
    // head's beads are read by no thread once they are finished: the threads below are done,
    // and the run above reads a head bead only for the head's own pairs and wall contacts.
    const double kicked = omp_get_wtime();
    if (me + 1 < team) {
      forces_done_.wait_below(me, token);
      heads_summed_.wait_on(me + 1, token);
      waited += omp_get_wtime() - kicked;
      const auto [h0, h1] = run_head(me + 1, team);
      mine.merge(finish_beads_in_slots(me, h0, h1, next));
    }
    {
      const auto [first, last] = runs_.beads(me, team, beads_.size());
      const std::size_t own0 = std::max(first, run_head(me, team).second), own1 = slots_end(me, first, last);
      if (own0 < own1) {
        const double t = omp_get_wtime();
        forces_done_.wait_below(me, token);
        waited += omp_get_wtime() - t;
        mine.merge(finish_beads_in_slots(me, own0, own1, next));
      }
    }
    if (me == 0) t_accumulated = omp_get_wtime();
    // Its results in its own lines, written once; thread 0 merges them after the region.
    StepResult& result = step_results_[me];
    result.next_moves = next;
    result.worst = worst;
    result.checks = mine;
    result.wait = waited;
    result.done = omp_get_wtime();
    if (me == 0) team_size = team;
  };
  if (threads == 1) {
    stages(0, 1);
  } else {
#pragma omp parallel
    stages(omp_get_thread_num(), omp_get_num_threads());
  }
  times_.integrate += t_moved - t0;
  if (rebuild) {
    detect();
    update_contacts_and_forces();
    accumulate_forces();
    integrate_velocities();
    times_.building += omp_get_wtime() - t0;
    return;
  }
  const double t_end = omp_get_wtime();
  if (team_size > 1)  // each thread's waits, and its wait for the last one at the region's end
    for (int t = 0; t < team_size; ++t)
      times_.team_wait += step_results_[t].wait + std::max(0.0, t_end - step_results_[t].done);
  // The team's results merged in thread order (maxima, minima and "any": the same answer in any
  // order).
  double worst = 0;
  VelocityChecks checks;
  LargestMoves next;
  for (int t = 0; t < team_size; ++t) {
    const StepResult& r = step_results_[t];
    worst = std::max(worst, r.worst);
    checks.merge(r.checks);
    next.merge(r.next_moves);
  }
  last_max_overlap_ = worst;
  adopt_checks(checks);
  adopt_next_moves(next);
  // (The pipelined sweep's drift and closing kick count as its force stage.)
  times_.forces += t_forces - t_moved;
  times_.accumulate += t_accumulated - t_kicked;
  times_.integrate += (t_kicked - t_forces) + (t_end - t_accumulated);
}

LargestMoves World::integrate_positions_run(int me, int team, PackedPosition* centres, double t_end) {
  const std::size_t n = beads_.size();
  // The two largest moves since the last list build are found here, in the same pass (detect()).
  const bool track = x_at_build_.size() == n;
  LargestMoves moves;
  const double start = omp_get_wtime();
  const auto [first, last] = runs_.beads(me, team, n);
  const Drift drift(beads_, settings_.time_step_s, centres);
  const Eigen::Vector3d* x = beads_.x.data();
  if (track && settings_.per_bead_skin.enabled && bead_skin_.size() == n) {
    const MoveMeasure measure{x_at_build_.data(), bead_skin_.data(), move_frame(t_end)};
    for (std::size_t i = first; i < last; ++i) {
      drift(i);
      measure.add(i, x[i], moves);
    }
  } else if (track) {  // (a rebuild is due when per-bead skins lack)
    const MoveMeasure measure{x_at_build_.data(), nullptr, MoveFrame{}};
    for (std::size_t i = first; i < last; ++i) {
      drift(i);
      measure.add(i, x[i], moves);
    }
  } else {
    for (std::size_t i = first; i < last; ++i) drift(i);
  }
  add_run_seconds(me, omp_get_wtime() - start);
  return moves;
}

void World::add_run_seconds(int me, double seconds) {
  if (static_cast<std::size_t>(me) < force_scratch_.size()) force_scratch_[me].seconds += seconds;
}

void World::adopt_moves(const LargestMoves& moves) {
  moves_ = moves;
  moves_known_ = x_at_build_.size() == beads_.size();
}

void World::integrate_positions() {
  use_own_thread_count();
  next_moves_known_ = false;  // (the next move check no longer holds)
  const double t0 = omp_get_wtime();
  cut_thread_runs(omp_get_max_threads());
  LargestMoves moves;
#pragma omp parallel reduction(largest_moves : moves)
  moves = integrate_positions_run(omp_get_thread_num(), omp_get_num_threads(), nullptr,
                                  time_ + settings_.time_step_s);
  adopt_moves(moves);
  times_.integrate += omp_get_wtime() - t0;
}

void World::move_kinematic_bodies() {
  next_moves_known_ = false;  // (the next move check no longer holds)
  time_ += settings_.time_step_s;
  const Eigen::Isometry3d T = motion_.transform(time_);
  for (int b = 0; b < finder_->wall_count(); ++b) finder_->set_wall_transform(b, T);
}

bool World::skin_used_up() const { return skin_used_up(moves_known_ ? &moves_ : nullptr); }

bool World::skin_used_up(const LargestMoves* known) const {
  if (x_at_build_.size() != beads_.size()) return true;
  const bool per_bead = settings_.per_bead_skin.enabled;
  if (per_bead && bead_skin_.size() != beads_.size()) return true;  // just switched on
  // In the drum's frame (per-bead skins) the walls, which all turn with the drum, stay put.
  const bool drum_frame = per_bead && settings_.per_bead_skin.drum_frame;
  const double wall_move = drum_frame ? 0.0 : std::abs(drum_angle() - angle_at_build_) * max_wall_reach_;
  const double skin = walls_skin();  // with per-bead skins, the walls' allowance
  if (known) return per_bead ? known->exceeds_bead_skins(skin, wall_move) : known->exceeds(skin, wall_move);
  LargestMoves moves;
  const std::size_t n = beads_.size();
  if (per_bead) {
    const MoveFrame frame = move_frame(time_);
#pragma omp parallel for reduction(largest_moves : moves) schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      moves.add_excess(frame.move(beads_.x[i], x_at_build_[i]) - bead_skin_[i]);
    return moves.exceeds_bead_skins(skin, wall_move);
  }
#pragma omp parallel for reduction(largest_moves : moves) schedule(static)
  for (std::size_t i = 0; i < n; ++i) moves.add((beads_.x[i] - x_at_build_[i]).squaredNorm());
  return moves.exceeds(skin, wall_move);
}

void World::detect() {
  use_own_thread_count();
  const double t0 = omp_get_wtime();
  const bool rebuild = rebuild_needed_ || skin_used_up();
  moves_known_ = false;  // only the detect() right after integrate_positions() may use it
  if (rebuild) {
    const int every = settings_.reorder_every_rebuilds;
    if (every > 0 && rebuilds_ > 0 && rebuilds_ % every == 0) reorder_beads(cell_order());
    const bool per_bead = settings_.per_bead_skin.enabled;
    if (per_bead)
      assign_bead_skins(settings_.per_bead_skin, beads_.x, beads_.v,
                        settings_.per_bead_skin.drum_frame ? drum_omega() : 0.0, bead_skin_);
    finder_->rebuild(beads_.x, beads_.radius, scratch_pairs_, scratch_walls_, per_bead ? &bead_skin_ : nullptr);
    adopt_found_lists();
    x_at_build_ = beads_.x;
    angle_at_build_ = drum_angle();
    rebuild_needed_ = false;
    ++rebuilds_;
  }
  times_.detect += omp_get_wtime() - t0;
}

std::vector<int> World::cell_order() const {
  use_own_thread_count();
  return CellGridPairFinder::cell_order(beads_.x, beads_.radius, settings_.finder.skin_m);
}

void World::reorder_beads(const std::vector<int>& order) {
  use_own_thread_count();
  next_moves_known_ = false;  // (the next move check no longer holds)
  if (order.size() != beads_.size()) throw std::invalid_argument("reorder_beads: order has the wrong size");
  std::vector<int> map(order.size(), -1);  // old index -> new index
  for (std::size_t k = 0; k < order.size(); ++k) {
    const int old = order[k];
    if (old < 0 || static_cast<std::size_t>(old) >= order.size() || map[old] >= 0)
      throw std::invalid_argument("reorder_beads: order is not a permutation");
    map[old] = static_cast<int>(k);
  }
  beads_.permute(order);
  remap_beads(pairs_, map);
  remap_beads(walls_, map);
  finder_->permute_beads(order);
  x_at_build_.clear();     // the next detect() builds the lists anew ...
  rebuild_needed_ = true;  // ... as the per-bead CSR offsets are stale
}

void World::adopt_found_lists() {
  pairs_.rebuild(scratch_pairs_, beads_.size());
  walls_.rebuild(scratch_walls_, beads_.size());
  runs_.clear();  // the thread runs are cut anew for these lists
  find_block_reach();
  next_moves_known_ = false;  // (measured against the last build)
}

void World::update_contacts_and_forces() {
  use_own_thread_count();
  next_moves_known_ = false;  // (the next move check no longer holds)
  const double t0 = omp_get_wtime();
  const int threads = omp_get_max_threads();
  cut_thread_runs(threads);
  prepare_force_stage(threads);
  double worst = 0;
#pragma omp parallel reduction(max : worst)
  worst = forces_run(omp_get_thread_num(), omp_get_num_threads(), false);
  last_max_overlap_ = worst;
  times_.forces += omp_get_wtime() - t0;
}

void World::prepare_force_stage(int threads) {
  if (force_scratch_.size() < static_cast<std::size_t>(threads)) force_scratch_.resize(threads);
  packed_.resize(beads_.size());
  sums_in_slots_.resize(beads_.size());
}

double World::forces_run(int me, int team, bool centres_copied, SweepPipeline* pipe, std::uint64_t heads_token) {
  // The slot laws are chosen here, once per thread and step, so the loop has them inlined.
  return std::visit(
      [&](const auto& rolling, const auto& cohesion) {
        return forces_run_with(rolling, cohesion, me, team, centres_copied, pipe, heads_token);
      },
      settings_.model.rolling, settings_.model.cohesion);
}

void World::find_block_reach() {
  const std::size_t n = beads_.size(), blocks = (n + kForceBlock - 1) / kForceBlock;
  block_reach_.resize(blocks);
  std::size_t reach = 0;
  for (std::size_t block = 0; block < blocks; ++block) {
    const std::size_t i1 = std::min(n, (block + 1) * kForceBlock);
    for (std::size_t i = block * kForceBlock; i < i1; ++i)  // (a bead's last pair has its farthest partner)
      if (pairs_.first_start[i + 1] > pairs_.first_start[i])
        reach = std::max(reach, static_cast<std::size_t>(pairs_.pair[pairs_.first_start[i + 1] - 1].second) + 1);
    block_reach_[block] = std::max(reach, i1);
  }
}

void World::cut_thread_runs(int threads) {
  // Work per block of beads: its candidate pairs, its wall candidates (a mesh query and the
  // laws each, weighted 4) and its beads. Once per list build and team size (the work counts
  // change only with the lists). Stale lists of the right size give a fair cut too; without
  // lists the stages split the beads evenly. The threads' shares follow their speed in the
  // per-bead stages since the last cut (ThreadRuns::learn): the drift, the force stage, the
  // accumulation and the closing kick, each timed in its thread's run (add_run_seconds).
  const std::size_t n = beads_.size();
  if (runs_.valid_for(n, threads) || pairs_.first_start.size() != n + 1 || walls_.bead_start.size() != n + 1)
    return;
  if (force_scratch_.size() >= static_cast<std::size_t>(threads)) {
    run_seconds_.resize(static_cast<std::size_t>(threads));
    for (int t = 0; t < threads; ++t) run_seconds_[t] = std::exchange(force_scratch_[t].seconds, 0.0);
    runs_.learn(run_seconds_);
  }
  const auto work_before = [&](std::size_t block) {  // work of blocks [0, block)
    const std::size_t i = std::min(n, block * kForceBlock);
    return static_cast<double>(pairs_.first_start[i]) + 4.0 * walls_.bead_start[i] + static_cast<double>(i);
  };
  runs_.cut(n, kForceBlock, threads, work_before);
}

std::vector<std::size_t> World::thread_run_firsts() const {
  const std::size_t n = beads_.size();
  const int team = runs_.threads();
  std::vector<std::size_t> firsts;
  if (team == 0 || !runs_.valid_for(n, team)) return firsts;
  for (int t = 0; t < team; ++t) firsts.push_back(runs_.beads(t, team, n).first);
  firsts.push_back(n);
  return firsts;
}

template <class Rolling, class Cohesion>
double World::forces_run_with(const Rolling& rolling, const Cohesion& cohesion, int me, int team,
                              bool centres_copied, SweepPipeline* pipe, std::uint64_t heads_token) {
  // Each bead (thread me's run of blocks of beads) evaluates its own pairs (those where it is
  // the first bead, i < j) and its wall candidates, and sums them at once; the other side of
  // each pair is summed into the second bead as the sweep meets it, or, for a bead near a cut
  // between two threads' runs, in accumulate_forces (engine/SecondSideSink.hpp). Every sum
  // runs in a fixed order, so the result does not depend on the thread count. Called by every
  // thread of the team (it holds a barrier); returns the largest overlap over the smaller
  // diameter of thread me's contacts.
  const double dt = settings_.time_step_s;
  auto& b = beads_;
  const LawOptions& options = settings_.model.options;
  const Eigen::Vector3d wall_spin(0, 0, drum_omega());
  double worst = 0;
  const std::size_t n = b.size();
  const auto coefficients_of = [this](int mat_a, int mat_b) -> const ContactConstants& {
    return coefficients(mat_a, mat_b);
  };
  // Blocks of beads: their touching pairs are gathered first (a branch-free pass: the test is
  // unpredictable, and a mispredicted branch per candidate costs more than the test), then
  // evaluated kLanes at a time (engine/PairBatch.hpp), then summed per bead in pair order.
  ForceScratch& scratch = force_scratch_[me];
  PackedPosition* packed = packed_.data();
  const std::pair<int, int>* pair = pairs_.pair.data();
  const int* first_start = pairs_.first_start.data();
  const int* wall_start = walls_.bead_start.data();
  std::uint8_t* was_touching = pairs_.touching.data();
  // Each thread takes its run of blocks (engine/ThreadRuns.hpp; its partners stay mostly its
  // own, in cache). A team smaller than asked for cuts its own runs (a copy of the centres
  // made by the team under the old runs still holds every bead).
  if (!runs_.valid_for(n, team)) {
#pragma omp barrier
#pragma omp single
    cut_thread_runs(team);
  }
  if (!centres_copied) {  // (else the drift has done this)
    const auto [first, last] = runs_.beads(me, team, n);
    for (std::size_t i = first; i < last; ++i) {
      packed[i] = {b.x[i].x(), b.x[i].y(), b.x[i].z(), b.radius[i]};
      b.force[i].setZero();  // the second sides summed in the sweep start from zero
      b.torque[i].setZero();
    }
#pragma omp barrier
    // (every bead's record is written, and its force zeroed, before any block reads them)
  }
  // This thread's beads, or none: every bead's second sides to its slots.
  const auto [run_first, run_last] = settings_.second_sides_in_sweep ? runs_.beads(me, team, n)
                                                                     : std::pair<std::size_t, std::size_t>{0, 0};
  const SecondSideSink sink{b.force.data(), b.torque.data(), pairs_.first_partner.data(), static_cast<int>(run_first),
                            static_cast<int>(run_last)};
  std::uint8_t* in_slots = sums_in_slots_.data();
  const Eigen::Vector3d gravity = settings_.gravity_m_s2;
  const auto [first_block, last_block] = runs_.blocks(me);
  const double run_start = omp_get_wtime();
  const bool prefetch = settings_.prefetch_partners;
  const std::size_t run_begin = std::min(n, first_block * kForceBlock), run_end = std::min(n, last_block * kForceBlock);
  std::size_t slots_end = run_begin;  // one past its last bead in slots
  // The pipelined sweep (SweepPipeline): this run's head first, the beads that the pairs of the
  // runs below read (those below the reach of the block before the run; its beads in slots
  // among them), then the flag that lets those runs read them.
  const Drift drift(b, dt, packed);
  const ClosingKick close = closing_kick();
  // (Its counters and results in locals, kept in registers: through pipe, which the compiler
  // must assume the bead arrays' stores may change, every bead reloaded and stored them.)
  std::size_t drifted = run_begin;  // this run's beads [run_begin, drifted) are drifted
  bool above_waited = false;
  VelocityChecks checks;
  LargestMoves next_moves;
  const std::size_t head_end = run_head(me, team).second;
  if (pipe) {
    for (; drifted < head_end; ++drifted) drift(drifted);
    heads_drifted_.raise(me, pipe->token);
  }
  // Its head summed (heads_summed_): its own sides of its beads in slots, and the flags; raised
  // after the block that ends the head (the first block when the head is empty).
  bool head_summed = heads_token == 0;
  std::size_t fetched = first_block * kForceBlock;  // second beads' lines requested up to here
  for (std::size_t block = first_block; block < last_block; ++block) {
    const std::size_t i0 = block * kForceBlock, i1 = std::min(n, i0 + kForceBlock);
    const int k0 = first_start[i0], k1 = first_start[i1];
    // This block's and the next block's partners (the first block requests both), and the
    // pair that the next block's partners_reach reads.
    if (prefetch) {
      const std::size_t i2 = std::min(n, i1 + kForceBlock);
      prefetch_partners(b, packed, pairs_, sink, partners_reach(pairs_, i0, i2), fetched);
      prefetch_reach(pairs_, std::min(n, i2 + kForceBlock));
      prefetch_wall_slots(walls_, wall_start[i1], wall_start[i2]);
    }
    if (pipe) {  // every bead this block's pairs read, drifted (in other runs: their heads)
      const std::size_t reach = block_reach_[block];
      for (const std::size_t end = std::min(reach, run_end); drifted < end; ++drifted) drift(drifted);
      if (reach > run_end && !above_waited) {
        const double t = omp_get_wtime();
        heads_drifted_.wait_above(me, team, pipe->token);
        pipe->waited += omp_get_wtime() - t;
        above_waited = true;
      }
    }
    const std::size_t room = static_cast<std::size_t>(k1 - k0) + kLanes;
    if (scratch.touching.size() < room) {  // grows a few times, then never
      scratch.touching.resize(room + room / 4);
      scratch.force.resize(room + room / 4);
      scratch.torque.resize(room + room / 4);
    }
    int* touching = scratch.touching.data();
    int count = 0;
    for (int k = k0; k < k1; ++k) {
      const bool touch = spheres_overlap(packed[pair[k].first], packed[pair[k].second]);
      touching[count] = k;
      count += touch;
      // One compare (was touching, is not): branching on touch itself would mispredict often.
      if (was_touching[k] > static_cast<std::uint8_t>(touch)) [[unlikely]] {  // the contact broke: its history goes
        was_touching[k] = 0;
        pairs_.tangential_spring[k].setZero();
        if constexpr (keeps_rolling_spring<Rolling>) pairs_.rolling_spring[k].setZero();
      }
    }
    for (int q = 0; q < count; q += kLanes)
      worst = std::max(worst, evaluate_pair_batch(rolling, cohesion, options, dt, b, packed, pairs_, sink,
                                                  coefficients_of, touching + q, std::min(kLanes, count - q),
                                                  scratch.force.data() + q, scratch.torque.data() + q));
    // The block's wall contacts: found and queued bead by bead, then through the laws kLanes
    // at a time (engine/WallBatch.hpp).
    const std::size_t wall_room = WallCandidateList::kSlots * static_cast<std::size_t>(wall_start[i1] - wall_start[i0]);
    scratch.walls.clear(wall_room);
    if (scratch.wall_force.size() < wall_room) {  // grows a few times, then never
      scratch.wall_force.resize(wall_room + wall_room / 4);
      scratch.wall_torque.resize(wall_room + wall_room / 4);
    }
    for (std::size_t i = i0; i < i1; ++i) {
      if (wall_start[i] != wall_start[i + 1])  // (most beads have no wall candidate: no call, no frame)
        worst = std::max(worst, queue_wall_contacts(wall_spin, i, scratch.walls));
      scratch.wall_end[i - i0] = scratch.walls.size();
    }
    for (int w = 0; w < scratch.walls.size(); w += kLanes)
      evaluate_wall_batch(rolling, cohesion, options, dt, scratch.walls, w, std::min(kLanes, scratch.walls.size() - w),
                          scratch.wall_force.data() + w, scratch.wall_torque.data() + w);
    int q = 0, w = 0;
    for (std::size_t i = i0; i < i1; ++i) {
      Eigen::Vector3d f_i = Eigen::Vector3d::Zero(), t_i = Eigen::Vector3d::Zero();
      // Bead i's touching pairs: those among its candidates [first_start[i], first_start[i+1]).
      for (const int k_end = first_start[i + 1]; q < count && touching[q] < k_end; ++q) {
        f_i += scratch.force[q];
        t_i += scratch.torque[q];
      }
      for (const int w_end = scratch.wall_end[i - i0]; w < w_end; ++w) {  // then its wall contacts, in order
        f_i += scratch.wall_force[w];
        t_i += scratch.wall_torque[w];
      }
      // Its second sides: summed in b.force[i] and b.torque[i] by now, or in its slots.
      const bool direct = sink.direct(static_cast<int>(i));
      in_slots[i] = !direct;
      slots_end = direct ? slots_end : i + 1;
      if (direct) {
        b.force[i] = (f_i + b.force[i]) + b.mass[i] * gravity;
        b.torque[i] = t_i + b.torque[i];
      } else {
        b.force[i] = f_i;  // completed in accumulate_forces
        b.torque[i] = t_i;
      }
    }
    if (pipe)  // the closing kicks of the block's complete beads: no later pair reads them
      for (std::size_t i = i0; i < i1; ++i)
        if (!in_slots[i]) close(i, checks, next_moves);
    if (!head_summed && i1 >= head_end) {
      heads_summed_.raise(me, heads_token);
      head_summed = true;
    }
  }
  if (!head_summed) heads_summed_.raise(me, heads_token);  // (a run of no blocks)
  if (pipe) {
    pipe->checks = checks;
    pipe->next_moves = next_moves;
  }
  scratch.run_first = run_begin;
  scratch.run_last = run_end;
  scratch.slots_end = slots_end;
  add_run_seconds(me, omp_get_wtime() - run_start);
  return worst;
}

std::pair<std::size_t, std::size_t> World::run_head(int t, int team) const {
  // Its beads that pairs of the runs below can reach: below the reach of the block before it.
  const auto [first, last] = runs_.beads(t, team, beads_.size());
  const std::size_t n = beads_.size();
  if (!runs_.valid_for(n, team)) return {first, last};
  const std::size_t first_block = runs_.blocks(t).first;
  if (first_block == 0 || first == last) return {first, first};
  if (block_reach_.size() != (n + kForceBlock - 1) / kForceBlock) return {first, last};  // (no reach known: all of it)
  return {first, std::max(first, std::min(last, block_reach_[first_block - 1]))};
}

std::size_t World::slots_end(int me, std::size_t first, std::size_t last) const {
  if (static_cast<std::size_t>(me) >= force_scratch_.size()) return last;
  const ForceScratch& s = force_scratch_[me];
  return s.run_first == first && s.run_last == last ? s.slots_end : last;  // (slots_end <= run_last)
}

double World::queue_wall_contacts(const Eigen::Vector3d& wall_spin, std::size_t i, WallLawQueue& queue) {
  // Bead i's wall candidates, one at a time (a bead touches few walls): each contact's slot
  // (and the history it takes over) and its relative motion, queued for the laws. wall_spin:
  // the drum's angular velocity, rad/s (found once per step by the caller).
  auto& b = beads_;
  const double now = time_;
  double worst = 0;
  // The centre and radius from the force stage's copy (the same values; in the cache, as the
  // pairs have just read it, where b.x and b.radius are not read elsewhere in the sweep).
  const PackedPosition& own = packed_[i];
  const Eigen::Vector3d x_i(own.x, own.y, own.z);
  const double r_i = own.radius;
  for (int k = walls_.bead_start[i]; k < walls_.bead_start[i + 1]; ++k) {
    const int body = walls_.pair[k].second;
    WallHits hits;
    const int tri0 = walls_.triangle_start[k];
    finder_->wall_contacts(body, x_i, r_i, walls_.triangles.data() + tri0,
                           walls_.triangle_start[k + 1] - tri0, hits);
    bool any_hit = false;
    for (int h = 0; h < hits.count; ++h) any_hit |= hits.hit[h].overlap > 0;
    // The active slots of the last step: the first touching[k] (an inactive slot is all
    // default: only active ones are copied and, where no contact takes their place, reset).
    // Only those are read: a candidate's four slots are five cache lines, and the loads of
    // the inactive ones' flags waited on memory (38 % of the samples of add_wall_contacts,
    // as this function was before its laws went to lanes, on the paper's 36,088-bead bed,
    // 19 December).
    const int n_old = walls_.touching[k];
    if (!any_hit && n_old == 0) continue;  // not touching, and no slot to clear
    auto& slots = walls_.slots[k];
    WallContactSlot old[WallCandidateList::kSlots];
    for (int o = 0; o < n_old; ++o) old[o] = slots[o];
    const ContactConstants* c = &coefficients(b.material[i], wall_bodies_[body].material);
    int used = 0;
    for (int h = 0; h < hits.count && used < WallCandidateList::kSlots; ++h) {
      if (!(hits.hit[h].overlap > 0)) continue;
      const WallHit& hit = hits.hit[h];
      WallContactSlot& slot = slots[used++];
      // The history follows the contact whose normal is closest to this one.
      slot.history = ContactHistory{};
      double best = kSlotMatchCos;
      for (int o = 0; o < n_old; ++o)
        if (old[o].normal.dot(hit.normal) > best) {
          best = old[o].normal.dot(hit.normal);
          slot.history = old[o].history;
        }
      slot.normal = hit.normal;
      slot.active = true;
      ContactGeometry g;
      g.normal = hit.normal;  // from the wall (body 2) to the bead (body 1)
      g.overlap = hit.overlap;
      g.arm1 = r_i - hit.overlap;
      g.arm2 = 0;
      RelativeMotion m;
      const Eigen::Vector3d wall_velocity = wall_spin.cross(hit.point);
      m.velocity = b.v[i] + b.w[i].cross(-g.arm1 * g.normal) - wall_velocity;
      m.spin = b.w[i] - wall_spin;
      queue.push(c, r_i, b.mass[i], b.inv_inertia[i], g, m, &slot.history);
      if (hit.overlap > worst * 2.0 * r_i) worst = hit.overlap / (2.0 * r_i);
    }
    for (int u = used; u < n_old; ++u) slots[u] = WallContactSlot{};
    // A bead touching a peripheral body since the last step has its first contact time (set
    // then, or before): only a new contact reads it (a read that waited on memory in a bed
    // larger than the caches, 17 % of add_wall_contacts' samples).
    const bool was_touching = n_old > 0;
    walls_.touching[k] = static_cast<std::uint8_t>(used);
    if (used > 0 && !was_touching && wall_bodies_[body].peripheral && std::isnan(b.first_wall_contact_s[i]))
      b.first_wall_contact_s[i] = now;
  }
  return worst;
}

void World::accumulate_forces() {
  use_own_thread_count();
  next_moves_known_ = false;  // (the next move check no longer holds)
  const double t0 = omp_get_wtime();
  cut_thread_runs(omp_get_max_threads());
#pragma omp parallel
  accumulate_run(omp_get_thread_num(), omp_get_num_threads());
  times_.accumulate += omp_get_wtime() - t0;
}

void World::accumulate_run(int me, int team) {
  const double start = omp_get_wtime();
  const auto [first, run_last] = runs_.beads(me, team, beads_.size());
  // (The beads summed from slots lie near the run's start, below slots_end: two threads' runs
  // of the paper's bed hold 0 and 461 of 18,000 beads each, and the scan of the rest cost
  // 19 us a step on the thread without any, in the path after the wait for the threads below.)
  sum_slots(first, slots_end(me, first, run_last));
  add_run_seconds(me, omp_get_wtime() - start);
}

VelocityChecks World::finish_beads_in_slots(int me, std::size_t first, std::size_t last, LargestMoves& next_moves) {
  const double start = omp_get_wtime();
  sum_slots(first, last);
  const VelocityChecks checks = kick_beads(first, last, KickBeads::InSlots, next_moves);
  add_run_seconds(me, omp_get_wtime() - start);
  return checks;
}

void World::sum_slots(std::size_t first, std::size_t last) {
  // The beads whose second sides are in their slots (engine/SecondSideSink.hpp): the second
  // sides of their touching pairs in pair order, from zero (the sum the sweep forms for the
  // others), then their own force and gravity, as the sweep does.
  auto& b = beads_;
  const Eigen::Vector3d g = settings_.gravity_m_s2;
  const int* second_start = pairs_.second_start.data();
  const int* slot_pair = pairs_.slot_pair.data();
  const std::uint8_t* touching = pairs_.touching.data();
  const BeadPairList::SecondSide* second_side = pairs_.second_side.data();
  const std::uint8_t* in_slots = sums_in_slots_.data();
  for (std::size_t j = first; j < last; ++j) {
    if (!in_slots[j]) continue;
    Eigen::Vector3d f = Eigen::Vector3d::Zero(), t = Eigen::Vector3d::Zero();
    for (int e = second_start[j]; e < second_start[j + 1]; ++e)
      if (touching[slot_pair[e]]) {  // a slot of a pair not touching holds an old result
        f -= second_side[e].force_on_i;
        t += second_side[e].torque_on_j;
      }
    b.force[j] = (b.force[j] + f) + b.mass[j] * g;
    b.torque[j] = b.torque[j] + t;
  }
}

void World::integrate_velocities() {
  use_own_thread_count();
  const double t0 = omp_get_wtime();
  cut_thread_runs(omp_get_max_threads());
  VelocityChecks checks;
  LargestMoves next;
#pragma omp parallel reduction(largest_moves : next)
  {
    const VelocityChecks mine = integrate_velocities_run(omp_get_thread_num(), omp_get_num_threads(), next);
#pragma omp critical(tumble_velocity_checks)
    checks.merge(mine);
  }
  adopt_checks(checks);
  adopt_next_moves(next);
  times_.integrate += omp_get_wtime() - t0;
}

ClosingKick World::closing_kick() {
  // The next step's drift ends at time_ + dt: its move check's frame is the drum's then.
  const double dt = settings_.time_step_s;
  const bool per_bead = settings_.per_bead_skin.enabled;
  const bool predict = predicts_next_moves();
  const MoveMeasure next{x_at_build_.data(), per_bead ? bead_skin_.data() : nullptr,
                         per_bead ? move_frame(time_ + dt) : MoveFrame{}};
  return ClosingKick{HalfKick(beads_, 0.5 * dt), beads_.x.data(), beads_.radius.data(), settings_.containment, dt,
                     predict, next};
}

void World::adopt_next_moves(const LargestMoves& next) {
  next_moves_ = next;
  next_moves_known_ = predicts_next_moves();
}

bool World::predicts_next_moves() const {
  // Only the pipelined sweep reads the next step's move check (run_stages_of_step): with it
  // off, the closing kicks skip the next drift's arithmetic.
  return settings_.pipelined_sweep && moves_measurable();
}

bool World::moves_measurable() const {
  const std::size_t n = beads_.size();
  return x_at_build_.size() == n && (!settings_.per_bead_skin.enabled || bead_skin_.size() == n);
}

VelocityChecks World::integrate_velocities_run(int me, int team, LargestMoves& next_moves, KickBeads which) {
  const double start = omp_get_wtime();
  const auto [first, last] = runs_.beads(me, team, beads_.size());
  const VelocityChecks checks = kick_beads(first, last, which, next_moves);
  add_run_seconds(me, omp_get_wtime() - start);
  return checks;
}

VelocityChecks World::kick_beads(std::size_t first, std::size_t last, KickBeads which, LargestMoves& next_moves) {
  VelocityChecks checks;
  const ClosingKick kick = closing_kick();
  // Every bead, or those whose flag from the force stage just run is want (0: complete after
  // it, 1: summed from their slots); the force stage sized and set the flags for every bead.
  const std::uint8_t* in_slots = sums_in_slots_.data();
  const bool every = which == KickBeads::All;
  const std::uint8_t want = which == KickBeads::InSlots ? 1 : 0;
  for (std::size_t i = first; i < last; ++i) {
    if (!every && in_slots[i] != want) continue;
    kick(i, checks, next_moves);
  }
  return checks;
}

void World::adopt_checks(const VelocityChecks& checks) {
  first_non_finite_ = checks.first_non_finite;
  any_outside_ = checks.any_outside;
}

bool World::outside_drum(const Eigen::Vector3d& x, double radius) const {
  return outside_containment(settings_.containment, x, radius);
}

StepProblem World::observe() {
  use_own_thread_count();
  const double t0 = omp_get_wtime();
  StepProblem problem;
  const auto& b = beads_;
  const std::size_t n = b.size();
  // NaN anywhere in the state (found by integrate_velocities).
  const std::int64_t bad = first_non_finite_;
  if (bad != std::numeric_limits<std::int64_t>::max()) {
    problem.kind = StepProblem::Kind::NotANumber;
    problem.step = step_;
    problem.bead_id = b.id[bad];
    std::ostringstream s;
    s << "bead " << b.id[bad] << " has a non-finite position, velocity or spin at step " << step_
      << " (t = " << time_ << " s); hint: the time step may be too large for the stiffness or speed";
    problem.message = s.str();
  } else if (last_max_overlap_ > settings_.max_overlap_ratio) {
    // Find the bead (serial, only on failure).
    double worst = 0;
    std::int64_t who = -1;
    std::size_t where = 0;     // index of that bead
    std::string partner;       // what it overlaps
    for (std::size_t k = 0; k < pairs_.size(); ++k) {
      if (!pairs_.touching[k]) continue;
      const auto [i, j] = pairs_.pair[k];
      const double ov = b.radius[i] + b.radius[j] - (b.x[i] - b.x[j]).norm();
      const double r = ov / (2 * std::min(b.radius[i], b.radius[j]));
      if (r > worst) {
        worst = r;
        const int small = b.radius[i] <= b.radius[j] ? i : j;
        who = b.id[small];
        where = small;
        partner = "bead " + std::to_string(b.id[small == i ? j : i]);
      }
    }
    for (std::size_t k = 0; k < walls_.size(); ++k) {
      if (!walls_.touching[k]) continue;
      const int i = walls_.pair[k].first;
      for (const auto& s : walls_.slots[k]) {
        if (!s.active) continue;
        // overlap is not stored; recompute through the finder
        WallHits hits;
        finder_->wall_contacts(walls_.pair[k].second, b.x[i], b.radius[i], 0.0, hits);
        for (int h = 0; h < hits.count; ++h) {
          const double r = hits.hit[h].overlap / (2 * b.radius[i]);
          if (r > worst) {
            worst = r;
            who = b.id[i];
            where = i;
            partner = "wall '" + wall_bodies_[walls_.pair[k].second].name + "'";
          }
        }
        break;
      }
    }
    problem.kind = StepProblem::Kind::ExcessiveOverlap;
    problem.step = step_;
    problem.bead_id = who;
    problem.value = last_max_overlap_;
    std::ostringstream s;
    s << "bead " << who << " overlaps by " << 100 * last_max_overlap_ << " % of its diameter at step "
      << step_ << " (t = " << time_ << " s), above the limit of " << 100 * settings_.max_overlap_ratio << " %";
    if (who >= 0) {
      const Eigen::Vector3d& x = b.x[where];
      s << "; its worst contact is with " << partner << ", at x = (" << 1e3 * x.x() << ", " << 1e3 * x.y() << ", "
        << 1e3 * x.z() << ") mm, speed " << b.v[where].norm() << " m/s";
    }
    s << "; hint: reduce the time step, or check the fill and the wall meshes; an impact of soft beads (a pour)"
       " can reach the limit without either, and a scene may raise it (max_overlap_percent)";
    problem.message = s.str();
  }
  // Beads that left the drum.
  if (!problem && any_outside_) {
    std::vector<std::uint8_t> keep(n, 1);
    for (std::size_t i = 0; i < n; ++i)
      if (outside_drum(b.x[i], b.radius[i])) keep[i] = 0;
    any_outside_ = false;
    remove_lost_beads(keep);
  }
  times_.observe += omp_get_wtime() - t0;
  return problem;
}

void World::remove_lost_beads(const std::vector<std::uint8_t>& keep) {
  next_moves_known_ = false;  // (the next move check no longer holds)
  for (std::size_t i = 0; i < keep.size(); ++i)
    if (!keep[i]) lost_ids_.push_back(beads_.id[i]);
  const std::vector<int> map = beads_.compact(keep);
  remap_beads(pairs_, map);
  remap_beads(walls_, map);
  finder_->reset_beads();
  rebuild_needed_ = true;
  // The per-bead CSR offsets are stale until the rebuild; rebuild now so forces stay valid.
  detect();
  update_contacts_and_forces();
  accumulate_forces();
}

WorldDiagnostics World::diagnostics() const {
  WorldDiagnostics d;
  const auto& b = beads_;
  for (std::size_t i = 0; i < b.size(); ++i) {
    d.kinetic_energy_j += 0.5 * b.mass[i] * b.v[i].squaredNorm();
    if (b.inv_inertia[i] > 0) d.kinetic_energy_j += 0.5 * b.w[i].squaredNorm() / b.inv_inertia[i];
  }
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    if (!pairs_.touching[k]) continue;
    ++d.bead_contacts;
    if (b.cls[pairs_.pair[k].first] != b.cls[pairs_.pair[k].second]) ++d.unlike_contacts;
  }
  for (std::size_t k = 0; k < walls_.size(); ++k) d.wall_contacts += walls_.touching[k] > 0;
  d.max_overlap_ratio = last_max_overlap_;
  d.beads_lost = static_cast<std::int64_t>(lost_ids_.size());
  d.rebuilds = rebuilds_;
  d.pipelined_steps = pipelined_steps_;
  d.stability = contact_stability();
  return d;
}

std::vector<std::pair<std::int64_t, std::int64_t>> World::touching_bead_pairs() const {
  std::vector<std::pair<std::int64_t, std::int64_t>> out;
  for (std::size_t k = 0; k < pairs_.size(); ++k)
    if (pairs_.touching[k]) out.emplace_back(beads_.id[pairs_.pair[k].first], beads_.id[pairs_.pair[k].second]);
  return out;
}

}  // namespace tumble

#pragma once
// Each thread's run of beads: one contiguous range per thread, the same in every per-bead
// stage of a step (integrate, the force stage's blocks, accumulate), so that a bead's state
// stays in the cache of the core that works on it. The runs are cut so that they carry equal
// work in the force stage (the bottom of a bed has more contacts per bead than its flowing
// top); the cut is made once per list build and team size, in whole blocks of the force stage.
//
// Why one cut for all stages: with equal bead counts in the cheap stages and equal work in the
// force stage, a bead near the cut was written by one core and read by the other at every
// stage, and the lines moved between the cores' caches (drum100, 2 threads, 17 December).
//
// Equal work is not equal time when the cores differ: another process on one core, a slower
// virtual CPU (the development VM's two have run 1.4x apart), or a run whose beads are costlier
// per unit of counted work. Each thread's share of the work therefore follows its measured
// speed: learn() takes every thread's seconds in its run since the last cut (every per-bead
// stage: the drift, the force stage, the accumulation, the closing kick; in a step's region a
// thread also finishes the beads in slots of the run above's head, and those count as its
// own, World::run_stages_of_step), and the next cut
// gives each thread work in proportion to work per second, half way from the old shares (so
// that one noisy interval cannot swing the cut). Timed from the force stage alone, the cut
// left the cheap stages out of balance: on drum100 (2 threads, 18 December) the upper run held
// 61 % of the force work, took 22.6 us a step to integrate against the lower run's 14.1, and
// the lower thread waited 19 us a step. Timed over every stage, the two threads' busy times
// agree within 1 %; the stages still differ a little each (the drift by 2.7 us), and the drift's
// barrier costs that. Which thread computes a bead never changes a result: every sum runs in
// a fixed order per bead.
#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace tumble {

class ThreadRuns {
 public:
  // Cuts beads [0, beads) into threads runs of whole blocks of block_size beads, so that the
  // running sum work_before(block) (the work of blocks [0, block), non-decreasing) is split
  // evenly at first, then by the shares learn() found for this team size.
  template <class WorkBefore>
  void cut(std::size_t beads, std::size_t block_size, int threads, const WorkBefore& work_before) {
    const std::size_t blocks = (beads + block_size - 1) / block_size;
    const std::size_t team = static_cast<std::size_t>(threads);
    if (share_.size() != team) share_.assign(team, 1.0 / threads);
    first_block_.assign(team + 1, blocks);
    first_block_[0] = 0;
    const double total = work_before(blocks);
    std::size_t block = 0;
    double before = 0;  // the shares of threads [0, t)
    for (std::size_t t = 1; t < team; ++t) {
      before += share_[t - 1];
      // The block boundary nearest the target (rounding down always short-changed the lower
      // threads by up to a block: 2.3 % of drum100's work, which learn() could not undo).
      const double target = total * before;
      while (block < blocks && work_before(block + 1) <= target) ++block;
      if (block < blocks && work_before(block + 1) - target < target - work_before(block)) ++block;
      first_block_[t] = block;
    }
    // Every thread keeps a block when there are enough: a run without work learns nothing
    // (learn() needs every thread's work per second), so a share driven to its floor by a
    // stalled interval on a bed of few blocks (a tenth of an even share of 10 blocks rounds to
    // none) would never grow back, and one thread would do all the work from then on.
    if (blocks >= team)
      for (std::size_t t = 1; t < team; ++t)
        first_block_[t] = std::min(std::max(first_block_[t], first_block_[t - 1] + 1), blocks - (team - t));
    work_.resize(team);
    for (std::size_t t = 0; t < team; ++t) work_[t] = work_before(first_block_[t + 1]) - work_before(first_block_[t]);
    beads_ = beads;
    block_size_ = block_size;
    threads_ = threads;
  }
  // seconds[t]: thread t's time in its run since the cut (valid_for this team). Moves the
  // shares half way to work per second; a thread with no work or no time keeps its share.
  void learn(const std::vector<double>& seconds) {
    const std::size_t team = share_.size();
    if (seconds.size() != team || work_.size() != team || team < 2) return;
    std::vector<double>& speed = speed_;
    speed.assign(team, 0.0);
    double sum = 0;
    for (std::size_t t = 0; t < team; ++t) {
      if (!(seconds[t] > 0) || !(work_[t] > 0)) return;
      speed[t] = work_[t] / seconds[t];
      sum += speed[t];
    }
    double total = 0;
    for (std::size_t t = 0; t < team; ++t) {
      // No thread below a tenth of an even share: a stalled interval must not starve it.
      share_[t] = std::max(0.1 / static_cast<double>(team), 0.5 * (share_[t] + speed[t] / sum));
      total += share_[t];
    }
    for (double& s : share_) s /= total;
  }
  // Thread t's share of the work (the next cut's); all of them, per thread.
  double share(int t) const { return t < static_cast<int>(share_.size()) ? share_[t] : 0.0; }
  const std::vector<double>& shares() const { return share_; }
  // Forgets the cut (the lists or the bead count changed).
  void clear() { threads_ = 0; }
  bool valid_for(std::size_t beads, int threads) const { return threads_ == threads && beads_ == beads; }
  int threads() const { return threads_; }  // the team of the cut (0: none)

  // Blocks [first, last) of thread t (valid_for the team size).
  std::pair<std::size_t, std::size_t> blocks(int t) const { return {first_block_[t], first_block_[t + 1]}; }
  // Beads [first, last) of thread t of a team of threads: the cut when it is valid for this
  // team and bead count, else equal counts (a stage run before the first cut).
  std::pair<std::size_t, std::size_t> beads(int t, int threads, std::size_t beads) const {
    if (valid_for(beads, threads))
      return {std::min(beads, first_block_[t] * block_size_), std::min(beads, first_block_[t + 1] * block_size_)};
    const std::size_t per = beads / threads, extra = beads % threads;
    const std::size_t tt = static_cast<std::size_t>(t);
    const std::size_t first = tt * per + std::min(tt, extra);
    return {first, first + per + (tt < extra ? 1 : 0)};
  }

 private:
  std::vector<std::size_t> first_block_;  // per thread, its first block (+ the end)
  std::vector<double> share_;             // per thread, its fraction of the work (sum 1)
  std::vector<double> work_;              // per thread, the work of its run in the last cut
  std::vector<double> speed_;             // learn()'s scratch
  std::size_t beads_ = 0, block_size_ = 1;
  int threads_ = 0;  // 0: no cut yet
};

}  // namespace tumble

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
#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace tumble {

class ThreadRuns {
 public:
  // Cuts beads [0, beads) into threads runs of whole blocks of block_size beads, so that the
  // running sum work_before(block) (the work of blocks [0, block), non-decreasing) is split
  // evenly.
  template <class WorkBefore>
  void cut(std::size_t beads, std::size_t block_size, int threads, const WorkBefore& work_before) {
    const std::size_t blocks = (beads + block_size - 1) / block_size;
    first_block_.assign(static_cast<std::size_t>(threads) + 1, blocks);
    first_block_[0] = 0;
    const double total = work_before(blocks);
    std::size_t block = 0;
    for (int t = 1; t < threads; ++t) {
      const double target = total * t / threads;
      while (block < blocks && work_before(block + 1) <= target) ++block;
      first_block_[t] = block;
    }
    beads_ = beads;
    block_size_ = block_size;
    threads_ = threads;
  }
  // Forgets the cut (the lists or the bead count changed).
  void clear() { threads_ = 0; }
  bool valid_for(std::size_t beads, int threads) const { return threads_ == threads && beads_ == beads; }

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
  std::size_t beads_ = 0, block_size_ = 1;
  int threads_ = 0;  // 0: no cut yet
};

}  // namespace tumble

#pragma once
// Where the force stage puts the second side of a pair (i, j), i < j: straight into bead j's
// force and torque, or into j's second-side slot for the accumulation stage.
//
// A thread sweeps the first beads of its run in order, so it meets the pairs of a second bead j
// in pair order, which is the order of their first beads. When all of j's partners lie in this
// thread's run (its first partner is at or after the run's first bead, and j is in the run), the
// thread sums j's second sides as it meets them, starting from zero, and adds j's own force
// when it reaches j: the same sum, in the same order, as the accumulation stage would form from
// j's slots, so the bits do not depend on the thread count. Only the beads near a cut between
// two threads' runs use the slots (none on one thread).
//
// Why: the slots are 48 bytes a candidate pair (about 4 a bead), written at random places ahead
// of the sweep and read back by a stage of their own; the beads' force and torque arrays are 48
// bytes a bead. In a bed larger than the caches the slots' writes waited on memory
// (docs/performance.md, "Second sides summed in the sweep").
#include <Eigen/Core>

#include <cstddef>

namespace tumble {

struct SecondSideSink {
  Eigen::Vector3d* force = nullptr;   // N, per bead: zero before the sweep
  Eigen::Vector3d* torque = nullptr;  // N m, per bead: zero before the sweep
  const int* first_partner = nullptr; // per bead: the smallest first bead of its pairs (itself if none)
  int run_first = 0, run_last = 0;    // this thread's beads [run_first, run_last); an empty run:
                                      // every bead's second sides to its slots

  // Whether bead j's second sides are summed in the sweep (else they go to its slots).
  bool direct(int j) const { return j < run_last && first_partner[j] >= run_first; }
  void add(int j, const Eigen::Vector3d& force_on_i, const Eigen::Vector3d& torque_on_j) const {
    force[j] -= force_on_i;
    torque[j] += torque_on_j;
  }
};

}  // namespace tumble

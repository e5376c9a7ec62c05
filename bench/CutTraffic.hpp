#pragma once
// What a team's cut moves between the cores' caches in each step (bench_engine's "cut" line):
// the lines that one thread writes and another reads, counted from the contact lists and the
// cut in force (World::thread_run_firsts). Two streams cross each cut, both every step:
//   - upward reads: a thread's pairs whose second bead lies in a run above read that bead's
//     centre (every candidate: the force stage's 32-byte copy, engine/PackedPosition.hpp) and,
//     if they touch, its speed and spin (24 bytes each, BeadState). The owner drifts those beads
//     in the next step, so each line comes back to the owner's cache as it writes it;
//   - second sides in slots: a touching pair whose second bead sums its second sides in slots
//     (engine/SecondSideSink.hpp) writes 48 bytes there; when the pair's first bead belongs to
//     another thread than the second's, the slot's line goes to the second bead's owner, who
//     reads it in the accumulation, and back to the writer in the next step.
// Lines are counted as distinct 64-byte lines of each array (the arrays are line-aligned or
// nearly so; an estimate, good to a line per array and cut).
#include "engine/ContactLists.hpp"

#include <cstddef>
#include <cstdint>
#include <set>
#include <vector>

namespace tumble {

struct CutTraffic {
  int team = 0;                            // threads in the cut (0: no cut in force)
  std::int64_t cross_candidates = 0;       // pairs whose two beads lie in different runs
  std::int64_t cross_touching = 0;         // ... touching at the last force evaluation
  std::int64_t far_beads = 0;              // beads read by a thread below their own
  std::int64_t far_lines = 0;              // their centres', speeds' and spins' lines
  std::int64_t beads_in_slots = 0;         // beads whose second sides go to slots
  std::int64_t slot_lines = 0;             // slot lines written by a thread other than the bead's owner
  std::int64_t lines() const { return far_lines + slot_lines; }  // per step, each way
};

// runs: World::thread_run_firsts() (each thread's first bead, then the bead count).
inline CutTraffic cut_traffic(const BeadPairList& pairs, const std::vector<std::size_t>& runs) {
  CutTraffic c;
  if (runs.size() < 3) return c;  // no cut (one thread, or none in force)
  c.team = static_cast<int>(runs.size()) - 1;
  const auto owner = [&](std::size_t bead) {
    int t = 0;
    while (t + 1 < c.team && bead >= runs[t + 1]) ++t;
    return t;
  };
  constexpr std::size_t kLine = 64, kCentre = 32, kVector = 24, kSlot = 48;
  std::set<std::size_t> far, centre_lines, speed_lines, slot_lines;
  for (std::size_t k = 0; k < pairs.pair.size(); ++k) {
    const auto [i, j] = pairs.pair[k];
    const std::size_t bi = static_cast<std::size_t>(i), bj = static_cast<std::size_t>(j);
    const int oi = owner(bi), oj = owner(bj);
    const bool touching = pairs.touching[k] != 0;
    if (oi != oj) {
      ++c.cross_candidates;
      far.insert(bj);
      centre_lines.insert(bj * kCentre / kLine);
      if (touching) {  // (a cross pair's second bead sums from slots: its first partner is below its run)
        ++c.cross_touching;
        speed_lines.insert(bj * kVector / kLine);
        slot_lines.insert(static_cast<std::size_t>(pairs.second_slot[k]) * kSlot / kLine);
      }
    }
  }
  for (std::size_t j = 0; j < pairs.first_partner.size(); ++j)
    c.beads_in_slots += pairs.first_partner[j] < static_cast<int>(runs[owner(j)]);
  c.far_beads = static_cast<std::int64_t>(far.size());
  // speed and spin: two arrays of the same layout
  c.far_lines = static_cast<std::int64_t>(centre_lines.size() + 2 * speed_lines.size());
  c.slot_lines = static_cast<std::int64_t>(slot_lines.size());
  return c;
}

}  // namespace tumble

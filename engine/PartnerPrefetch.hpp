#pragma once
// Requests the cache lines of the beads that the force stage's next block of pairs will read
// and write as second beads, one block ahead.
//
// Why: a pair (i, j) has i < j, and in the cell order (engine/CellGridPairFinder.hpp) j lies
// up to a slab of cells ahead of i. The force stage sweeps i in order, so the hardware's
// prefetchers follow the first beads and the pair arrays, but a second bead's lines are first
// read at a random place ahead of the sweep. In a bed whose state fits the caches they are
// there anyway; in a larger one each such first read waits on memory (about 130 ns on the
// AMD EPYC VM against 5 to 20 ns in its caches; docs/performance.md, "Beds larger than the
// caches"). Requesting them one block ahead, in order, turns those waits into a stream.
//
// Speed only: a prefetch changes no value.
#include "engine/BeadState.hpp"
#include "engine/ContactLists.hpp"
#include "engine/PackedPosition.hpp"
#include "engine/SecondSideSink.hpp"

#include <cstddef>
#include <cstdint>

namespace tumble {

// Requests every cache line of [first, last) (rw: 0 to read, 1 to write).
template <int rw, class T>
inline void prefetch_lines(const T* first, const T* last) {
  constexpr std::uintptr_t kLine = 64;
  const auto end = reinterpret_cast<std::uintptr_t>(last);
  for (auto p = reinterpret_cast<std::uintptr_t>(first) & ~(kLine - 1); p < end; p += kLine)
    __builtin_prefetch(reinterpret_cast<const void*>(p), rw, 3);
}

// Requests every bead from `fetched` up to (not including) `reach` and advances `fetched`:
// its centre record, velocity, spin, mass, inverse inertia and material read by a batch, and
// the lines its second sides are written to: its force and torque when the sweep sums them
// (sink.direct), else every line of its second-side slots (a bead has about 4, 192 bytes;
// requesting only the first line was 5 % slower on 1 thread and 10 % on 2 in the 113,021-bead
// bed, docs/performance.md, "Second sides summed in the sweep, and every second-side line
// requested").
inline void prefetch_partners(const BeadState& b, const PackedPosition* packed, const BeadPairList& pairs,
                              const SecondSideSink& sink, std::size_t reach, std::size_t& fetched) {
  const int* second_start = pairs.second_start.data();
  const BeadPairList::SecondSide* second_side = pairs.second_side.data();
  for (; fetched < reach; ++fetched) {
    __builtin_prefetch(packed + fetched, 0, 3);
    __builtin_prefetch(b.v.data() + fetched, 0, 3);
    __builtin_prefetch(b.w.data() + fetched, 0, 3);
    if (sink.direct(static_cast<int>(fetched))) {
      __builtin_prefetch(sink.force + fetched, 1, 3);
      __builtin_prefetch(sink.torque + fetched, 1, 3);
    } else {
      prefetch_lines<1>(second_side + second_start[fetched], second_side + second_start[fetched + 1]);
    }
    if (fetched % 8 == 0) {  // fields of 8 bytes or less: a request per 8 beads covers them
      __builtin_prefetch(b.inv_inertia.data() + fetched, 0, 3);
      __builtin_prefetch(b.material.data() + fetched, 0, 3);
      __builtin_prefetch(b.mass.data() + fetched, 0, 3);
    }
  }
}

// One past the second bead of the last pair of beads [i0, i1) (i1 when they have no pairs).
// The pairs are sorted by (i, j), so this is the farthest partner of the last of these beads
// that has pairs; in the cell order the others reach about as far, and a partner past it is
// only read without a request, as before. The force stage passes its block and the next one,
// so that the next block's lines are on their way while this block is evaluated.
inline std::size_t partners_reach(const BeadPairList& pairs, std::size_t i0, std::size_t i1) {
  const int k0 = pairs.first_start[i0], k1 = pairs.first_start[i1];
  return k1 > k0 ? static_cast<std::size_t>(pairs.pair[k1 - 1].second) + 1 : i1;
}

// Requests the line that partners_reach(pairs, i0, i1) reads: the last pair of the beads
// before i1. The force stage asks for it one block before it calls partners_reach. Lying a
// block's pairs ahead of the sweep (about 1.8 KB at 3.5 candidates per bead), it is beyond
// the hardware's stream, and read without a request it waited on memory once a block (3.5 %
// of the force stage's samples in the 113,021-bead bed, docs/performance.md, "Fewer bytes
// per bead-step").
inline void prefetch_reach(const BeadPairList& pairs, std::size_t i1) {
  const int k1 = pairs.first_start[i1];
  if (k1 > 0) __builtin_prefetch(pairs.pair.data() + (k1 - 1), 0, 3);
}

// Requests the active slots of the wall candidates [k0, k1) (the next block's beads'): the
// force stage reads and rewrites them. They lie in bead order, but a candidate comes every
// 7 beads or so in the paper's bed, among a dozen other streams, and its first slot's line
// waited on memory without a request (38 % of add_wall_contacts' samples in the paper's
// 36,088-bead bed, 19 December).
inline void prefetch_wall_slots(const WallCandidateList& walls, int k0, int k1) {
  for (int k = k0; k < k1; ++k)
    if (const int active = walls.touching[k]) {
      const WallContactSlot* first = walls.slots[k].data();
      prefetch_lines<1>(first, first + active);
    }
}

}  // namespace tumble

#pragma once
// A stable counting sort of items by an integer key, run by the whole thread team: the CSR
// offsets of the bins and each item's slot, exactly those of the serial sort (items of a bin
// in increasing index) whatever the thread count.
//
// Each thread counts the keys of its static run of items; a bin's slots then go to the
// threads' runs in thread order. Call from outside a parallel region. Few items are sorted by
// one thread (engine/TeamItems.hpp).
#include <omp.h>

#include "engine/TeamItems.hpp"

#include <algorithm>
#include <cstddef>
#include <vector>

namespace tumble {

// key(k) in [0, bins) for k in [0, items). start: bins + 1 offsets; slot: per item.
// per_thread is scratch (threads x bins ints), reused.
template <class KeyOf>
void counting_sort(std::size_t items, std::size_t bins, KeyOf&& key, std::vector<int>& start, std::vector<int>& slot,
                   std::vector<int>& per_thread) {
  start.resize(bins + 1);
  slot.resize(items);
  const std::ptrdiff_t m = static_cast<std::ptrdiff_t>(items);
#pragma omp parallel if (team_pays_off(items))
  {
    const int threads = omp_get_num_threads();
#pragma omp single
    per_thread.resize(static_cast<std::size_t>(threads) * bins);
    int* mine = per_thread.data() + static_cast<std::size_t>(omp_get_thread_num()) * bins;
    std::fill(mine, mine + bins, 0);
#pragma omp barrier
#pragma omp for schedule(static)
    for (std::ptrdiff_t k = 0; k < m; ++k) ++mine[key(k)];
#pragma omp for schedule(static)
    for (std::size_t b = 0; b < bins; ++b) {
      int total = 0;
      for (int t = 0; t < threads; ++t) total += per_thread[t * bins + b];
      start[b + 1] = total;
    }
#pragma omp single
    {
      start[0] = 0;
      for (std::size_t b = 0; b < bins; ++b) start[b + 1] += start[b];
    }
    // Each thread's counts become where its run's items of each bin start.
#pragma omp for schedule(static)
    for (std::size_t b = 0; b < bins; ++b) {
      int at = start[b];
      for (int t = 0; t < threads; ++t) {
        const int count = per_thread[t * bins + b];
        per_thread[t * bins + b] = at;
        at += count;
      }
    }
    // The same static runs as the count above (same loop length, same team).
#pragma omp for schedule(static)
    for (std::ptrdiff_t k = 0; k < m; ++k) slot[k] = mine[key(k)]++;
  }
}

}  // namespace tumble

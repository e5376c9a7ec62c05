#pragma once
// Joins the per-thread buffers of one `#pragma omp for schedule(static)` loop into one list in
// iteration order, with every thread copying its own part at once.
//
// OpenMP's static schedule without a chunk size gives thread t the t-th contiguous run of the
// iterations, so the buffers taken in thread order are the serial order: the result does not
// depend on the thread count. Call from every thread of the team, inside the parallel region,
// after the loop (whose implicit barrier has passed).
#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace tumble {

// part(t) is thread t's buffer; offset is shared scratch (one entry per thread + 1), left
// holding where each thread's part starts in out. Ends with a barrier: out is complete.
template <class T, class PartOf>
void join_in_thread_order(PartOf&& part, std::vector<T>& out, std::vector<std::size_t>& offset) {
#pragma omp single
  {
    const int threads = omp_get_num_threads();
    offset.assign(static_cast<std::size_t>(threads) + 1, 0);
    for (int t = 0; t < threads; ++t) offset[t + 1] = offset[t] + part(t).size();
    out.resize(offset[threads]);
  }  // implicit barrier: offsets and size are seen by all
  const int t = omp_get_thread_num();
  const std::vector<T>& mine = part(t);
  std::copy(mine.begin(), mine.end(), out.begin() + static_cast<std::ptrdiff_t>(offset[t]));
#pragma omp barrier
}

}  // namespace tumble

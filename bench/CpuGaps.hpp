#pragma once
// The time a thread held to a CPU does not run: the gaps, longer than a threshold, between two
// reads of the clock in a loop that does nothing else (bench_lines' last rows).
//
// Why: a team that meets once a step waits, at each meeting, for whichever thread was
// interrupted since the last one, so a two-thread step loses both CPUs' gaps where one thread
// loses its own. On the development VM (22 December) each virtual CPU lost 2.1-3.2 % of its time
// in gaps of 12-21 us on average, some 1,300-2,500 a second, alone or with the other CPU busy;
// that alone holds a team of two that meets every step to about 1.95x, whatever the engine does
// (docs/performance.md, "Where the two-thread step waits").
#include "bench/CpuAffinity.hpp"

#include <chrono>
#include <cstdint>
#include <exception>
#include <thread>
#include <vector>

namespace tumble {

struct CpuGaps {
  double seconds = 0;  // s, the loop's span
  double lost_s = 0;   // s, in gaps above the threshold
  std::int64_t gaps = 0;
  double lost_share() const { return seconds > 0 ? lost_s / seconds : 0; }
  double per_second() const { return seconds > 0 ? static_cast<double>(gaps) / seconds : 0; }
  double mean_gap_us() const { return gaps > 0 ? 1e6 * lost_s / static_cast<double>(gaps) : 0; }
};

// Reads now() (seconds, non-decreasing) until `seconds` have passed since the first read, and
// adds up every step between two reads longer than threshold_s.
template <class Clock>
CpuGaps count_gaps(Clock&& now, double seconds, double threshold_s) {
  CpuGaps g;
  const double start = now();
  double last = start;
  while (last - start < seconds) {
    const double t = now();
    if (t - last > threshold_s) {
      g.lost_s += t - last;
      ++g.gaps;
    }
    last = t;
  }
  g.seconds = last - start;
  return g;
}

inline double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Each CPU of cpus counted at once, for `seconds`, by a thread held to it (the calling thread
// takes the first and gets its old CPUs back). Throws, naming the CPU, if the process may not
// use one of them.
inline std::vector<CpuGaps> cpu_gaps(const std::vector<int>& cpus, double seconds, double threshold_s) {
  std::vector<CpuGaps> out(cpus.size());
  std::vector<std::exception_ptr> failure(cpus.size());
  const auto count_on = [&](std::size_t k) {
    try {
      CpuPin pin(cpus[k]);
      out[k] = count_gaps(steady_seconds, seconds, threshold_s);
    } catch (...) {
      failure[k] = std::current_exception();
    }
  };
  std::vector<std::thread> others;
  for (std::size_t k = 1; k < cpus.size(); ++k) others.emplace_back(count_on, k);
  if (!cpus.empty()) count_on(0);
  for (std::thread& t : others) t.join();
  for (const std::exception_ptr& f : failure)
    if (f) std::rethrow_exception(f);
  return out;
}

}  // namespace tumble

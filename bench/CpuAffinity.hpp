#pragma once
// The calling thread held to one CPU while a measurement runs, then given back its old set
// (bench_engine --one-thread-cpus). Linux sched_setaffinity on the calling thread only: the
// OpenMP runtime's other threads keep theirs.
//
// Why: the development VM's two virtual CPUs do not run at the same speed (18 December: CPU 1
// took 1.5x CPU 0's time for the same sha256sum, and drum100's 1-thread rate was 10.1 against
// 7.5-7.9 M/s), so an unpinned 1-thread run measures whichever CPU the scheduler gave it, and a
// 2-thread speed-up against it swings by that factor.
#include <sched.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace tumble {

class CpuPin {
 public:
  // The CPUs the process may run on (its affinity when the program starts).
  static std::vector<int> allowed() {
    cpu_set_t set;
    CPU_ZERO(&set);
    if (sched_getaffinity(0, sizeof set, &set) != 0) throw std::runtime_error("sched_getaffinity failed");
    std::vector<int> cpus;
    for (int c = 0; c < CPU_SETSIZE; ++c)
      if (CPU_ISSET(c, &set)) cpus.push_back(c);
    return cpus;
  }
  // Holds the calling thread to cpu until destroyed; throws, naming the CPU, if it may not run there.
  explicit CpuPin(int cpu) {
    CPU_ZERO(&old_);
    if (sched_getaffinity(0, sizeof old_, &old_) != 0) throw std::runtime_error("sched_getaffinity failed");
    if (cpu < 0 || cpu >= CPU_SETSIZE || !CPU_ISSET(cpu, &old_))
      throw std::invalid_argument("CPU " + std::to_string(cpu) + " is not among the CPUs this process may use");
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(cpu, &one);
    if (sched_setaffinity(0, sizeof one, &one) != 0)
      throw std::runtime_error("sched_setaffinity to CPU " + std::to_string(cpu) + " failed");
  }
  ~CpuPin() { sched_setaffinity(0, sizeof old_, &old_); }
  CpuPin(const CpuPin&) = delete;
  CpuPin& operator=(const CpuPin&) = delete;

 private:
  cpu_set_t old_;
};

}  // namespace tumble

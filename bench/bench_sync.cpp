// What one OpenMP synchronisation costs on this machine: a parallel region opened and closed,
// a barrier, a single (with its closing barrier) and a critical section, each timed alone, in
// microseconds (median of the repeats). The last row is the set a step that builds no lists
// held before commit 7a109a1: one region, two barriers, one single and one critical. Since
// then the step holds no single, and on one thread no region and no barrier at all
// (engine/World.cpp, run_stages_of_step; docs/performance.md, "System calls at every barrier,
// and the wall contacts of a large bed"). The header names the runtime it ran on: under GCC's
// libgomp each barrier is a system call, under LLVM's libomp (the default build) a spin
// (CMakeLists.txt, TUMBLE_OPENMP_RUNTIME; docs/performance.md, "The OpenMP runtime").
// A benchmark: it reports, never asserts.
#include "engine/OpenMpRuntime.hpp"

#include <CLI/CLI.hpp>
#include <omp.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <vector>

namespace {

struct SyncOptions {
  int threads = 2;
  int iterations = 100000;  // operations per measurement
  int repeats = 5;          // measurements per operation
};

// Median over the repeats of (wall time of `iterations` operations) / iterations, us.
double median_us(const SyncOptions& o, const std::function<void(int)>& run) {
  std::vector<double> us;
  for (int r = 0; r < o.repeats; ++r) {
    const double t0 = omp_get_wtime();
    run(o.iterations);
    us.push_back((omp_get_wtime() - t0) / o.iterations * 1e6);
  }
  std::sort(us.begin(), us.end());
  return us[us.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Tumble: the cost of one OpenMP synchronisation on this machine"};
  SyncOptions o;
  app.add_option("--threads", o.threads, "team size")->check(CLI::Range(1, 1024));
  app.add_option("--iterations", o.iterations, "operations per measurement")->check(CLI::Range(1, 100000000));
  app.add_option("--repeats", o.repeats, "measurements per operation (the median is reported)")
      ->check(CLI::Range(1, 1000));
  CLI11_PARSE(app, argc, argv);
  omp_set_num_threads(o.threads);
  volatile int sink = 0;

  const double region = median_us(o, [&](int n) {
    for (int k = 0; k < n; ++k) {
#pragma omp parallel
      if (omp_get_thread_num() == 0) sink = sink + 1;
    }
  });
  const double barrier = median_us(o, [&](int n) {
#pragma omp parallel
    for (int k = 0; k < n; ++k) {
#pragma omp barrier
    }
  });
  const double single = median_us(o, [&](int n) {
#pragma omp parallel
    for (int k = 0; k < n; ++k) {
#pragma omp single
      sink = sink + 1;
    }
  });
  // A critical section per thread per iteration, with a barrier to keep the threads in step;
  // the barrier's own cost is taken off.
  const double critical = median_us(o, [&](int n) {
#pragma omp parallel
    for (int k = 0; k < n; ++k) {
#pragma omp critical(bench_sync)
      sink = sink + 1;
#pragma omp barrier
    }
  }) - barrier;

  std::printf("# OpenMP synchronisation on %d threads (%d operations a measurement, median of %d), %s\n", o.threads,
              o.iterations, o.repeats, tumble::openmp_runtime_name(tumble::openmp_runtime()));
  std::printf("| operation | us |\n|---|---|\n");
  std::printf("| parallel region (open and close) | %.2f |\n", region);
  std::printf("| barrier | %.2f |\n", barrier);
  std::printf("| single (with its barrier) | %.2f |\n", single);
  std::printf("| critical (per thread, uncontended order) | %.2f |\n", std::max(0.0, critical));
  std::printf("| a step that builds no lists: 1 region + 2 barriers + 1 single + 1 critical (before 7a109a1) | %.2f |\n",
              region + 2 * barrier + single + std::max(0.0, critical));
  return sink < 0;  // (never: keeps the writes)
}

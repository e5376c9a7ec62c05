// The process runs on the OpenMP runtime the build was configured for (CMakeLists.txt,
// TUMBLE_OPENMP_RUNTIME): a GCC build that meant to link libomp but picked up libgomp (or
// both) would pay a system call per barrier without saying so.
#include "engine/OpenMpRuntime.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <string>

namespace tumble {
namespace {

TEST(OpenMpRuntime, IsTheConfiguredOne) {
  EXPECT_EQ(openmp_runtime(), configured_openmp_runtime())
      << "running on " << openmp_runtime_name(openmp_runtime()) << ", configured for "
      << openmp_runtime_name(configured_openmp_runtime());
}

TEST(OpenMpRuntime, OnlyOneIsLoaded) { EXPECT_FALSE(two_openmp_runtimes_loaded()); }

TEST(OpenMpRuntime, NamesBoth) {
  EXPECT_EQ(std::string(openmp_runtime_name(OpenMpRuntime::Llvm)), "LLVM libomp");
  EXPECT_EQ(std::string(openmp_runtime_name(OpenMpRuntime::Gnu)), "GNU libgomp");
}

TEST(OpenMpRuntime, RunsATeamWithItsBarriers) {
  // The constructs the engine uses (a region, a barrier, a single, a named critical), on two
  // threads, whichever runtime provides them.
  std::atomic<int> arrived{0}, singles{0};
  int after_barrier[2] = {-1, -1}, in_critical = 0;
#pragma omp parallel num_threads(2)
  {
    arrived.fetch_add(1);
#pragma omp barrier
    after_barrier[omp_get_thread_num()] = arrived.load();
#pragma omp single
    singles.fetch_add(1);
#pragma omp critical(tumble_runtime_test)
    ++in_critical;
  }
  const int team = arrived.load();
  ASSERT_GE(team, 1);
  for (int t = 0; t < team; ++t) EXPECT_EQ(after_barrier[t], team);
  EXPECT_EQ(singles.load(), 1);
  EXPECT_EQ(in_critical, team);
}

}  // namespace
}  // namespace tumble

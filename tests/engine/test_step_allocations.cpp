// A step that does not rebuild the contact lists allocates no memory (issue 5: "no allocation
// per step"). Counted by replacing the global operator new in this test binary.
#include "TestWorlds.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long long> g_allocations{0};
}

// Every plain and nothrow form, so that each delete meets its own new (the sanitized build
// checks that); the aligned forms stay the library's, with their own deletes.
namespace {
void* counted_malloc(std::size_t size) noexcept {
  ++g_allocations;
  return std::malloc(size ? size : 1);
}
void* counted_or_throw(std::size_t size) {
  if (void* p = counted_malloc(size)) return p;
  throw std::bad_alloc();
}
}  // namespace
void* operator new(std::size_t size) { return counted_or_throw(size); }
void* operator new[](std::size_t size) { return counted_or_throw(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return counted_malloc(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return counted_malloc(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

using namespace tumble;
using namespace tumble::test;

TEST(StepAllocations, StepsWithoutAListBuildAllocateNothing) {
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    World w = drum_bed_world(7);
    for (int s = 0; s < 1500; ++s) ASSERT_FALSE(w.step());
    int quiet_steps = 0;
    long long at_builds = 0;
    for (int s = 0; s < 300; ++s) {
      const auto rebuilds = w.diagnostics().rebuilds;
      const long long before = g_allocations.load();
      ASSERT_FALSE(w.step());
      const long long allocated = g_allocations.load() - before;
      if (w.diagnostics().rebuilds == rebuilds) {
        ++quiet_steps;
        EXPECT_EQ(allocated, 0) << "step " << w.step_count() << ", " << threads << " thread(s)";
      } else {
        at_builds += allocated;
      }
    }
    EXPECT_GT(quiet_steps, 100) << threads << " thread(s)";  // most steps reuse the lists
    EXPECT_GT(at_builds, 0) << "the counter sees the list builds' allocations";
  }
}

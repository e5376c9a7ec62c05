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

namespace {

// One step, with the allocations it made and whether it built the lists.
struct CountedStep {
  bool problem = false;
  bool built = false;
  std::int64_t rebuilds_before = 0;  // list builds before this step
  long long allocated = 0;
};

CountedStep counted_step(World& w) {
  CountedStep c;
  c.rebuilds_before = w.diagnostics().rebuilds;
  const long long before = g_allocations.load();
  c.problem = static_cast<bool>(w.step());
  c.allocated = g_allocations.load() - before;
  c.built = w.diagnostics().rebuilds != c.rebuilds_before;
  return c;
}

}  // namespace

TEST(StepAllocations, TheCounterSeesAllocations) {
  const long long before = g_allocations.load();
  void* p = ::operator new(64);  // a direct call: not elided, unlike a new-expression
  ::operator delete(p);
  EXPECT_EQ(g_allocations.load() - before, 1);
}

TEST(StepAllocations, StepsWithoutAListBuildAllocateNothing) {
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    World w = drum_bed_world(7);
    for (int s = 0; s < 1500; ++s) ASSERT_FALSE(w.step());
    int quiet_steps = 0;
    for (int s = 0; s < 300; ++s) {
      const CountedStep c = counted_step(w);
      ASSERT_FALSE(c.problem);
      if (c.built) continue;
      ++quiet_steps;
      EXPECT_EQ(c.allocated, 0) << "step " << w.step_count() << ", " << threads << " thread(s)";
    }
    EXPECT_GT(quiet_steps, 100) << threads << " thread(s)";  // most steps reuse the lists
  }
}

TEST(StepAllocations, ListBuildsReuseTheirBuffersOnceTheListsHaveGrown) {
  // A list build carries the touching contacts over through buffers that it keeps, so a
  // build allocates only where some buffer must hold more than ever before (the pair list,
  // the grid's cells as the bed spreads, the wall candidates). Counted over the builds of a
  // dense rotating bed, leaving out the builds that sort the beads by cell (every
  // reorder_every_rebuilds-th: that allocates its permutation). Building the history arrays
  // anew, as the engine did before, costs at least five allocations per build.
  omp_set_num_threads(1);
  World w = drum_bed_world(7);
  for (int s = 0; s < 3000; ++s) ASSERT_FALSE(w.step());
  const int every = w.settings().reorder_every_rebuilds;
  int builds = 0;
  long long allocations = 0;
  for (int s = 0; s < 1500; ++s) {
    const CountedStep c = counted_step(w);
    ASSERT_FALSE(c.problem);
    if (!c.built) continue;
    if (every > 0 && c.rebuilds_before % every == 0) continue;  // a build that reorders the beads
    ++builds;
    allocations += c.allocated;
  }
  ASSERT_GT(builds, 100);
  EXPECT_LT(static_cast<double>(allocations) / builds, 0.5) << allocations << " allocations in " << builds << " list builds";
}

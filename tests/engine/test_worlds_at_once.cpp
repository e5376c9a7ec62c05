// Several worlds stepped at once, each from a thread of its own (a driver that runs many small
// cases, one per core): each keeps the thread count it was built with, whichever thread steps
// it, and gives the bits it gives alone.
#include "TestWorlds.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>
#include <thread>

using namespace tumble;
using namespace tumble::test;

namespace {

World drum_world_on(unsigned seed, int threads) {
  return drum_bed_world(seed, [threads](WorldSettings& s) { s.threads = threads; });
}

// The team the last step ran on: World::thread_run_firsts() has one entry per thread and one
// for the bead count.
int team_of(const World& w) { return static_cast<int>(w.thread_run_firsts().size()) - 1; }

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

// Steps w from a new thread whose own OpenMP setting is `callers_threads`; returns the team the
// world's last step ran on.
int team_when_stepped_from_a_thread_of(World& w, int callers_threads, int steps) {
  int team = 0;
  std::thread caller([&] {
    omp_set_num_threads(callers_threads);
    for (int s = 0; s < steps; ++s) EXPECT_FALSE(w.step());
    team = team_of(w);
  });
  caller.join();
  return team;
}

}  // namespace

TEST(WorldsAtOnce, AWorldKeepsItsThreadCountWhicheverThreadStepsIt) {
  const int saved = omp_get_max_threads();
  World one = drum_world_on(3, 1);
  EXPECT_EQ(team_when_stepped_from_a_thread_of(one, 2, 20), 1);
  World two = drum_world_on(3, 2);
  EXPECT_EQ(team_when_stepped_from_a_thread_of(two, 1, 20), 2);
  // A world built with threads 0 takes the caller's setting.
  World callers = drum_world_on(3, 0);
  EXPECT_EQ(team_when_stepped_from_a_thread_of(callers, 2, 20), 2);
  omp_set_num_threads(saved);
}

TEST(WorldsAtOnce, TwoWorldsSteppedAtOnceGiveTheBitsOfEachAlone) {
  const int saved = omp_get_max_threads();
  constexpr int kSteps = 600;
  const auto run = [](World& w) {
    for (int s = 0; s < kSteps; ++s) EXPECT_FALSE(w.step());
  };
  // Alone, one after the other, on this thread.
  World a_alone = drum_world_on(3, 1), b_alone = drum_world_on(4, 2);
  run(a_alone);
  run(b_alone);
  // At once, each from a thread of its own (one on 1 thread, one on a team of 2).
  World a = drum_world_on(3, 1), b = drum_world_on(4, 2);
  std::thread ta([&] { run(a); }), tb([&] { run(b); });
  ta.join();
  tb.join();
  EXPECT_GT(a.diagnostics().bead_contacts, 50);  // a dense, colliding bed
  for (const auto& [alone, at_once] : {std::pair<const World*, const World*>{&a_alone, &a}, {&b_alone, &b}}) {
    EXPECT_TRUE(same_bits(alone->beads().x, at_once->beads().x));
    EXPECT_TRUE(same_bits(alone->beads().v, at_once->beads().v));
    EXPECT_TRUE(same_bits(alone->beads().w, at_once->beads().w));
  }
  EXPECT_EQ(team_of(a), 1);
  EXPECT_EQ(team_of(b), 2);
  omp_set_num_threads(saved);
}

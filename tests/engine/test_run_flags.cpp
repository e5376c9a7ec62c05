// The per-thread flags that replace the barrier between the force stage and the accumulation
// (engine/RunFlags.hpp): a waiter returns only once every thread below it has raised its flag
// with this step's token, and then sees what they wrote before raising it.
#include "engine/RunFlags.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <vector>

using namespace tumble;

TEST(RunFlags, AWaiterSeesWhatTheThreadsBelowWroteBeforeRaising) {
  constexpr int kThreads = 3, kSteps = 2000;
  RunFlags flags;
  flags.reserve(kThreads);
  std::vector<long> written(kThreads * 64, 0);  // thread t's value at [64 t]
  std::atomic<int> wrong{0};
  for (std::uint64_t token = 1; token <= kSteps; ++token) {
#pragma omp parallel num_threads(kThreads)
    {
      const int me = omp_get_thread_num(), team = omp_get_num_threads();
      written[64 * me] = static_cast<long>(token) * (me + 1);  // plain stores, before the raise
      flags.raise(me, token);
      flags.wait_below(me, token);
      for (int u = 0; u < me && u < team; ++u)
        if (written[64 * u] != static_cast<long>(token) * (u + 1)) ++wrong;
    }
  }
  EXPECT_EQ(wrong.load(), 0);
}

TEST(RunFlags, AFlagOfAnEarlierStepDoesNotCount) {
  RunFlags flags;
  flags.reserve(2);
  flags.raise(0, 6);
  std::atomic<bool> returned{false};
#pragma omp parallel num_threads(2)
  {
    if (omp_get_thread_num() == 1) {
      flags.wait_below(1, 7);  // thread 0's flag says step 6: must wait for 7
      returned = true;
    } else {
      // Thread 1 must still be waiting a while after it started (it cannot return before 7).
      const double until = omp_get_wtime() + 0.05;
      while (omp_get_wtime() < until) {
      }
      EXPECT_FALSE(returned.load());
      flags.raise(0, 7);
    }
  }
  EXPECT_TRUE(returned.load());
  // Growing the team keeps the flags raised so far.
  flags.reserve(4);
  flags.wait_below(1, 7);  // returns at once: thread 0's flag still holds 7
}

#pragma once
// One flag per thread of a team, raised when the thread's run has finished a stage of the
// present step, so that a thread can wait for the runs it depends on instead of for the whole
// team at a barrier.
//
// Used between the pipelined sweep's head drift and the runs below that read it, and between
// the force stage and the sums of slots (World::run_stages_of_step): the beads of thread t's
// run whose second sides are in their slots (those near the cut below the run,
// engine/SecondSideSink.hpp) need the slots that the threads below t wrote in their force
// stage; t's other beads are complete when its own force stage is. Thread t - 1 finishes them
// once the threads below it are done and t has raised its flag for its head summed, where a
// barrier made every thread wait for the slowest (drum100, 2 threads, 18 December: the upper
// thread waited 8.4 us a step there).
//
// A flag holds the token of the step it was raised in; tokens only grow, so a flag of an
// earlier step never reads as raised. Release on raise, acquire on wait: what the thread
// wrote before raising is seen by the waiter.
#include <atomic>
#include <cstdint>
#include <memory>
#include <thread>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace tumble {

class RunFlags {
 public:
  // Room for a team of threads (the flags kept; call outside a parallel region).
  void reserve(int threads) {
    if (threads <= size_) return;
    auto grown = std::make_unique<Flag[]>(static_cast<std::size_t>(threads));
    for (int t = 0; t < size_; ++t) grown[t].token.store(flags_[t].token.load());
    flags_ = std::move(grown);
    size_ = threads;
  }
  void raise(int t, std::uint64_t token) { flags_[t].token.store(token, std::memory_order_release); }
  // Returns once threads [0, t) have raised their flags with token (spins: the team's threads
  // are running, as at a barrier; yields after a while, should the machine be oversubscribed).
  void wait_below(int t, std::uint64_t token) const {
    for (int u = 0; u < t; ++u) wait(u, token);
  }
  // Returns once thread u has raised its flag with token (the same way).
  void wait_on(int u, std::uint64_t token) const { wait(u, token); }
  // Returns once threads (t, team) have raised their flags with token (the same way).
  void wait_above(int t, int team, std::uint64_t token) const {
    for (int u = t + 1; u < team; ++u) wait(u, token);
  }

 private:
  void wait(int u, std::uint64_t token) const {
    for (int spins = 0; flags_[u].token.load(std::memory_order_acquire) != token; ++spins) {
      if (spins < 4096) {
#if defined(__x86_64__) || defined(__i386__)
        _mm_pause();
#endif
      } else {
        std::this_thread::yield();
      }
    }
  }
  struct alignas(64) Flag {  // a line each: raising one does not disturb a waiter on another
    std::atomic<std::uint64_t> token{0};
  };
  std::unique_ptr<Flag[]> flags_;
  int size_ = 0;
};

}  // namespace tumble

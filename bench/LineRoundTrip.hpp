#pragma once
// Two threads, each held to its own CPU, taking turns (bench_lines; bench_engine's round trip
// before each team's measurement): the round trip of one cache line between two CPUs, ns.
//
// Why it is measured next to every speed-up: the development VM's host moves its two virtual
// CPUs between nearby cores and distant ones. In one hour of 21 December the round trip read
// 80-110 ns, then 520-630 ns from one minute to the next, and drum100's 2-thread speed-up fell
// from 1.93-1.98 to 1.68-1.73 with it, the 1-thread rates unchanged (docs/performance.md, "The
// two CPUs' distance"). A speed-up without the distance it ran at cannot be compared.
#include "bench/CpuAffinity.hpp"
#include "bench/Median.hpp"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <exception>
#include <thread>
#include <utility>
#include <vector>

namespace tumble {

// Runs a(k) on cpus[0] and b(k) on cpus[1] for k = 0 .. handoffs-1, strictly in turn
// (a(0), b(0), a(1), b(1), ...), each thread held to its CPU (the calling thread is a's, and
// gets its old CPUs back). Throws, naming the CPU, if the process may not use one of them.
template <class A, class B>
void in_turn(const std::vector<int>& cpus, int handoffs, A&& a, B&& b) {
  constexpr std::uint64_t kAbort = ~std::uint64_t{0};
  struct alignas(64) Flag {
    std::atomic<std::uint64_t> turn{0};
  } flag;
  std::exception_ptr failure;
  auto body = [&](int cpu, int parity, auto& work) {
    try {
      CpuPin pin(cpu);
      for (int k = 0; k < handoffs; ++k) {
        const std::uint64_t mine = 2 * static_cast<std::uint64_t>(k) + static_cast<std::uint64_t>(parity);
        std::uint64_t now;
        while ((now = flag.turn.load(std::memory_order_acquire)) != mine && now != kAbort) {
        }
        if (now == kAbort) return;
        work(k);
        flag.turn.store(mine + 1, std::memory_order_release);
      }
    } catch (...) {
      failure = std::current_exception();  // (only a CPU this process may not use throws, before any turn)
      flag.turn.store(kAbort, std::memory_order_release);
    }
  };
  std::thread second([&] { body(cpus[1], 1, b); });
  body(cpus[0], 0, a);
  second.join();
  if (failure) std::rethrow_exception(failure);
}

// The median over handoffs of one turn's round trip (a flag written on cpu_a, then on cpu_b,
// then on cpu_a again), ns.
inline double line_round_trip_ns(int cpu_a, int cpu_b, int handoffs) {
  std::vector<double> trip;
  trip.reserve(static_cast<std::size_t>(handoffs));
  std::chrono::steady_clock::time_point t0;
  in_turn(
      std::vector<int>{cpu_a, cpu_b}, handoffs,
      [&](int k) {
        const auto now = std::chrono::steady_clock::now();
        if (k > 0) trip.push_back(std::chrono::duration<double, std::nano>(now - t0).count());
        t0 = now;
      },
      [](int) {});
  return median_of(std::move(trip));
}

}  // namespace tumble

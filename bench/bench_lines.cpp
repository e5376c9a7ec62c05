// What a cache line costs when it moves between two CPUs: the price a team pays at the cut
// between two threads' runs, where one thread reads the beads that the other has just drifted
// and writes second sides that the other then sums (engine/ThreadRuns.hpp,
// engine/SecondSideSink.hpp). Two threads, each held to one CPU, hand a buffer of lines back
// and forth; every row is the median over the hand-offs of one pass's time over the buffer,
// per line, in nanoseconds:
//   - round trip: one line written by each thread in turn (a flag passed back and forth); half
//     of it is one line's trip from one core's cache to the other's;
//   - read, own lines: the reader reads lines it wrote itself (its cache; the baseline);
//   - read, lines the other CPU wrote: the sweep's reads of the far side's centres and speeds;
//   - write, own lines: the writer writes lines that only it holds;
//   - write, lines the other CPU read: the drift's writes to beads that the far side's sweep read
//     in the last step (each write must first take the line from the other cache).
// The reads are independent loads, one per line, as the sweep issues them (so several lines
// are in flight at once): a row is the cost per line of a pass, not one line's latency. Each
// pass runs over the lines in order (the hardware's prefetchers follow it) and in a scattered
// order (a fixed shuffle, like the sweep's gathers of partners).
// Then the time each CPU does not run (bench/CpuGaps.hpp): each CPU alone, then both at once,
// the share of a spinning thread's time lost in gaps longer than 2 us, their rate and mean.
// A benchmark: it reports, never asserts.
#include "bench/CpuAffinity.hpp"
#include "bench/CpuGaps.hpp"
#include "bench/LineRoundTrip.hpp"
#include "bench/Median.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace {

constexpr std::size_t kLine = 64;  // bytes
constexpr std::size_t kDoublesPerLine = kLine / sizeof(double);

struct LineOptions {
  int lines = 256;        // lines in the buffer (about the cut of drum100's runs: a few hundred)
  int handoffs = 20000;   // passes per measurement
  std::vector<int> cpus;  // the two CPUs (default: the first two the process may use)
  double gap_seconds = 1;  // s, each of the three gap counts (0: none)
};

constexpr double kGapThreshold = 2e-6;  // s: a step between two clock reads longer than this is a gap

using tumble::in_turn;
using tumble::median_of;
using Clock = std::chrono::steady_clock;

double ns_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::nano>(Clock::now() - t0).count();
}

// A buffer of whole lines (each line's first double is the one touched).
class Lines {
 public:
  // scattered: the passes visit the lines in a fixed shuffled order (else in order).
  Lines(int lines, bool scattered) : data_(static_cast<std::size_t>(lines) * kDoublesPerLine + kDoublesPerLine) {
    // Aligned to a line inside the vector.
    const auto address = reinterpret_cast<std::uintptr_t>(data_.data());
    first_ = data_.data() + (kLine - address % kLine) % kLine / sizeof(double);
    offset_.resize(static_cast<std::size_t>(lines));
    for (std::size_t k = 0; k < offset_.size(); ++k) offset_[k] = k * kDoublesPerLine;
    if (scattered) std::shuffle(offset_.begin(), offset_.end(), std::mt19937(12345));
  }
  // One store per line; returns once every store has reached the cache (a full fence: the
  // stores leave the store buffer only when each line is this core's to write).
  void write(double value) {
    for (std::size_t k = 0; k < offset_.size(); ++k) first_[offset_[k]] = value + static_cast<double>(k);
    std::atomic_thread_fence(std::memory_order_seq_cst);
  }
  // One load per line, independent of each other.
  double read() const {
    double sum = 0;
    for (const std::size_t o : offset_) sum += first_[o];
    return sum;
  }
  std::size_t size() const { return offset_.size(); }

 private:
  std::vector<double> data_;
  double* first_ = nullptr;
  std::vector<std::size_t> offset_;  // each pass's lines, in its order (doubles from first_)
};

struct PassCosts {  // ns per line, medians
  double read_own = 0, read_far = 0, write_own = 0, write_shared = 0;
};

// The four passes' costs per line over a buffer of o.lines lines, visited in order or scattered.
PassCosts pass_costs(const LineOptions& o, bool scattered) {
  Lines buffer(o.lines, scattered);
  volatile double sink = 0;
  const double per_line = static_cast<double>(buffer.size());
  // Reads: the second CPU writes the buffer, the first reads it (twice: the other's lines,
  // then its own copies, now in its cache).
  std::vector<double> read_far, read_own;
  in_turn(
      o.cpus, o.handoffs,
      [&](int k) {
        if (k == 0) return;  // (the first CPU's turn before any write)
        Clock::time_point t0 = Clock::now();
        sink = sink + buffer.read();
        read_far.push_back(ns_since(t0) / per_line);
        t0 = Clock::now();
        sink = sink + buffer.read();
        read_own.push_back(ns_since(t0) / per_line);
      },
      [&](int k) { buffer.write(k); });
  // Writes: the second CPU reads the buffer, the first writes it (twice: lines the other has
  // read, then lines only it holds).
  std::vector<double> write_shared, write_own;
  in_turn(
      o.cpus, o.handoffs,
      [&](int k) {
        if (k == 0) return;
        Clock::time_point t0 = Clock::now();
        buffer.write(k);
        write_shared.push_back(ns_since(t0) / per_line);
        t0 = Clock::now();
        buffer.write(k + 1);
        write_own.push_back(ns_since(t0) / per_line);
      },
      [&](int) { sink = sink + buffer.read(); });

  return {median_of(read_own), median_of(read_far), median_of(write_own), median_of(write_shared)};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Tumble: what a cache line costs when it moves between two CPUs"};
  LineOptions o;
  app.add_option("--lines", o.lines, "lines in the handed buffer (64 bytes each)")->check(CLI::Range(1, 1 << 20));
  app.add_option("--handoffs", o.handoffs, "passes per measurement (the median is reported)")
      ->check(CLI::Range(1, 10000000));
  app.add_option("--gap-seconds", o.gap_seconds,
                 "seconds of each count of the gaps in a CPU's time (each CPU alone, then both at once; 0: none)")
      ->check(CLI::Range(0.0, 600.0));
  app.add_option("--cpus", o.cpus, "the two CPUs, e.g. 0,1 (default: the first two this process may use)")
      ->delimiter(',')
      ->expected(2);
  CLI11_PARSE(app, argc, argv);
  try {
    if (o.cpus.empty()) {
      const std::vector<int> allowed = tumble::CpuPin::allowed();
      if (allowed.size() < 2) {
        std::fprintf(stderr, "bench_lines: --cpus: this process may use %zu CPU(s); two are needed\n", allowed.size());
        return 2;
      }
      o.cpus = {allowed[0], allowed[1]};
    }
    if (o.cpus[0] == o.cpus[1]) {
      std::fprintf(stderr, "bench_lines: --cpus: the two CPUs must differ (got %d twice)\n", o.cpus[0]);
      return 2;
    }
    const double trip = tumble::line_round_trip_ns(o.cpus[0], o.cpus[1], o.handoffs);
    const PassCosts ordered = pass_costs(o, false), scattered = pass_costs(o, true);
    std::printf("# Cache lines between CPU %d and CPU %d (%d lines of 64 bytes, median of %d hand-offs)\n", o.cpus[0],
                o.cpus[1], o.lines, o.handoffs);
    std::printf("| operation | ns, lines in order | ns, lines scattered |\n|---|---|---|\n");
    std::printf("| round trip of one line (a flag there and back) | %.1f | - |\n", trip);
    std::printf("| read, own lines, per line | %.2f | %.2f |\n", ordered.read_own, scattered.read_own);
    std::printf("| read, lines the other CPU wrote, per line | %.2f | %.2f |\n", ordered.read_far, scattered.read_far);
    std::printf("| write, own lines, per line | %.2f | %.2f |\n", ordered.write_own, scattered.write_own);
    std::printf("| write, lines the other CPU read, per line | %.2f | %.2f |\n", ordered.write_shared,
                scattered.write_shared);
    if (o.gap_seconds > 0) {
      const tumble::CpuGaps alone_a = tumble::cpu_gaps({o.cpus[0]}, o.gap_seconds, kGapThreshold)[0];
      const tumble::CpuGaps alone_b = tumble::cpu_gaps({o.cpus[1]}, o.gap_seconds, kGapThreshold)[0];
      const std::vector<tumble::CpuGaps> both = tumble::cpu_gaps(o.cpus, o.gap_seconds, kGapThreshold);
      std::printf("\n# Time a spinning thread held to a CPU does not run: gaps over %.0f us between clock reads, "
                  "%g s a count\n",
                  1e6 * kGapThreshold, o.gap_seconds);
      std::printf("| CPU | counted | share of the time lost, %% | gaps per second | mean gap, us |\n|---|---|---|---|---|\n");
      const auto row = [](int cpu, const char* when, const tumble::CpuGaps& g) {
        std::printf("| %d | %s | %.2f | %.0f | %.1f |\n", cpu, when, 100 * g.lost_share(), g.per_second(),
                    g.mean_gap_us());
      };
      row(o.cpus[0], "alone", alone_a);
      row(o.cpus[1], "alone", alone_b);
      row(o.cpus[0], "both at once", both[0]);
      row(o.cpus[1], "both at once", both[1]);
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_lines: --cpus: %s\n", e.what());
    return 2;
  }
}

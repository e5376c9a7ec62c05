#pragma once
// The median of a benchmark's repeats (the upper of the two middle values for an even count;
// 0 for none), as every table of bench_engine, bench_lines and bench/LineRoundTrip.hpp reports.
#include <algorithm>
#include <vector>

namespace tumble {

inline double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace tumble

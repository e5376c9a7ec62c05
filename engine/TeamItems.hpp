#pragma once
// Whether a light per-item loop of a list build is worth a team of threads. Such a loop costs a
// few nanoseconds an item (a sort's counts, a copy, a scatter, zeroing); below kTeamItems items
// one thread finishes it sooner than a team's fork and barriers and the lines that then move
// between the cores' caches cost. On the 2-vCPU development VM with the CPUs apart, drum100's
// cell sort (2,734 beads) took 25.5 us on 2 threads against 12 on one, and the sort of its
// 14,000 candidate pairs 25.8 us against 12.6 (22 December, docs/performance.md, "The list
// build on two threads"). The result never depends on it: every such loop gives the same items
// in the same order on any team.
#include <cstddef>

namespace tumble {

inline constexpr std::size_t kTeamItems = std::size_t{1} << 15;

inline bool team_pays_off(std::size_t items) { return items >= kTeamItems; }

}  // namespace tumble

#pragma once
// Whether a list build's counting sort of `items` is worth a team of threads
// (engine/CountingSort.hpp). A team's sort holds six barriers and reads every thread's counts
// of every bin; below kTeamItems items one thread sorts sooner. On the 2-vCPU development VM
// with the CPUs apart, drum100's cell sort (2,734 beads) took 25.5 us on 2 threads against
// 12-17 us on one, and the sorts of its 14,000 candidate pairs cost the same either way
// (22 December, docs/performance.md, "The steps that build lists"). Loops that read the beads'
// own state stay on the team: each thread then reads the lines its own stages wrote (drum100's
// copy into cell order took 9.2 us on the team against 12.4 on one thread). The result never
// depends on it: the sort gives the same slots on any team.
#include <cstddef>

namespace tumble {

inline constexpr std::size_t kTeamItems = std::size_t{1} << 15;

inline bool team_pays_off(std::size_t items) { return items >= kTeamItems; }

}  // namespace tumble

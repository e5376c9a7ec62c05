#include "engine/ContactLists.hpp"

#include "engine/CountingSort.hpp"
#include "engine/FlatPatch.hpp"

#include <algorithm>

namespace tumble {

namespace {

// CSR offsets of a (first, second)-sorted pair list over its first members: start[i] is the
// first entry whose first member is at least i. Each entry fills the offsets of the beads after
// its predecessor's first member up to its own, so the entries run in parallel.
template <class PairVector>
void first_offsets(const PairVector& pair, std::size_t beads, std::vector<int>& start) {
  start.resize(beads + 1);
  const std::ptrdiff_t m = static_cast<std::ptrdiff_t>(pair.size());
  const std::ptrdiff_t end = static_cast<std::ptrdiff_t>(beads);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t k = 0; k <= m; ++k) {
    const std::ptrdiff_t before = k == 0 ? -1 : pair[k - 1].first;
    const std::ptrdiff_t own = k == m ? end : pair[k].first;
    for (std::ptrdiff_t i = before + 1; i <= own; ++i) start[i] = static_cast<int>(k);
  }
}

// Where key sits in a (first, second)-sorted pair list whose CSR offsets over first members
// are start (beads + 1 of them), or -1 when it is not there.
template <class PairVector>
std::ptrdiff_t find_pair(const PairVector& pair, const std::vector<int>& start, const std::pair<int, int>& key) {
  const std::size_t i = static_cast<std::size_t>(key.first);
  if (i + 1 >= start.size()) return -1;
  const auto begin = pair.begin() + start[i], end = pair.begin() + start[i + 1];
  const auto at = std::lower_bound(begin, end, key);
  return at == end || *at != key ? -1 : at - pair.begin();
}

}  // namespace

void BeadPairList::collect_touching(std::vector<Touching>& out) const {
  out.clear();
  for (std::size_t k = 0; k < pair.size(); ++k)
    if (touching[k]) out.push_back({pair[k], history(k)});
}

void BeadPairList::assign_touching(const std::vector<Touching>& contacts) {
  const std::size_t m = contacts.size();
  pair.resize(m);
  tangential_spring.resize(m);
  rolling_spring.resize(keeps_rolling_spring ? m : 0);
  touching.assign(m, 1);
  for (std::size_t k = 0; k < m; ++k) {
    pair[k] = contacts[k].pair;
    set_history(k, contacts[k].history);
  }
  second_side.assign(m, {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()});
  second_slot.resize(m);
  for (std::size_t k = 0; k < m; ++k) second_slot[k] = static_cast<int>(k);  // stale until the next rebuild
  slot_pair = second_slot;
  first_partner.clear();
}

void BeadPairList::rebuild(std::vector<std::pair<int, int>>& new_pairs, std::size_t beads) {
  // The old list moves to the spare buffers (new_pairs receives the old pairs), the new one
  // takes its place.
  pair.swap(new_pairs);
  const std::vector<std::pair<int, int>>& old_pair = new_pairs;
  old_touching_.swap(touching);
  old_tangential_spring_.swap(tangential_spring);
  old_rolling_spring_.swap(rolling_spring);
  const std::ptrdiff_t m = static_cast<std::ptrdiff_t>(pair.size());
  first_offsets(pair, beads, first_start);
  tangential_spring.resize(m);
  rolling_spring.resize(keeps_rolling_spring ? m : 0);
  touching.resize(m);
  second_side.resize(m);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t b = 0; b < m; ++b) {
    tangential_spring[b].setZero();
    if (keeps_rolling_spring) rolling_spring[b].setZero();
    touching[b] = 0;  // (a slot is read only while its pair touches: no zeroing needed)
  }
  // Each touching contact of the old list finds its own slot among its first bead's new pairs
  // (sorted), so the contacts carry over in parallel; a pair no longer a candidate is dropped.
  const std::ptrdiff_t old_m = static_cast<std::ptrdiff_t>(old_pair.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t k = 0; k < old_m; ++k) {
    if (!old_touching_[k]) continue;
    const std::ptrdiff_t b = find_pair(pair, first_start, old_pair[k]);
    if (b < 0) continue;
    tangential_spring[b] = old_tangential_spring_[k];
    if (keeps_rolling_spring) rolling_spring[b] = old_rolling_spring_[k];
    touching[b] = 1;
  }
  // The second sides' order: the pairs sorted by second bead, stable in pair index.
  counting_sort(
      pair.size(), beads, [&](std::ptrdiff_t k) { return pair[k].second; }, second_start, second_slot, thread_fill_);
  slot_pair.resize(m);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t k = 0; k < m; ++k) slot_pair[second_slot[k]] = static_cast<int>(k);
  // A bead's slots are in pair order, and the pairs are sorted by first bead: its first slot's
  // pair has its smallest partner.
  first_partner.resize(beads);
  const std::ptrdiff_t nb = static_cast<std::ptrdiff_t>(beads);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t j = 0; j < nb; ++j)
    first_partner[j] = second_start[j] < second_start[j + 1] ? pair[slot_pair[second_start[j]]].first
                                                             : static_cast<int>(j);
}

void WallCandidateList::collect_touching(std::vector<Touching>& out) const {
  out.clear();
  for (std::size_t k = 0; k < pair.size(); ++k)
    if (touching[k]) out.push_back({pair[k], slots[k]});
}

void WallCandidateList::assign_touching(const std::vector<Touching>& contacts) {
  const std::size_t m = contacts.size();
  pair.resize(m);
  slots.resize(m);
  touching.assign(m, 0);
  for (std::size_t k = 0; k < m; ++k) {
    pair[k] = contacts[k].pair;
    // The active slots first, in their order (the order in which a new contact looks for the
    // history to take over), as the force stage leaves them.
    slots[k] = {};
    for (const WallContactSlot& slot : contacts[k].slots)
      if (slot.active) slots[k][touching[k]++] = slot;
  }
  triangle_start.assign(m + 1, 0);
  triangles.clear();
}

std::size_t WallCandidateList::flat_patches() const {
  std::size_t n = 0;
  for (std::size_t k = 0; k + 1 < triangle_start.size(); ++k)
    n += triangle_start[k + 1] - triangle_start[k] == 1 && is_flat_patch_entry(triangles[triangle_start[k]]);
  return n;
}

void WallCandidateList::rebuild(WallCandidates& found, std::size_t beads) {
  // The old list moves to the spare buffers (found receives the old pairs and triangles), the
  // new one takes its place. Each touching candidate of the old list finds its own place among
  // its bead's new candidates (sorted by body), so the slots carry over in parallel, as the
  // bead pairs' histories do; a candidate no longer found is dropped. (A serial merge walk did
  // this before: on 2 threads it took 142 us a build of drum100, more than on one, as it read
  // every slot the other thread's force stage had written.)
  pair.swap(found.pair);
  triangle_start.swap(found.triangle_start);
  triangles.swap(found.triangles);
  old_slots_.swap(slots);
  old_touching_.swap(touching);
  const std::vector<std::pair<int, int>>& old_pair = found.pair;
  first_offsets(pair, beads, bead_start);
  const std::ptrdiff_t m = static_cast<std::ptrdiff_t>(pair.size());
  const std::ptrdiff_t old_m = static_cast<std::ptrdiff_t>(old_pair.size());
  slots.resize(m);
  touching.resize(m);
#pragma omp parallel
  {
#pragma omp for schedule(static)
    for (std::ptrdiff_t b = 0; b < m; ++b) {
      slots[b] = {};
      touching[b] = 0;
    }
#pragma omp for schedule(static)
    for (std::ptrdiff_t k = 0; k < old_m; ++k) {
      if (!old_touching_[k]) continue;
      const std::ptrdiff_t b = find_pair(pair, bead_start, old_pair[k]);
      if (b < 0) continue;
      slots[b] = old_slots_[k];
      touching[b] = old_touching_[k];
    }
  }
}

void remap_beads(BeadPairList& list, const std::vector<int>& map) {
  // Map, drop removed beads, keep i < j (a pair whose beads swap roles gets its history
  // negated: the spring is body 1's displacement relative to body 2, and the rolling spring
  // body 1's torque), then sort again by (i, j). Only touching pairs hold a history; the
  // others come back at the rebuild that must follow.
  std::vector<BeadPairList::Touching> kept;
  list.collect_touching(kept);
  std::size_t out = 0;
  for (auto& c : kept) {
    int i = map[c.pair.first], j = map[c.pair.second];
    if (i < 0 || j < 0) continue;
    if (i > j) {
      std::swap(i, j);
      c.history.tangential_spring = -c.history.tangential_spring;
      c.history.rolling_spring = -c.history.rolling_spring;
    }
    c.pair = {i, j};
    kept[out++] = c;
  }
  kept.resize(out);
  std::sort(kept.begin(), kept.end(), [](const auto& p, const auto& q) { return p.pair < q.pair; });
  list.assign_touching(kept);
}

void remap_beads(WallCandidateList& list, const std::vector<int>& map) {
  std::vector<WallCandidateList::Touching> kept;
  list.collect_touching(kept);
  std::size_t out = 0;
  for (auto& c : kept) {
    const int i = map[c.pair.first];
    if (i < 0) continue;
    c.pair.first = i;
    kept[out++] = c;
  }
  kept.resize(out);
  std::sort(kept.begin(), kept.end(), [](const auto& p, const auto& q) { return p.pair < q.pair; });
  list.assign_touching(kept);
}

}  // namespace tumble

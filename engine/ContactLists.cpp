#include "engine/ContactLists.hpp"

#include <algorithm>

namespace tumble {

namespace {

// Merge-walks two sorted key lists, moving per-key data from old to new where keys match.
template <class Key, class MoveFn>
void carry_over(const std::vector<Key>& old_keys, const std::vector<Key>& new_keys, MoveFn move) {
  std::size_t a = 0;
  for (std::size_t b = 0; b < new_keys.size(); ++b) {
    while (a < old_keys.size() && old_keys[a] < new_keys[b]) ++a;
    if (a < old_keys.size() && old_keys[a] == new_keys[b]) move(a, b);
  }
}

}  // namespace

void BeadPairList::rebuild(std::vector<std::pair<int, int>>& new_pairs, std::size_t beads) {
  std::vector<ContactHistory> h(new_pairs.size());
  std::vector<std::uint8_t> t(new_pairs.size(), 0);
  carry_over(pair, new_pairs, [&](std::size_t a, std::size_t b) {
    h[b] = history[a];
    t[b] = touching[a];
  });
  pair.swap(new_pairs);
  history.swap(h);
  touching.swap(t);
  force_on_i.assign(pair.size(), Eigen::Vector3d::Zero());
  torque_on_j.assign(pair.size(), Eigen::Vector3d::Zero());
  first_start.assign(beads + 1, 0);
  second_start.assign(beads + 1, 0);
  for (const auto& [i, j] : pair) {
    ++first_start[i + 1];
    ++second_start[j + 1];
  }
  for (std::size_t k = 0; k < beads; ++k) {
    first_start[k + 1] += first_start[k];
    second_start[k + 1] += second_start[k];
  }
  second_entry.resize(pair.size());
  std::vector<int> fill(second_start.begin(), second_start.end() - 1);
  for (std::size_t k = 0; k < pair.size(); ++k) second_entry[fill[pair[k].second]++] = static_cast<int>(k);
}

void WallCandidateList::rebuild(WallCandidates& found, std::size_t beads) {
  std::vector<std::pair<int, int>>& new_pairs = found.pair;
  std::vector<std::array<WallContactSlot, kSlots>> s(new_pairs.size());
  std::vector<std::uint8_t> t(new_pairs.size(), 0);
  carry_over(pair, new_pairs, [&](std::size_t a, std::size_t b) {
    s[b] = slots[a];
    t[b] = touching[a];
  });
  pair.swap(new_pairs);
  triangle_start.swap(found.triangle_start);
  triangles.swap(found.triangles);
  slots.swap(s);
  touching.swap(t);
  bead_start.assign(beads + 1, 0);
  for (const auto& [bead, body] : pair) ++bead_start[bead + 1];
  for (std::size_t k = 0; k < beads; ++k) bead_start[k + 1] += bead_start[k];
}

void remap_beads(BeadPairList& list, const std::vector<int>& map) {
  // Map, drop removed beads, keep i < j (a pair whose beads swap roles gets its history
  // negated: the spring is body 1's displacement relative to body 2, and the rolling spring
  // body 1's torque), then sort again by (i, j).
  struct Entry {
    std::pair<int, int> pair;
    ContactHistory history;
    std::uint8_t touching;
  };
  std::vector<Entry> kept;
  kept.reserve(list.pair.size());
  bool sorted = true;
  for (std::size_t a = 0; a < list.pair.size(); ++a) {
    int i = map[list.pair[a].first], j = map[list.pair[a].second];
    if (i < 0 || j < 0) continue;
    ContactHistory h = list.history[a];
    if (i > j) {
      std::swap(i, j);
      h.tangential_spring = -h.tangential_spring;
      h.rolling_spring = -h.rolling_spring;
    }
    if (!kept.empty() && !(kept.back().pair < std::make_pair(i, j))) sorted = false;
    kept.push_back({{i, j}, h, list.touching[a]});
  }
  if (!sorted) std::sort(kept.begin(), kept.end(), [](const Entry& p, const Entry& q) { return p.pair < q.pair; });
  list.pair.resize(kept.size());
  list.history.resize(kept.size());
  list.touching.resize(kept.size());
  for (std::size_t k = 0; k < kept.size(); ++k) {
    list.pair[k] = kept[k].pair;
    list.history[k] = kept[k].history;
    list.touching[k] = kept[k].touching;
  }
}

void remap_beads(WallCandidateList& list, const std::vector<int>& map) {
  std::vector<std::size_t> kept;
  kept.reserve(list.pair.size());
  for (std::size_t a = 0; a < list.pair.size(); ++a)
    if (map[list.pair[a].first] >= 0) kept.push_back(a);
  const auto key = [&](std::size_t a) { return std::make_pair(map[list.pair[a].first], list.pair[a].second); };
  std::stable_sort(kept.begin(), kept.end(), [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
  std::vector<std::pair<int, int>> pair(kept.size());
  std::vector<std::array<WallContactSlot, WallCandidateList::kSlots>> slots(kept.size());
  std::vector<std::uint8_t> touching(kept.size());
  for (std::size_t k = 0; k < kept.size(); ++k) {
    pair[k] = key(kept[k]);
    slots[k] = list.slots[kept[k]];
    touching[k] = list.touching[kept[k]];
  }
  list.pair.swap(pair);
  list.slots.swap(slots);
  list.touching.swap(touching);
  list.triangle_start.assign(list.pair.size() + 1, 0);  // stale until the rebuild that must follow
  list.triangles.clear();
}

}  // namespace tumble

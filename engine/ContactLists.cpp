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
  std::size_t k = 0;
  for (std::size_t a = 0; a < list.pair.size(); ++a) {
    const int i = map[list.pair[a].first], j = map[list.pair[a].second];
    if (i < 0 || j < 0) continue;
    list.pair[k] = {i, j};
    list.history[k] = list.history[a];
    list.touching[k] = list.touching[a];
    ++k;
  }
  list.pair.resize(k);
  list.history.resize(k);
  list.touching.resize(k);
}

void remap_beads(WallCandidateList& list, const std::vector<int>& map) {
  std::size_t k = 0;
  for (std::size_t a = 0; a < list.pair.size(); ++a) {
    const int i = map[list.pair[a].first];
    if (i < 0) continue;
    list.pair[k] = {i, list.pair[a].second};
    list.slots[k] = list.slots[a];
    list.touching[k] = list.touching[a];
    ++k;
  }
  list.pair.resize(k);
  list.slots.resize(k);
  list.touching.resize(k);
  list.triangle_start.assign(k + 1, 0);  // stale until the rebuild that must follow
  list.triangles.clear();
}

}  // namespace tumble

// The contact lists' CSR offsets and second-bead slots are built in parallel; they must be
// exactly what a serial counting sort gives, whatever the thread count (the accumulation
// stage sums in slot order, so a slot out of place changes the bits of every run).
#include "engine/ContactLists.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <random>

using namespace tumble;

namespace {

// Sorted pairs i < j over `beads` beads; beads [0, 5) and the last 7 hold no pair as the first.
std::vector<std::pair<int, int>> random_pairs(int beads, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> first(5, beads - 8), gap(1, 40);
  std::vector<std::pair<int, int>> p;
  for (int k = 0; k < count; ++k) {
    const int i = first(rng);
    p.emplace_back(i, std::min(beads - 1, i + gap(rng)));
  }
  std::sort(p.begin(), p.end());
  p.erase(std::unique(p.begin(), p.end()), p.end());
  return p;
}

struct Reference {
  std::vector<int> first_start, second_start, second_slot;
};

Reference serial_sort(const std::vector<std::pair<int, int>>& p, int beads) {
  Reference r;
  r.first_start.assign(beads + 1, 0);
  r.second_start.assign(beads + 1, 0);
  for (const auto& [i, j] : p) ++r.first_start[i + 1], ++r.second_start[j + 1];
  for (int b = 0; b < beads; ++b) r.first_start[b + 1] += r.first_start[b], r.second_start[b + 1] += r.second_start[b];
  std::vector<int> fill(r.second_start.begin(), r.second_start.end() - 1);
  for (const auto& pr : p) r.second_slot.push_back(fill[pr.second]++);
  return r;
}

class ThreadCount : public ::testing::Test {
 protected:
  void TearDown() override { omp_set_num_threads(saved_); }
  int saved_ = omp_get_max_threads();
};

}  // namespace

TEST_F(ThreadCount, BeadPairOffsetsAndSlotsAreTheSerialCountingSort) {
  const int beads = 2000;
  for (const int count : {0, 1, 3, 7000}) {
    const auto pairs = random_pairs(beads, count, 17u + count);
    const Reference ref = serial_sort(pairs, beads);
    for (const int threads : {1, 2, 3, 4}) {
      omp_set_num_threads(threads);
      BeadPairList list;
      std::vector<std::pair<int, int>> found = pairs;
      list.rebuild(found, beads);
      EXPECT_EQ(list.first_start, ref.first_start) << count << " pairs, " << threads << " threads";
      EXPECT_EQ(list.second_start, ref.second_start) << count << " pairs, " << threads << " threads";
      EXPECT_EQ(list.second_slot, ref.second_slot) << count << " pairs, " << threads << " threads";
      // A second build over the first's buffers (a smaller list) is as right.
      std::vector<std::pair<int, int>> fewer(pairs.begin(), pairs.begin() + pairs.size() / 2);
      const Reference half = serial_sort(fewer, beads);
      list.rebuild(fewer, beads);
      EXPECT_EQ(list.second_slot, half.second_slot) << count << " pairs, " << threads << " threads";
      EXPECT_EQ(list.first_start, half.first_start) << count << " pairs, " << threads << " threads";
    }
  }
}

TEST_F(ThreadCount, WallCandidateOffsetsAreTheSerialCounts) {
  const int beads = 1500;
  const auto pairs = random_pairs(beads, 3000, 5u);  // (bead, body) sorted: the second is any int
  const Reference ref = serial_sort(pairs, beads);
  for (const int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    WallCandidateList list;
    WallCandidates found;
    found.pair = pairs;
    found.triangle_start.assign(pairs.size() + 1, 0);
    list.rebuild(found, beads);
    EXPECT_EQ(list.bead_start, ref.first_start) << threads << " threads";
  }
}

TEST(WallCandidateSlots, AssignedContactsKeepTheirActiveSlotsFirstAndCountThem) {
  // The force stage reads only a candidate's first touching[k] slots, so a list assigned from
  // saved contacts (a checkpoint, a bead reorder) puts the active slots first, in their order.
  WallContactSlot a, b;
  a.active = b.active = true;
  a.normal = {1, 0, 0};
  b.normal = {0, 1, 0};
  WallCandidateList::Touching c{{3, 1}, {}};
  c.slots[1] = a;
  c.slots[3] = b;
  WallCandidateList list;
  list.assign_touching({c});
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list.touching[0], 2);
  EXPECT_EQ(list.slots[0][0].normal, a.normal);
  EXPECT_EQ(list.slots[0][1].normal, b.normal);
  EXPECT_FALSE(list.slots[0][2].active);
  EXPECT_FALSE(list.slots[0][3].active);
  // and a rebuild that finds the candidate again carries the count with the slots
  WallCandidates found;
  found.pair = {{2, 0}, {3, 1}};
  found.triangle_start.assign(3, 0);
  list.rebuild(found, 5);
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list.touching[0], 0);
  EXPECT_EQ(list.touching[1], 2);
  EXPECT_EQ(list.slots[1][1].normal, b.normal);
}

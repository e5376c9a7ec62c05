#pragma once
// A second bead-bead pair finder, for speed: a cell grid (cells of the cutoff = largest
// diameter + skin in y and z, a quarter of it in x) built by counting sort, scanned over the
// neighbour rows that come after a bead's own in cell order (each pair tested once; each row one
// contiguous run of a cell-ordered struct-of-arrays copy, kLanes partners per test). It returns exactly the
// pairs the Bullet broadphase path returns (i < j, gap below the skin, sorted), shown by
// tests/engine/test_contact_set.cpp. Deterministic for any thread count.
#include <Eigen/Core>
#include <utility>
#include <vector>

namespace tumble {

class CellGridPairFinder {
 public:
  // Pairs (i < j, sorted) with |x_i - x_j| < r_i + r_j + skin.
  void find(const std::vector<Eigen::Vector3d>& x, const std::vector<double>& radius, double skin,
            std::vector<std::pair<int, int>>& pairs);

 private:
  std::vector<int> cell_of_;      // per bead
  std::vector<int> cell_start_;   // CSR over cells
  std::vector<int> cell_beads_;
  std::vector<int> slot_, sort_scratch_;  // the counting sort's slot per bead and its scratch
  std::vector<double> sx_, sy_, sz_, sr_;  // cell order, padded: centre (m), radius (m)
  std::vector<std::vector<std::pair<int, int>>> thread_pairs_;  // per thread, as found (min, max)
  std::vector<std::pair<int, int>> found_;     // all threads' pairs joined, grouped by the finding bead
  std::vector<int> pair_start_, pair_slot_;  // counting sort of found_ by the smaller bead index
  std::vector<std::vector<int>> thread_partners_;  // per thread, one bead's partners as found
  std::vector<std::size_t> join_offset_;  // per thread, where its pairs start in the list
  // Every buffer is reused: a call allocates only when the bed needs more than ever before.
};

}  // namespace tumble

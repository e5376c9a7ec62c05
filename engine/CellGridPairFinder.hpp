#pragma once
// A second bead-bead pair finder, for speed: a cell grid (cells of the cutoff = largest
// diameter + skin in y and z, a quarter of it in x) built by counting sort, scanned over the
// neighbour rows that come after a bead's own in cell order (each pair tested once; each row one
// contiguous run of a cell-ordered struct-of-arrays copy, kLanes partners per test). It returns exactly the
// pairs the Bullet broadphase path returns (i < j, gap below the skin, sorted), shown by
// tests/engine/test_contact_set.cpp. Deterministic for any thread count.
#include <Eigen/Core>
#include <algorithm>
#include <utility>
#include <vector>

namespace tumble {

// The grid's cells over the beads' bounding box: the cutoff (largest diameter + skin) in y and
// z, kSplit times finer in x. Cell ids run x fastest, then y, then z, so a row of neighbour
// cells is one contiguous run of cell order whatever its cells' width.
struct CellLayout {
  static constexpr int kSplit = 4;
  Eigen::Vector3d lo = Eigen::Vector3d::Zero();
  double cell[3] = {1, 1, 1};  // m
  int dim[3] = {1, 1, 1};
  double cutoff = 0;           // m

  CellLayout(const std::vector<Eigen::Vector3d>& x, const std::vector<double>& radius, double skin);
  long long cells() const { return static_cast<long long>(dim[0]) * dim[1] * dim[2]; }
  int coord(const Eigen::Vector3d& p, int k) const {
    return std::min(dim[k] - 1, static_cast<int>((p[k] - lo[k]) / cell[k]));
  }
  int id(const Eigen::Vector3d& p) const { return (coord(p, 2) * dim[1] + coord(p, 1)) * dim[0] + coord(p, 0); }
};

class CellGridPairFinder {
 public:
  // Pairs (i < j, sorted) with |x_i - x_j| < r_i + r_j + skin.
  void find(const std::vector<Eigen::Vector3d>& x, const std::vector<double>& radius, double skin,
            std::vector<std::pair<int, int>>& pairs);
  // The beads in the order find() scans them: by cell id, ties by index. Stored in this order,
  // each neighbour row find() reads is a run of consecutive beads and most pairs it finds are
  // already in (i, j) order.
  static std::vector<int> cell_order(const std::vector<Eigen::Vector3d>& x, const std::vector<double>& radius,
                                     double skin);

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

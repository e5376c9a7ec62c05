#pragma once
// A second bead-bead pair finder, for speed: a cell grid (cells of the cutoff = largest
// diameter + skin, a quarter of it along the bed's shortest extent) built by counting sort, scanned over the
// neighbour rows that come after a bead's own in cell order (each pair tested once; each row one
// contiguous run of a cell-ordered struct-of-arrays copy, kLanes partners per test). It returns exactly the
// pairs the Bullet broadphase path returns (i < j, gap below the skin, sorted), shown by
// tests/engine/test_contact_set.cpp. Deterministic for any thread count.
#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace tumble {

// Cells over the beads' bounding box: the cutoff (largest diameter + skin) in y and z, kSplit
// times finer in x (coord), and the beads' memory order over cells of the cutoff in every
// direction (order_cell). The pair scan numbers its own cells from it (ScanLayout).
struct CellLayout {
  static constexpr int kSplit = 4;
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();  // the beads' box, m
  double cell[3] = {1, 1, 1};  // m
  int dim[3] = {1, 1, 1};
  double cutoff = 0;           // m

  CellLayout(const std::vector<Eigen::Vector3d>& x, const std::vector<double>& radius, double skin);
  int coord(const Eigen::Vector3d& p, int k) const {
    return std::min(dim[k] - 1, static_cast<int>((p[k] - lo[k]) / cell[k]));
  }

  // The beads' memory order (CellGridPairFinder::cell_order): cells of the cutoff in every
  // direction, numbered with the bed's longest extent slowest and its shortest fastest
  // (order_axis[0] is the longest), so that a bead's neighbours lie within one slab across the
  // longest extent and two threads' runs of beads meet across the smallest face.
  int order_axis[3] = {0, 1, 2};
  int order_size[3] = {1, 1, 1};  // cells along order_axis[k]
  long long order_cells() const { return static_cast<long long>(order_size[0]) * order_size[1] * order_size[2]; }
  int order_coord(const Eigen::Vector3d& p, int axis) const {
    return axis == 0 ? coord(p, 0) / kSplit : coord(p, axis);
  }
  long long order_cell(const Eigen::Vector3d& p) const {
    return (static_cast<long long>(order_coord(p, order_axis[0])) * order_size[1] + order_coord(p, order_axis[1])) *
               order_size[2] +
           order_coord(p, order_axis[2]);
  }
};

// The pair scan's grid (CellGridPairFinder::find): cells of the cutoff in two directions and
// kSplit times finer along the row, numbered row fastest, then the middle direction, then the
// slowest, so that a row of neighbour cells is one contiguous run of cell order whatever its
// cells' width. Its directions take their roles from
// the bed: the row along its shortest extent, the slowest along its longest, so that cell order
// follows the beads' memory order (CellLayout::order_cell) and a thread's static run of the
// scan holds the beads of its own run of memory. (With the row along x whatever the bed,
// drum100's cell order ran slowest along the drum's axis, the beads' fastest: each thread of a
// team scanned beads from all of memory, and the build's 2-thread speed-up was 1.18, 22 December.)
struct ScanLayout {
  static constexpr int kSplit = CellLayout::kSplit;
  int axis[3] = {0, 1, 2};  // the direction of each role: the row, the middle, the slowest
  Eigen::Vector3d lo = Eigen::Vector3d::Zero();
  double cell[3] = {1, 1, 1};  // m, by role
  int dim[3] = {1, 1, 1};      // by role
  explicit ScanLayout(const CellLayout& order);
  long long cells() const { return static_cast<long long>(dim[0]) * dim[1] * dim[2]; }
  int coord(const Eigen::Vector3d& p, int role) const {
    return std::min(dim[role] - 1, static_cast<int>((p[axis[role]] - lo[axis[role]]) / cell[role]));
  }
  int id(const Eigen::Vector3d& p) const { return (coord(p, 2) * dim[1] + coord(p, 1)) * dim[0] + coord(p, 0); }
};

class CellGridPairFinder {
 public:
  // Pairs (i < j, sorted) with |x_i - x_j| < r_i + r_j + skin.
  void find(const std::vector<Eigen::Vector3d>& x, const std::vector<double>& radius, double skin,
            std::vector<std::pair<int, int>>& pairs);
  // The beads' memory order: by CellLayout::order_cell, ties by index. Cell ordered, a bead's
  // partners are near it in memory; with the longest extent slowest, the window of partners is
  // the smallest (drum100, 2 threads: 1.18x the step of the grid's own x-fastest order, whose
  // z-slabs put a sixth of the second thread's beads next to the first thread's).
  static std::vector<int> cell_order(const std::vector<Eigen::Vector3d>& x, const std::vector<double>& radius,
                                     double skin);

 private:
  std::vector<int> cell_of_;      // per bead
  std::vector<int> cell_start_;   // CSR over cells
  std::vector<int> cell_beads_;
  std::vector<int> slot_, sort_scratch_;  // the counting sort's slot per bead and its scratch
  std::vector<double> sx_, sy_, sz_, sr_;  // cell order, padded: centre (m), radius (m)
  // Per thread, its pairs as found (min, max), a cache line each: the threads append at once,
  // and two vectors' ends in one line moved it between the cores at every pair found (the
  // scan took 1.35x as long per bead on 2 threads as on 1, drum100, 18 December).
  struct alignas(64) ThreadPairs {
    std::vector<std::pair<int, int>> pairs;
  };
  std::vector<ThreadPairs> thread_pairs_;
  std::vector<std::pair<int, int>> found_;     // all threads' pairs joined, grouped by the finding bead
  std::vector<int> pair_start_, pair_slot_;  // counting sort of found_ by the smaller bead index
  std::vector<std::vector<int>> thread_partners_;  // per thread, one bead's partners as found
  std::vector<std::size_t> join_offset_;  // per thread, where its pairs start in the list
  // Every buffer is reused: a call allocates only when the bed needs more than ever before.
};

}  // namespace tumble

#include "engine/CellGridPairFinder.hpp"

#include <omp.h>

#include "contact/Lanes.hpp"
#include "contact/SpherePair.hpp"
#include "engine/CountingSort.hpp"
#include "engine/ThreadOrderJoin.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace tumble {

CellLayout::CellLayout(const std::vector<Eigen::Vector3d>& x, const std::vector<double>& radius, double skin) {
  if (x.empty()) return;
  // The beads' box on the team, each thread over its static run (the lines its stages wrote):
  // a minimum and a maximum are exact in any order.
  double lx = x[0].x(), ly = x[0].y(), lz = x[0].z(), hx = lx, hy = ly, hz = lz, r_max = 0;
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(x.size());
#pragma omp parallel for schedule(static) reduction(min : lx, ly, lz) reduction(max : hx, hy, hz, r_max)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    lx = std::min(lx, x[i].x()), ly = std::min(ly, x[i].y()), lz = std::min(lz, x[i].z());
    hx = std::max(hx, x[i].x()), hy = std::max(hy, x[i].y()), hz = std::max(hz, x[i].z());
    r_max = std::max(r_max, radius[i]);
  }
  lo = Eigen::Vector3d(lx, ly, lz);
  hi = Eigen::Vector3d(hx, hy, hz);
  // The finer x cells cut the row scanned from 3 cutoffs to 2 + 1/kSplit at no cost in runs.
  cutoff = 2 * r_max + skin;
  cell[0] = cutoff / kSplit, cell[1] = cutoff, cell[2] = cutoff;
  for (int k = 0; k < 3; ++k) dim[k] = std::max(1, static_cast<int>(std::floor((hi[k] - lo[k]) / cell[k])) + 1);
  const int size[3] = {(dim[0] + kSplit - 1) / kSplit, dim[1], dim[2]};
  // Longest first, ties by axis (a total order; std::stable_sort would allocate at every build).
  std::sort(order_axis, order_axis + 3, [&](int a, int b) { return size[a] != size[b] ? size[a] > size[b] : a < b; });
  for (int k = 0; k < 3; ++k) order_size[k] = size[order_axis[k]];
}

ScanLayout::ScanLayout(const CellLayout& order) : lo(order.lo) {
  // The roles: the row along the shortest extent, the slowest along the longest.
  for (int r = 0; r < 3; ++r) axis[r] = order.order_axis[2 - r];
  const double cutoff = order.cutoff;
  cell[0] = cutoff / kSplit, cell[1] = cutoff, cell[2] = cutoff;
  for (int r = 0; r < 3; ++r)
    dim[r] = std::max(1, static_cast<int>(std::floor((order.hi[axis[r]] - lo[axis[r]]) / cell[r])) + 1);
}

std::vector<int> CellGridPairFinder::cell_order(const std::vector<Eigen::Vector3d>& x,
                                                const std::vector<double>& radius, double skin) {
  const std::size_t n = x.size();
  const CellLayout grid(x, radius, skin);
  std::vector<int> cell(n), start, slot, scratch, order(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) cell[i] = static_cast<int>(grid.order_cell(x[i]));
  counting_sort(
      n, static_cast<std::size_t>(grid.order_cells()), [&](std::ptrdiff_t i) { return cell[i]; }, start, slot,
      scratch);
  for (std::size_t i = 0; i < n; ++i) order[slot[i]] = static_cast<int>(i);
  return order;
}

void CellGridPairFinder::find(const std::vector<Eigen::Vector3d>& x, const std::vector<double>& radius, double skin,
                              std::vector<std::pair<int, int>>& pairs) {
  pairs.clear();
  const int n = static_cast<int>(x.size());
  if (n == 0) return;
  const ScanLayout grid(CellLayout(x, radius, skin));
  constexpr int kSplit = ScanLayout::kSplit;
  const int* dim = grid.dim;
  const long long cells = grid.cells();
  const auto coord = [&](const Eigen::Vector3d& p, int k) { return grid.coord(p, k); };
  cell_of_.resize(n);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) cell_of_[i] = grid.id(x[i]);
  // Beads in increasing order per cell (a stable sort).
  counting_sort(
      static_cast<std::size_t>(n), static_cast<std::size_t>(cells), [&](std::ptrdiff_t i) { return cell_of_[i]; },
      cell_start_, slot_, sort_scratch_);
  cell_beads_.assign(static_cast<std::size_t>(n) + kLanes, -1);  // padded for the scan's last lanes
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) cell_beads_[slot_[i]] = i;

  // The beads' centres and radii in cell order, as struct of arrays padded by kLanes (their
  // cell_beads_ entry is -1: never a partner): the scan below reads each neighbour cell's
  // beads as contiguous runs and tests kLanes partners per instruction.
  const std::size_t padded = static_cast<std::size_t>(n) + kLanes;
  for (auto* a : {&sx_, &sy_, &sz_, &sr_}) a->resize(padded);
#pragma omp parallel for schedule(static)
  for (int e = 0; e < n; ++e) {
    const int j = cell_beads_[e];
    sx_[e] = x[j].x(), sy_[e] = x[j].y(), sz_[e] = x[j].z(), sr_[e] = radius[j];
  }
  for (std::size_t e = n; e < padded; ++e) sx_[e] = sy_[e] = sz_[e] = sr_[e] = 0;

  // Each pair is tested once: by the bead that comes first in cell order, which scans forward
  // only, over the rest of its own row's run and the 4 neighbour rows after it (z, y + 1),
  // (z + 1, y - 1 .. y + 1). The rows before hold partners that come first and find it.
  // The pairs come out grouped by that bead; a stable counting sort by the smaller bead index
  // and a sort of each bead's partners give the list in (i, j) order.
  constexpr int kForwardRows = 4;
  constexpr int kRowDy[kForwardRows] = {1, -1, 0, 1}, kRowDz[kForwardRows] = {0, 1, 1, 1};
#pragma omp parallel
  {
#pragma omp single
    {
      const int threads = omp_get_num_threads();
      if (static_cast<int>(thread_pairs_.size()) < threads) thread_pairs_.resize(threads);
      if (static_cast<int>(thread_partners_.size()) < threads) thread_partners_.resize(threads);
    }
    auto& mine = thread_pairs_[omp_get_thread_num()].pairs;
    mine.clear();
    std::vector<int>& partners = thread_partners_[omp_get_thread_num()];
    Lanes lane_index;
    for (int l = 0; l < kLanes; ++l) lane_index.v[l] = l;
    const auto load = [](const std::vector<double>& a, int e) {
      Lanes v;
      std::memcpy(&v.v, a.data() + e, sizeof v.v);
      return v;
    };
#pragma omp for schedule(static)
    for (int s = 0; s < n; ++s) {
      const int i = cell_beads_[s];
      const int cx = coord(x[i], 0), cy = coord(x[i], 1), cz = coord(x[i], 2);
      const Lanes xi(sx_[s]), yi(sy_[s]), zi(sz_[s]), ri(sr_[s]), lane_skin(skin);
      const int x0 = std::max(cx - kSplit, 0), x1 = std::min(cx + kSplit, dim[0] - 1);
      // One contiguous run of cell order: the 2 kSplit + 1 cells in x of a row, from e0.
      int found = 0;  // partners of i in partners[0, found)
      const auto scan = [&](int e0, int e1) {
        if (partners.size() < static_cast<std::size_t>(found + std::max(0, e1 - e0) + kLanes))
          partners.resize(2 * (found + std::max(0, e1 - e0) + kLanes));
        for (int e = e0; e < e1; e += kLanes) {
          // The one distance test (contact/SpherePair.hpp), within the run.
          const LaneMask hit = spheres_within(xi - load(sx_, e), yi - load(sy_, e), zi - load(sz_, e),
                                              (ri + load(sr_, e)) + lane_skin) &&
                               (lane_index < Lanes(static_cast<double>(e1 - e)));
          // Branch-free compaction: a hit is rare and unpredictable.
          for (int l = 0; l < kLanes; ++l) {
            partners[found] = cell_beads_[e + l];
            found += static_cast<int>(hit.bits[l] & 1);
          }
        }
      };
      scan(s + 1, cell_start_[(cz * dim[1] + cy) * dim[0] + x1 + 1]);
      for (int r = 0; r < kForwardRows; ++r) {
        const int y = cy + kRowDy[r], z = cz + kRowDz[r];
        if (y < 0 || y >= dim[1] || z >= dim[2]) continue;
        const int row = (z * dim[1] + y) * dim[0];
        scan(cell_start_[row + x0], cell_start_[row + x1 + 1]);
      }
      for (int f = 0; f < found; ++f) mine.emplace_back(std::min(i, partners[f]), std::max(i, partners[f]));
    }
    join_in_thread_order([&](int t) -> const auto& { return thread_pairs_[t].pairs; }, found_, join_offset_);
  }
  // In (i, j) order: stable by i, then each bead's partners sorted.
  counting_sort(
      found_.size(), static_cast<std::size_t>(n), [&](std::ptrdiff_t k) { return found_[k].first; }, pair_start_,
      pair_slot_, sort_scratch_);
  pairs.resize(found_.size());
  const std::ptrdiff_t m = static_cast<std::ptrdiff_t>(found_.size());
#pragma omp parallel
  {
#pragma omp for schedule(static)
    for (std::ptrdiff_t k = 0; k < m; ++k) pairs[pair_slot_[k]] = found_[k];
#pragma omp for schedule(static)
    for (int i = 0; i < n; ++i)
      std::sort(pairs.begin() + pair_start_[i], pairs.begin() + pair_start_[i + 1]);
  }
}

}  // namespace tumble

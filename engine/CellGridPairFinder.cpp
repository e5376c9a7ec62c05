#include "engine/CellGridPairFinder.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

namespace tumble {

void CellGridPairFinder::find(const std::vector<Eigen::Vector3d>& x, const std::vector<double>& radius, double skin,
                              std::vector<std::pair<int, int>>& pairs) {
  pairs.clear();
  const int n = static_cast<int>(x.size());
  if (n == 0) return;
  Eigen::Vector3d lo = x[0], hi = x[0];
  double r_max = 0;
  for (int i = 0; i < n; ++i) {
    lo = lo.cwiseMin(x[i]);
    hi = hi.cwiseMax(x[i]);
    r_max = std::max(r_max, radius[i]);
  }
  const double cell = 2 * r_max + skin;
  int dim[3];
  for (int k = 0; k < 3; ++k) dim[k] = std::max(1, static_cast<int>(std::floor((hi[k] - lo[k]) / cell)) + 1);
  const long long cells = static_cast<long long>(dim[0]) * dim[1] * dim[2];
  const auto coord = [&](const Eigen::Vector3d& p, int k) {
    return std::min(dim[k] - 1, static_cast<int>((p[k] - lo[k]) / cell));
  };
  cell_of_.resize(n);
  cell_start_.assign(static_cast<std::size_t>(cells) + 1, 0);
  for (int i = 0; i < n; ++i) {
    const int c = (coord(x[i], 2) * dim[1] + coord(x[i], 1)) * dim[0] + coord(x[i], 0);
    cell_of_[i] = c;
    ++cell_start_[c + 1];
  }
  for (long long c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
  cell_beads_.resize(n);
  for (int i = 0; i < n; ++i) cell_beads_[fill_[cell_of_[i]]++] = i;  // beads in increasing order per cell

  owner_.assign(n, 0);
  count_.assign(n, 0);
  int threads = 1;
#pragma omp parallel
  {
#pragma omp single
    {
      threads = omp_get_num_threads();
      if (static_cast<int>(thread_pairs_.size()) < threads) thread_pairs_.resize(threads);
    }
    auto& mine = thread_pairs_[omp_get_thread_num()];
    mine.clear();
#pragma omp for schedule(static)
    for (int i = 0; i < n; ++i) {
      owner_[i] = omp_get_thread_num();
      const std::size_t first = mine.size();
      const int cx = coord(x[i], 0), cy = coord(x[i], 1), cz = coord(x[i], 2);
      for (int dz = -1; dz <= 1; ++dz) {
        const int z = cz + dz;
        if (z < 0 || z >= dim[2]) continue;
        for (int dy = -1; dy <= 1; ++dy) {
          const int y = cy + dy;
          if (y < 0 || y >= dim[1]) continue;
          for (int dx = -1; dx <= 1; ++dx) {
            const int xx = cx + dx;
            if (xx < 0 || xx >= dim[0]) continue;
            const int c = (z * dim[1] + y) * dim[0] + xx;
            // A cell's beads are in increasing order: walk down from the largest and stop at
            // the first j <= i, so the pairs (j, i) found from bead j are not tested again.
            for (int e = cell_start_[c + 1] - 1; e >= cell_start_[c]; --e) {
              const int j = cell_beads_[e];
              if (j <= i) break;
              const double reach = radius[i] + radius[j] + skin;
              if ((x[i] - x[j]).squaredNorm() < reach * reach) mine.emplace_back(i, j);
            }
          }
        }
      }
      std::sort(mine.begin() + static_cast<std::ptrdiff_t>(first), mine.end());
      count_[i] = static_cast<int>(mine.size() - first);
    }
  }
  // Join in bead order (each thread's buffer holds its beads' pairs in bead order).
  std::vector<std::size_t>& cursor = cursor_;
  cursor.assign(threads, 0);
  std::size_t total = 0;
  for (int i = 0; i < n; ++i) total += count_[i];
  pairs.reserve(total);
  for (int i = 0; i < n; ++i) {
    const auto& buf = thread_pairs_[owner_[i]];
    pairs.insert(pairs.end(), buf.begin() + static_cast<std::ptrdiff_t>(cursor[owner_[i]]),
                 buf.begin() + static_cast<std::ptrdiff_t>(cursor[owner_[i]] + count_[i]));
    cursor[owner_[i]] += count_[i];
  }
}

}  // namespace tumble

#include "postproc/lib/point_grid.h"

#include <algorithm>
#include <limits>

#include "common/error.h"

namespace sph {

PointGrid::PointGrid(const std::vector<Vec3d>& pos, const std::vector<uint32_t>& subset, double cell) : pos_(&pos) {
  if (!(cell > 0)) fail("cell grid: cell size must be > 0, got ", cell);
  if (subset.empty()) return;
  Vec3d lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  Vec3d hi = -lo;
  for (uint32_t i : subset)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], pos[i][a]);
      hi[a] = std::max(hi[a], pos[i][a]);
    }
  // Sparse clouds (a few particles spread far) would need huge cell arrays: grow the cells
  // until there are at most about 8 cells per particle. Queries stay exact for any cell size.
  const double max_cells = 8.0 * double(subset.size()) + 64.0;
  for (;;) {
    double total = 1;
    for (int a = 0; a < 3; ++a) total *= std::floor((hi[a] - lo[a]) / cell) + 1;
    if (total <= max_cells) break;
    cell *= 1.5;
  }
  cell_ = cell;
  inv_cell_ = 1.0 / cell;
  origin_ = lo;
  for (int a = 0; a < 3; ++a) n_[a] = int(std::floor((hi[a] - lo[a]) * inv_cell_)) + 1;
  const size_t cells = size_t(n_[0]) * n_[1] * n_[2];
  std::vector<uint32_t> cell_of(subset.size());
  start_.assign(cells + 1, 0);
  for (size_t s = 0; s < subset.size(); ++s) {
    const Vec3d& p = pos[subset[s]];
    int c[3];
    for (int a = 0; a < 3; ++a) c[a] = clamp_cell(std::floor((p[a] - origin_[a]) * inv_cell_), a);
    cell_of[s] = uint32_t((size_t(c[2]) * n_[1] + c[1]) * n_[0] + c[0]);
    ++start_[cell_of[s] + 1];
  }
  for (size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  std::vector<uint32_t> fill(start_.begin(), start_.end() - 1);
  sorted_.resize(subset.size());
  for (size_t s = 0; s < subset.size(); ++s) sorted_[fill[cell_of[s]]++] = subset[s];
}

}  // namespace sph

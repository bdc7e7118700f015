#pragma once
// A uniform grid binning of a subset of particles (counting sort), for radius queries at
// arbitrary points (gauges, forces): building is O(N), a query visits only the cells that overlap
// its sphere. The solver's neighbour cells are another thing (sph::CellGrid, solver/physics/).
#include <cmath>
#include <cstdint>
#include <vector>

#include "common/vec.h"

namespace sph {

class PointGrid {
 public:
  // Bins `pos[i]` for the i in `subset` with cells of size about `cell` (enlarged where the
  // particles' bounding box would need more than a few cells per particle).
  PointGrid(const std::vector<Vec3d>& pos, const std::vector<uint32_t>& subset, double cell);

  // Calls fn(i, r2) for every binned particle i with |pos[i] - x|^2 < radius^2.
  template <class Fn>
  void for_each_within(const Vec3d& x, double radius, Fn&& fn) const {
    if (sorted_.empty()) return;
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = clamp_cell(std::floor((x[a] - radius - origin_[a]) * inv_cell_), a);
      hi[a] = clamp_cell(std::floor((x[a] + radius - origin_[a]) * inv_cell_), a);
      if (x[a] + radius < origin_[a] || x[a] - radius > origin_[a] + n_[a] * cell_) return;
    }
    const double r2max = radius * radius;
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j) {
        const int64_t row = (int64_t(k) * n_[1] + j) * n_[0];
        const uint32_t begin = start_[row + lo[0]], end = start_[row + hi[0] + 1];
        for (uint32_t s = begin; s < end; ++s) {
          const uint32_t i = sorted_[s];
          const Vec3d d = (*pos_)[i] - x;
          const double r2 = norm2(d);
          if (r2 < r2max) fn(i, r2);
        }
      }
  }

 private:
  int clamp_cell(double c, int axis) const {
    if (c < 0) return 0;
    if (c >= n_[axis]) return n_[axis] - 1;
    return int(c);
  }
  const std::vector<Vec3d>* pos_;
  Vec3d origin_{};
  double cell_ = 1, inv_cell_ = 1;
  int n_[3] = {1, 1, 1};
  std::vector<uint32_t> start_;   // per cell (x fastest), size cells + 1
  std::vector<uint32_t> sorted_;  // particle indices grouped by cell
};

}  // namespace sph

#pragma once
// CPU cell list: particles sorted by cell (counting sort, stable), one range per cell, and a
// trailing bucket for particles flagged for exclusion (never visited by the stencil).
#include <cstdint>
#include <vector>

#include "common/vec.h"
#include "solver/physics/cell_grid.h"

namespace sph {

class CellList {
 public:
  // Computes the new order (order[new] = old) of n particles: by cell, flagged ones
  // (flagged[i] != 0, may be null) last. The caller permutes its arrays by `order`;
  // afterwards cell ranges refer to the sorted arrays.
  void build(const CellGrid& grid, const Vec3d* pos, const uint8_t* flagged, size_t n);

  const std::vector<uint32_t>& order() const { return order_; }
  const CellGrid& grid() const { return grid_; }
  // Particles in cells (not flagged) are [0, active_count()).
  size_t active_count() const { return cell_begin_.empty() ? 0 : cell_begin_[grid_.cell_count()]; }
  uint32_t begin(int cell) const { return cell_begin_[cell]; }
  uint32_t end(int cell) const { return cell_begin_[cell + 1]; }

  // Calls fn(j, dr, r2) for every particle j with r2 = |dr|^2 < support2, dr = xi - x_j
  // (x_j's image through a periodic wrap; with a short period, once per image within reach).
  // Includes xi's own particle (r2 = 0).
  template <class Fn>
  void for_each_neighbour(const Vec3d& xi, const Vec3d* pos, double support2, Fn&& fn) const {
    if (grid_.inc_axis < 0) {
      walk_seam_class<false>(xi, 0, pos, support2, fn);
      return;
    }
    for (int k = -1; k <= 1; ++k)  // the seam classes (cell_grid.h)
      walk_seam_class<true>(grid_.seam_query(xi, k), k, pos, support2, fn);
  }

  // near[c] = 1 when cell c or a cell of its stencil has flag[cell] != 0.
  void dilate(const std::vector<uint8_t>& flag, std::vector<uint8_t>& near) const;

  template <class Fn>
  static void scan(uint32_t b, uint32_t e, const Vec3d& xs, const Vec3d* pos, double support2, Fn& fn) {
    for (uint32_t j = b; j < e; ++j) {
      const Vec3d dr = xs - pos[j];
      const double r2 = norm2(dr);
      if (r2 < support2) fn(j, dr, r2);
    }
  }

 private:
  // The stencil around q; Filtered: only the cells of seam class k along the increment axis
  // (cell_grid.h). Unfiltered, the plain walk with nothing added.
  template <bool Filtered, class Fn>
  void walk_seam_class(const Vec3d& q, int k, const Vec3d* pos, double support2, Fn& fn) const {
    const CellGrid& g = grid_;
    const int c0 = g.coord(q.x, 0), c1 = g.dim == 3 ? g.coord(q.y, 1) : 0, c2 = g.coord(q.z, 2);
    const int ylo = g.dim == 3 ? -1 : 0, yhi = g.dim == 3 ? 1 : 0;
    for (int oz = -1; oz <= 1; ++oz) {
      int nz;
      double sz;
      if (!g.neighbour_coord(c2, oz, 2, nz, sz)) continue;
      for (int oy = ylo; oy <= yhi; ++oy) {
        int ny = 0;
        double sy = 0;
        if (g.dim == 3 && !g.neighbour_coord(c1, oy, 1, ny, sy)) continue;
        if (Filtered && !g.in_seam_class(1, sy, k)) continue;
        const Vec3d xr{q.x, q.y - sy, q.z - sz};
        const bool wraps = g.periodic[0] && (c0 == 0 || c0 == g.nc[0] - 1);
        if (!wraps) {  // the three x cells of a row are contiguous in the sorted arrays
          if (Filtered && g.inc_axis == 0 && k != 0) continue;
          const int lo = c0 > 0 ? c0 - 1 : 0, hi = c0 + 1 < g.nc[0] ? c0 + 1 : g.nc[0] - 1;
          scan(cell_begin_[g.index(lo, ny, nz)], cell_begin_[g.index(hi, ny, nz) + 1], xr, pos, support2, fn);
          continue;
        }
        for (int ox = -1; ox <= 1; ++ox) {
          int nx;
          double sx;
          if (!g.neighbour_coord(c0, ox, 0, nx, sx)) continue;
          if (Filtered && !g.in_seam_class(0, sx, k)) continue;
          const int cell = g.index(nx, ny, nz);
          const Vec3d xs{xr.x - sx, xr.y, xr.z};
          scan(cell_begin_[cell], cell_begin_[cell + 1], xs, pos, support2, fn);
        }
      }
    }
  }

  CellGrid grid_;
  std::vector<uint32_t> order_;
  std::vector<uint32_t> cell_begin_;  // cell_count() + 2 entries: cells, then the flagged bucket
  std::vector<uint32_t> key_;
};

}  // namespace sph

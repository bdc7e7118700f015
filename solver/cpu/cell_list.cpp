#include "solver/cpu/cell_list.h"

namespace sph {

void CellList::build(const CellGrid& grid, const Vec3d* pos, const uint8_t* flagged, size_t n) {
  grid_ = grid;
  const int nc = grid.cell_count();
  key_.resize(n);
  cell_begin_.assign(size_t(nc) + 2, 0);
  for (size_t i = 0; i < n; ++i) {
    const uint32_t k = (flagged && flagged[i]) ? uint32_t(nc) : uint32_t(grid.cell_of(pos[i]));
    key_[i] = k;
    ++cell_begin_[k + 1];
  }
  for (int c = 0; c <= nc; ++c) cell_begin_[c + 1] += cell_begin_[c];
  order_.resize(n);
  std::vector<uint32_t> fill(cell_begin_.begin(), cell_begin_.end() - 1);
  for (size_t i = 0; i < n; ++i) order_[fill[key_[i]]++] = uint32_t(i);
}

void CellList::dilate(const std::vector<uint8_t>& flag, std::vector<uint8_t>& near) const {
  const CellGrid& g = grid_;
  near.assign(flag.size(), 0);
  const int ylo = g.dim == 3 ? -1 : 0, yhi = g.dim == 3 ? 1 : 0;
  for (int cz = 0; cz < g.nc[2]; ++cz)
    for (int cy = 0; cy < g.nc[1]; ++cy)
      for (int cx = 0; cx < g.nc[0]; ++cx) {
        uint8_t any = 0;
        double sh;
        for (int oz = -1; oz <= 1 && !any; ++oz) {
          int nz;
          if (!g.neighbour_coord(cz, oz, 2, nz, sh)) continue;
          for (int oy = ylo; oy <= yhi && !any; ++oy) {
            int ny = 0;
            if (g.dim == 3 && !g.neighbour_coord(cy, oy, 1, ny, sh)) continue;
            for (int ox = -1; ox <= 1 && !any; ++ox) {
              int nx;
              if (!g.neighbour_coord(cx, ox, 0, nx, sh)) continue;
              any = flag[g.index(nx, ny, nz)];
            }
          }
        }
        // Through a seam with increments the stencil lands on other rows (cell_grid.h): the
        // cells next to that seam count as near, which only costs a walk that finds nothing.
        const int ca = g.inc_axis == 0 ? cx : cy;
        if (g.inc_axis >= 0 && (ca == 0 || ca == g.nc[g.inc_axis] - 1)) any = 1;
        near[g.index(cx, cy, cz)] = any;
      }
}

}  // namespace sph

#pragma once
// Geometry of the cell list (DESIGN.md section 5): cells at least 2h / reach wide over the
// simulation domain, so that every neighbour of a particle lies within `reach` cells of its own
// along each axis. Reach 1 (cells of 2h, the CPU's): its cell or the adjacent ones (3x3 in 2D
// x-z, 3x3x3 in 3D). Reach 2 (cells of h, the GPU's in 3D): a 5x5x5 stencil with 0.58 of the
// 3x3x3 one's candidates (125 h^3 against 216 h^3). On a periodic axis the cells tile the period
// exactly and the stencil wraps: a neighbour found through the wrap is seen at x_j + shift (index
// offsets, no copies). Coordinates outside the grid are clamped to the edge cells, which keeps
// every neighbour within reach (clamping is monotone and 1-Lipschitz).
#include <cmath>

#include "common/hd.h"
#include "common/vec.h"

namespace sph {

// Wraps a coordinate into [lo, lo + len) on a periodic axis.
SPH_HD SPH_INLINE double wrap_periodic(double x, double lo, double len) {
  if (x < lo) x += len * ceil((lo - x) / len);
  else if (x >= lo + len) x -= len * floor((x - lo) / len);
  if (x >= lo + len) x -= len;  // rounding at the edge
  return x;
}

struct CellGrid {
  Vec3d origin{};
  Vec3d cell_size{1, 1, 1};
  Vec3d period{};               // domain length on periodic axes
  int nc[3] = {1, 1, 1};
  bool periodic[3] = {false, false, false};
  int dim = 3;
  int reach = 1;  // stencil cells each way along an axis

  SPH_HD int cell_count() const { return nc[0] * nc[1] * nc[2]; }

  SPH_HD int coord(double x, int axis) const {
    const double f = floor((x - origin[axis]) / cell_size[axis]);
    if (!(f >= 0)) return 0;  // also NaN
    const int c = f >= double(nc[axis] - 1) ? nc[axis] - 1 : int(f);
    return c;
  }

  SPH_HD int index(int cx, int cy, int cz) const { return (cz * nc[1] + cy) * nc[0] + cx; }

  // x wrapped into the period on the periodic axes (x and y; z never is).
  SPH_HD Vec3d wrapped(Vec3d x) const {
    if (periodic[0]) x.x = wrap_periodic(x.x, origin.x, period.x);
    if (periodic[1]) x.y = wrap_periodic(x.y, origin.y, period.y);
    return x;
  }

  SPH_HD int cell_of(const Vec3d& x) const {
    return index(coord(x.x, 0), dim == 3 ? coord(x.y, 1) : 0, coord(x.z, 2));
  }

  // Neighbour cell of (c + o) along one axis: false when it falls off a non-periodic edge.
  SPH_HD bool neighbour_coord(int c, int o, int axis, int& out, double& shift) const {
    int n = c + o;
    shift = 0;
    if (n < 0 || n >= nc[axis]) {
      if (!periodic[axis]) return false;
      if (n < 0) { n += nc[axis]; shift = -period[axis]; }
      else { n -= nc[axis]; shift = period[axis]; }
    }
    out = n;
    return true;
  }
};

// support = 2h; cells of support / reach. Periodic axes must be at least 3 supports long (then
// they hold at least 3 reach >= 2 reach + 1 cells, so the stencil never visits a cell twice);
// make_cell_grid reports that through `ok`.
inline CellGrid make_cell_grid(const Vec3d& dmin, const Vec3d& dmax, double support, int dim, bool periodic_x,
                               bool periodic_y, bool& ok, int reach = 1) {
  CellGrid g;
  g.dim = dim;
  g.origin = dmin;
  g.reach = reach;
  const double cell = support / reach;
  ok = true;
  const bool per[3] = {periodic_x, dim == 3 && periodic_y, false};
  for (int a = 0; a < 3; ++a) {
    const double len = dmax[a] - dmin[a];
    if (a == 1 && dim == 2) {
      g.nc[a] = 1;
      g.cell_size[a] = 1;
      continue;
    }
    g.periodic[a] = per[a];
    if (per[a]) {
      if (int(floor(len / support)) < 3) ok = false;
      const int n = int(floor(len / cell));
      g.nc[a] = n < 1 ? 1 : n;
      g.cell_size[a] = len / g.nc[a];
      g.period[a] = len;
    } else {
      const int n = int(ceil(len / cell));
      g.nc[a] = n < 1 ? 1 : n;
      g.cell_size[a] = cell;
    }
  }
  return g;
}

}  // namespace sph

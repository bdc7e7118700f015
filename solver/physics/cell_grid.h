#pragma once
// Geometry of the cell list (solver/README.md, "Periodic x/y"): cells at least 2h / reach wide over
// the simulation domain, so that every neighbour of a particle lies within `reach` cells of its
// own along each axis. Reach 1 (cells of 2h, the CPU's): its cell or the adjacent ones (3x3 in
// 2D x-z, 3x3x3 in 3D). Reach 2 (cells of h, the GPU's in 3D): a 5x5x5 stencil with 0.58 of the
// 3x3x3 one's candidates (125 h^3 against 216 h^3). On a periodic axis the cells tile the period
// exactly and the stencil wraps: a neighbour found through the wrap is seen at x_j + shift (index
// offsets, no copies). A period may be as short as one kernel support (2h): then the stencil
// visits a cell more than once, each time through another image, and a pair may count twice
// (two images of j within 2h of i), which is the periodic sum. Coordinates outside the grid are
// clamped to the edge cells, which keeps every neighbour within reach (clamping is monotone and
// 1-Lipschitz).
//
// Periodic increments (DualSPHysics's XPeriodicIncY/IncZ, YPeriodicIncX/IncZ) on one axis a: a
// particle that leaves through a's maximum re-enters at its minimum with `inc` added to its other
// coordinates, so the image of x_j k periods up along a is x_j + k L_a e_a - k inc. The walk then
// runs once per seam class k in {-1, 0, +1} (which side of the seam the cells lie on): the cells
// of class k along a, around the query point x_i + k inc on the other axes (seam_query).
#include <cmath>

#include "common/hd.h"
#include "common/vec.h"
#include "solver/physics/periodic_increments.h"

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
  int inc_axis = -1;  // the periodic axis with increments (0 x, 1 y), -1: none
  Vec3d inc{};        // its increments (inc[inc_axis] = 0)

  SPH_HD int cell_count() const { return nc[0] * nc[1] * nc[2]; }

  SPH_HD int coord(double x, int axis) const {
    const double f = floor((x - origin[axis]) / cell_size[axis]);
    if (!(f >= 0)) return 0;  // also NaN
    const int c = f >= double(nc[axis] - 1) ? nc[axis] - 1 : int(f);
    return c;
  }

  SPH_HD int index(int cx, int cy, int cz) const { return (cz * nc[1] + cy) * nc[0] + cx; }

  // x wrapped into the period on the periodic axes (x and y; z never is); crossing the seam of
  // the increment axis adds its increments (the increment axis first: its increments may move
  // the point along the other periodic axis).
  SPH_HD Vec3d wrapped(Vec3d x) const {
    const int first = inc_axis == 1 ? 1 : 0;
    for (int pass = 0; pass < 2; ++pass) {
      const int a = pass == 0 ? first : 1 - first;
      if (!periodic[a]) continue;
      const double w = wrap_periodic(x[a], origin[a], period[a]);
      if (a == inc_axis && w != x[a]) x = x + inc * rint((x[a] - w) / period[a]);
      x[a] = w;
    }
    return x;
  }

  // The query point of seam class k (-1, 0, +1) on the increment axis: x + k inc, wrapped on
  // the other periodic axis (which has no increments). Without increments: x.
  SPH_HD Vec3d seam_query(const Vec3d& x, int k) const {
    if (inc_axis < 0 || k == 0) return x;
    Vec3d q = x + inc * double(k);
    const int b = 1 - inc_axis;
    if (periodic[b]) q[b] = wrap_periodic(q[b], origin[b], period[b]);
    return q;
  }

  // Along the increment axis a stencil offset belongs to seam class k when its cell lies k
  // periods away; every offset belongs to class 0 on the other axes.
  SPH_HD bool in_seam_class(int axis, double shift, int k) const {
    if (axis != inc_axis) return true;
    return (shift > 0 ? 1 : (shift < 0 ? -1 : 0)) == k;
  }

  SPH_HD int cell_of(const Vec3d& x) const {
    return index(coord(x.x, 0), dim == 3 ? coord(x.y, 1) : 0, coord(x.z, 2));
  }

  // Neighbour cell of (c + o) along one axis: false when it falls off a non-periodic edge.
  // make_cell_grid keeps nc >= reach on periodic axes, so one wrap is enough.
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

// support = 2h; cells of support / reach. Periodic axes must be at least one support long (then
// they hold at least `reach` cells, and an image of a particle within 2h of another is never
// the particle itself); make_cell_grid reports that through `ok`.
inline CellGrid make_cell_grid(const Vec3d& dmin, const Vec3d& dmax, double support, int dim, bool periodic_x,
                               bool periodic_y, bool& ok, int reach = 1, const PeriodicIncrements& incs = {}) {
  CellGrid g;
  g.dim = dim;
  g.origin = dmin;
  g.reach = reach;
  g.inc_axis = incs.axis;
  g.inc = incs.inc;
  if (incs.axis >= 0) g.inc[incs.axis] = 0;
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
      // One support, up to float rounding (the backends hold h in float; a period of exactly
      // 2h): a pair that the shortfall could hide lies at the cut-off, where W = 0.
      if (!(len >= support * (1 - 1e-6))) ok = false;
      const int n = int(floor(len / cell));
      g.nc[a] = n < reach ? reach : n;  // a period of exactly 2h may round to reach - 1 cells
      g.cell_size[a] = len / g.nc[a];
      g.period[a] = len;
    } else {
      const int n = int(ceil(len / cell));
      g.nc[a] = n < 1 ? 1 : n;
      g.cell_size[a] = cell;
    }
  }
  if (dim == 2) g.inc.y = 0;
  if (g.inc_axis >= 0 && (!g.periodic[g.inc_axis] || (g.inc.x == 0 && g.inc.y == 0 && g.inc.z == 0)))
    g.inc_axis = -1;  // nothing to shift: the plain walk
  if (g.inc_axis < 0) g.inc = {};
  return g;
}

}  // namespace sph

#pragma once
// The device neighbour walk over the cell list: the stencil of solver/physics/cell_grid.h
// (2 reach + 1 cells along each axis; 3x3x3 with cells of 2h, 5x5x5 with cells of h), with the
// cells of each stencil row that are adjacent in memory (consecutive x, no periodic wrap between
// them) merged into ONE contiguous particle range, so that a warp's lanes walk a row in step.
// Positions are the cell-relative float4 of solver/cuda/cell_position.h: for a neighbour in
// the cell k cells away along an axis, r_ij = o_i - o_j - k * cell_size on that axis (also
// through a periodic wrap), all in float. The order of visits is stencil order, then sorted
// order within a cell: with reach 1 the CPU CellList's, so both backends sum a particle's pairs
// in one order.
#include "solver/cuda/cell_position.h"

namespace sph {

// o - k * cell: a query offset moved k cells along one axis. Every r_ij of the walks and of the
// neighbour lists (neighbour_list.cuh) goes through it, so that they round alike to the bit.
SPH_HD SPH_INLINE float cell_shifted(float o, int k, float cell) { return o - float(k) * cell; }

// How far the query at offset o (in its cell) lies from the cell k cells away along an axis,
// that cell being cell n of the axis: the edge cells of a non-periodic axis also hold what lies
// beyond the grid (cell_grid.h clamps), so they reach out without end on that side.
SPH_HD SPH_INLINE float cell_gap(const CellGrid& g, int axis, int n, float o, int k, float cell) {
  const bool open_below = !g.periodic[axis] && n == 0, open_above = !g.periodic[axis] && n == g.nc[axis] - 1;
  const float lo = float(k) * cell - o, hi = o - float(k + 1) * cell;
  return lo > 0.f && !open_below ? lo : hi > 0.f && !open_above ? hi : 0.f;
}

// The stencil of `reach` cells (g.reach where negative) around the query (cell c, offset oi);
// Filtered: only the cells of seam class k along the increment axis (cell_grid.h). Unfiltered,
// the plain walk with nothing added. Prune: cells farther than sqrt(prune2) from the query are
// not visited (the wider stencils of for_each_neighbour_within); the others in the same order.
template <bool Filtered, bool Prune = false, class Fn>
SPH_HD SPH_INLINE void walk_seam_class(const CellGrid& g, const uint32_t* __restrict__ start,
                                       const float4* __restrict__ pos, const CellCoord& c, const Vec3f& oi,
                                       float support2, Fn& fn, const uint8_t* fluid_cells, int k, int reach_or = -1,
                                       float prune2 = 0.f) {
  const float csx = float(g.cell_size.x), csy = float(g.cell_size.y), csz = float(g.cell_size.z);
  const int reach = reach_or < 0 ? g.reach : reach_or, ylo = g.dim == 3 ? -reach : 0, yhi = g.dim == 3 ? reach : 0;
  // Cells first..last (consecutive x) of row (ny, nz); the first lies kx cells from c along x.
  auto visit = [&](int first, int last, int kx, int ny, int nz, float ys, float zs) {
    const uint32_t base = uint32_t(g.index(first, ny, nz));
    const int cells = last - first + 1;
    if (fluid_cells) {
      bool wet = false;
      for (int q = 0; q < cells; ++q) wet = wet || fluid_cells[base + q];
      if (!wet) return;
    }
    const uint32_t b = start[base], e = start[base + cells];
    // j lies in cell first + m of the row; next = where cell first + m + 1 begins.
    int m = 0;
    uint32_t next = cells > 1 ? start[base + 1] : e;
    for (uint32_t j = b; j < e; ++j) {
      while (j >= next) next = ++m + 1 < cells ? start[base + m + 1] : e;
      const float4 q = pos[j];
      const Vec3f dr{cell_shifted(oi.x, kx + m, csx) - q.x, ys - q.y, zs - q.z};
      const float r2 = norm2(dr);
      if (r2 < support2) fn(j, dr, r2, q);
    }
  };
  for (int oz = -reach; oz <= reach; ++oz) {
    int nz;
    double unused;
    if (!g.neighbour_coord(c.z, oz, 2, nz, unused)) continue;
    const float gz = Prune ? cell_gap(g, 2, nz, oi.z, oz, csz) : 0.f;
    if (Prune && gz * gz >= prune2) continue;
    const float zs = cell_shifted(oi.z, oz, csz);
    for (int oy = ylo; oy <= yhi; ++oy) {
      int ny = 0;
      double sy = 0;
      if (g.dim == 3 && !g.neighbour_coord(c.y, oy, 1, ny, sy)) continue;
      if (Filtered && !g.in_seam_class(1, sy, k)) continue;
      const float gy = Prune && g.dim == 3 ? cell_gap(g, 1, ny, oi.y, oy, csy) : 0.f;
      if (Prune && gz * gz + gy * gy >= prune2) continue;
      const float ys = cell_shifted(oi.y, oy, csy);
      int first = -1, last = -1, kfirst = 0;
      for (int ox = -reach; ox <= reach; ++ox) {
        int nx;
        double sx;
        if (!g.neighbour_coord(c.x, ox, 0, nx, sx)) continue;
        if (Prune) {
          const float gx = cell_gap(g, 0, nx, oi.x, ox, csx);
          if (gz * gz + gy * gy + gx * gx >= prune2) continue;
        }
        if (Filtered && !g.in_seam_class(0, sx, k)) continue;
        if (first >= 0 && nx == last + 1) {
          last = nx;
          continue;
        }
        if (first >= 0) visit(first, last, kfirst, ny, nz, ys, zs);
        first = last = nx;
        kfirst = ox;
      }
      if (first >= 0) visit(first, last, kfirst, ny, nz, ys, zs);
    }
  }
}

// Calls fn(j, dr, r2, p_j) for every j with r2 = |dr|^2 < support2, dr = x_i - x_j (the
// periodic image of x_j through a wrap; with a short period, once per image within reach);
// includes i itself (r2 = 0). The query point is given by its cell c and its offset from that
// cell's origin (a ghost node works as well as a particle). Host-callable too, so that a host
// test can check it against the CPU CellList. With fluid_cells (a byte per cell, 1 where the
// cell holds fluid), a row of cells none of which holds fluid is skipped: for callers that only
// take fluid neighbours (boundary particles, ghost nodes), the same calls in the same order,
// without walking dry walls. With periodic increments, the seam classes -1, 0, +1 in turn, the
// other two around the query moved by -inc / +inc (its cell and offset found again off the
// increment axis), as the CPU CellList does.
template <class Fn>
SPH_HD SPH_INLINE void for_each_neighbour(const CellGrid& g, const uint32_t* __restrict__ start,
                                          const float4* __restrict__ pos, const CellCoord& c, const Vec3f& oi,
                                          float support2, Fn&& fn, const uint8_t* fluid_cells = nullptr) {
  if (g.inc_axis < 0) {
    walk_seam_class<false>(g, start, pos, c, oi, support2, fn, fluid_cells, 0);
    return;
  }
  const Vec3d o = cell_origin(g, c);
  const Vec3d x{o.x + double(oi.x), o.y + double(oi.y), o.z + double(oi.z)};
  for (int k = -1; k <= 1; ++k) {
    if (k == 0) {
      walk_seam_class<true>(g, start, pos, c, oi, support2, fn, fluid_cells, 0);
      continue;
    }
    const Vec3d q = g.seam_query(x, k);
    CellCoord cq = cell_coord_of(g, q);
    const Vec3d oq = cell_origin(g, cq);
    Vec3f off{float(q.x - oq.x), float(q.y - oq.y), float(q.z - oq.z)};
    if (g.inc_axis == 0) {
      cq.x = c.x;
      off.x = oi.x;
    } else {
      cq.y = c.y;
      off.y = oi.y;
    }
    walk_seam_class<true>(g, start, pos, cq, off, support2, fn, fluid_cells, k);
  }
}

// The plain walk (no periodic increments) on the stencil of `reach` cells, less the cells
// farther than sqrt(prune2) from the query: the same calls as for_each_neighbour's, in its order,
// for the j of the cells visited. The neighbour lists' build (neighbour_list.cuh: reach + 1,
// pruned at 2h + skin) and for_each_neighbour_since_sort.
template <class Fn>
SPH_HD SPH_INLINE void for_each_neighbour_within(const CellGrid& g, const uint32_t* __restrict__ start,
                                                 const float4* __restrict__ pos, const CellCoord& c, const Vec3f& oi,
                                                 float support2, int reach, float prune2, Fn&& fn,
                                                 const uint8_t* fluid_cells = nullptr) {
  walk_seam_class<false, true>(g, start, pos, c, oi, support2, fn, fluid_cells, 0, reach, prune2);
}

// for_each_neighbour over a cell list whose particles have moved by up to `drift` since its sort
// (the neighbour lists keep one sort over several steps, cuda_backend.cu; drift below one cell):
// with drift 0 for_each_neighbour itself; else the stencil one cell wider, less the cells
// farther than sqrt(support2) + drift from the query, which holds every j within the support
// now, so that the walkers other than the interaction (mDBC ghost nodes, probes, floating loads,
// shifting, SPS) miss no pair. The order is the walk's on a fresh sort except where particles
// changed cells. Only without periodic increments (the lists are not kept with them).
template <class Fn>
SPH_HD SPH_INLINE void for_each_neighbour_since_sort(const CellGrid& g, const uint32_t* __restrict__ start,
                                                     const float4* __restrict__ pos, const CellCoord& c,
                                                     const Vec3f& oi, float support2, float drift, Fn&& fn,
                                                     const uint8_t* fluid_cells = nullptr) {
  if (drift > 0.f && g.inc_axis < 0) {
    const float r = sqrtf(support2) + drift;
    for_each_neighbour_within(g, start, pos, c, oi, support2, g.reach + 1, r * r, fn, fluid_cells);
  } else {
    for_each_neighbour(g, start, pos, c, oi, support2, fn, fluid_cells);
  }
}

}  // namespace sph

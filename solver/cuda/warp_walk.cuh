#pragma once
// The interaction's neighbour walk, done by the warp together (device only). The plain walk
// (neighbour_walk.cuh) keeps a warp's lanes in step over shared candidates, but a lane that
// accepted a candidate makes the whole warp run the pair body: about a fifth of the lanes do
// useful work there (docs/PERFORMANCE.md, v3 and v8). Here, when the warp's particles lie in one
// row of cells, the warp walks the union of their stencil rows in tiles of 32 candidates: each
// lane loads one candidate of a tile into shared memory, every lane tests the 32 against its own particle,
// and then each lane runs the body over the candidates it accepted, lanes side by side. The loads
// stay shared (a tile is 32 consecutive particles), and the body runs as often as the busiest
// lane's accepted count per tile, not once per candidate any lane accepted. Each lane still sees
// its neighbours in the plain walk's order (stencil rows, then sorted order).
#include "solver/cuda/neighbour_walk.cuh"

namespace sph {

// Every lane of the warp must call it; lanes with active = false take part in the loads only.
// accept(j, q): whether the lane wants candidate j (besides r^2 < support2), asked before the body.
// Tiles (1, 2 or 4) tiles are loaded and tested before the bodies run, so that a lane's accepted
// candidates of those tiles run back to back (the body runs as often as the busiest lane's count
// over Tiles tiles; bench/warp_stats counts 1 and 4). tile: 32 Tiles float4 of shared memory for
// this warp. Falls back to each lane walking alone (for_each_neighbour, with fluid_cells) when
// the active lanes span several rows of cells, x is periodic or a seam has increments.
template <int Tiles, class Accept, class Fn>
__device__ __forceinline__ void for_each_neighbour_warp(const CellGrid& g, const uint32_t* __restrict__ start,
                                                        const float4* __restrict__ pos, const CellCoord& c,
                                                        const Vec3f& oi, float support2, bool active, float4* tile,
                                                        const uint8_t* fluid_cells, Accept&& accept, Fn&& fn) {
  static_assert(Tiles == 1 || Tiles == 2 || Tiles == 4, "1, 2 or 4 tiles per flush");
  constexpr unsigned kAll = 0xffffffffu;
  const uint32_t row = uint32_t(c.z * g.nc[1] + c.y);
  const uint32_t row_lo = __reduce_min_sync(kAll, active ? row : kAll);
  const uint32_t row_hi = __reduce_max_sync(kAll, active ? row : 0u);
  if (row_lo > row_hi) return;  // no active lane
  if (row_lo != row_hi || g.periodic[0] || g.inc_axis >= 0) {
    if (active)
      for_each_neighbour(
          g, start, pos, c, oi, support2,
          [&](uint32_t j, const Vec3f& dr, float r2, const float4& q) {
            if (accept(j, q)) fn(j, dr, r2, q);
          },
          fluid_cells);
    return;
  }
  const int lane = int(threadIdx.x & 31);
  const int reach = g.reach;
  const int x_lo = max(int(__reduce_min_sync(kAll, active ? uint32_t(c.x) : kAll)) - reach, 0);
  const int x_hi = min(int(__reduce_max_sync(kAll, active ? uint32_t(c.x) : 0u)) + reach, g.nc[0] - 1);
  const int cy = int(row_lo % uint32_t(g.nc[1])), cz = int(row_lo / uint32_t(g.nc[1]));
  const float csx = float(g.cell_size.x), csy = float(g.cell_size.y), csz = float(g.cell_size.z);
  const int ylo = g.dim == 3 ? -reach : 0, yhi = g.dim == 3 ? reach : 0;
  // r_ij of candidate q, whose cell lies cell_index_of(q) - row_start - c.x cells from c along x.
  auto offset = [&](const float4& q, int row_start, float ys, float zs) {
    const int kx = int(cell_index_of(q)) - row_start - c.x;
    return Vec3f{cell_shifted(oi.x, kx, csx) - q.x, ys - q.y, zs - q.z};
  };
  for (int oz = -reach; oz <= reach; ++oz) {
    int nz;
    double unused;
    if (!g.neighbour_coord(cz, oz, 2, nz, unused)) continue;
    const float zs = cell_shifted(oi.z, oz, csz);
    for (int oy = ylo; oy <= yhi; ++oy) {
      int ny = 0;
      if (g.dim == 3 && !g.neighbour_coord(cy, oy, 1, ny, unused)) continue;
      const float ys = cell_shifted(oi.y, oy, csy);
      const int row_start = g.index(0, ny, nz);
      const uint32_t b = start[row_start + x_lo], e = start[row_start + x_hi + 1];
      for (uint32_t base = b; base < e; base += 32 * Tiles) {
        __syncwarp();
#pragma unroll
        for (int q = 0; q < Tiles; ++q)
          if (base + 32 * q + lane < e) tile[32 * q + lane] = pos[base + 32 * q + lane];
        __syncwarp();
        // Bit t of `mine` (t < 32 Tiles): this lane accepts candidate base + t.
        uint64_t mine[2] = {0, 0};
        if (active)
#pragma unroll
          for (int q = 0; q < Tiles; ++q) {
            const int first = 32 * q, count = min(32, int(e - base) - first);
            uint32_t m = 0;
            for (int t = 0; t < count; ++t) {
              const float4 c4 = tile[first + t];
              if (norm2(offset(c4, row_start, ys, zs)) < support2 && accept(base + first + t, c4)) m |= 1u << t;
            }
            mine[q / 2] |= uint64_t(m) << (32 * (q % 2));
          }
        while (mine[0] | mine[1]) {
          int t;
          if (mine[0]) {
            t = __ffsll(mine[0]) - 1;
            mine[0] &= mine[0] - 1;
          } else {
            t = 64 + __ffsll(mine[1]) - 1;
            mine[1] &= mine[1] - 1;
          }
          const float4 c4 = tile[t];
          const Vec3f dr = offset(c4, row_start, ys, zs);
          fn(base + t, dr, norm2(dr), c4);
        }
      }
    }
  }
}

}  // namespace sph

#pragma once
// The interaction's neighbour walk with the pair bodies run in step across the warp.
//
// Why: with one thread per particle walking for_each_neighbour (neighbour_walk.cuh), a warp
// runs the pair body whenever ANY of its 32 threads accepts its current candidate. Only 16% of
// the candidates lie within 2h, and the 32 particles of a warp see different ones, so the body
// ran with 14 of 32 lanes active on average (Nsight Compute, docs/PERFORMANCE.md v3) and the
// pass was bound by instruction issue. Here each thread first tests candidates and queues the
// accepted ones (r_ij and j) in a small FIFO in shared memory; the warp runs the body, one
// queued pair per thread, only when most of its threads have one waiting (or a queue is full,
// or the candidates are exhausted). The cheap test runs at full width and the body nearly so.
//
// Each thread still sums its pairs in for_each_neighbour's order (the CPU CellList's): the
// queue is first in, first out, and the cursor visits the stencil cells in that order, one cell
// at a time, with the same float arithmetic for r_ij.
//
// Every thread of the warp must call it (the votes are warp-wide); a thread with nothing to walk
// passes walks = false. Host-callable as a single-lane warp, so that a host test can check the
// visits against for_each_neighbour.
#include "solver/cuda/neighbour_walk.cuh"

namespace sph {

SPH_HD SPH_INLINE unsigned warp_ballot(bool v) {
#if defined(__CUDA_ARCH__)
  return __ballot_sync(0xffffffffu, v);
#else
  return v ? 1u : 0u;
#endif
}

SPH_HD SPH_INLINE int popcount32(unsigned v) {
#if defined(__CUDA_ARCH__)
  return __popc(v);
#else
  return __builtin_popcount(v);
#endif
}

// Distance along one axis from a query offset x (in [0, cs) of its cell) to the box of the
// stencil cell o cells away; 0 for the query's own column or when x lies outside its cell.
SPH_HD SPH_INLINE float stencil_gap(int o, float x, float cs) {
  const float d = o < 0 ? x : (o > 0 ? cs - x : 0.f);
  return d > 0.f ? d : 0.f;
}

// The candidates of a query point: the stencil cells one at a time, in for_each_neighbour's
// order (z, then y, then x offsets), skipping cells off a non-periodic edge, empty ones, and
// those whose box lies 2h or more from the query point (about a quarter of the stencil's volume:
// corners and edges). At the interaction every particle lies in the box of the cell it was
// sorted into, or beyond the grid's edge outwards (clamped), so no pair within 2h is skipped;
// the margin covers the rounding of r^2.
struct StencilCursor {
  uint32_t j = 0, end = 0;  // the current cell's remaining range
  int next = 0;             // the next stencil cell, 0 .. 26 (3D) or 0 .. 8 (2D)
  Vec3f shifted;            // o_i - k * cell_size for the current cell: r_ij = shifted - o_j

  // Moves to the next non-empty stencil cell within reach; false when none is left.
  SPH_HD SPH_INLINE bool next_cell(const CellGrid& g, const uint32_t* __restrict__ start, const CellCoord& c,
                                   const Vec3f& oi, float support2) {
    const int cells = g.dim == 3 ? 27 : 9;
    const float csx = float(g.cell_size.x), csy = float(g.cell_size.y), csz = float(g.cell_size.z);
    const float reach2 = support2 * 1.0001f;
    while (next < cells) {
      const int k = next++;
      const int ox = k % 3 - 1;
      const int oy = g.dim == 3 ? (k / 3) % 3 - 1 : 0;
      const int oz = g.dim == 3 ? k / 9 - 1 : k / 3 - 1;
      const float gx = stencil_gap(ox, oi.x, csx), gy = stencil_gap(oy, oi.y, csy), gz = stencil_gap(oz, oi.z, csz);
      if (gx * gx + gy * gy + gz * gz >= reach2) continue;
      int nx, ny = 0, nz;
      double unused;
      if (!g.neighbour_coord(c.z, oz, 2, nz, unused)) continue;
      if (g.dim == 3 && !g.neighbour_coord(c.y, oy, 1, ny, unused)) continue;
      if (!g.neighbour_coord(c.x, ox, 0, nx, unused)) continue;
      const uint32_t cell = uint32_t(g.index(nx, ny, nz));
      j = start[cell];
      end = start[cell + 1];
      if (j == end) continue;
      shifted = Vec3f(oi.x - float(ox) * csx, oi.y - float(oy) * csy, oi.z - float(oz) * csz);
      return true;
    }
    return false;
  }
};

// Calls body(j, type_j, dr, r2) for every candidate j with r2 = |dr|^2 < support2 for which
// accept(j, p_j) is true, in for_each_neighbour's order. `queue` is this thread's first slot of
// kSlots, `stride` apart (shared memory laid out [slot][thread], so that a warp's accesses fall
// in distinct banks). The warp runs the bodies when at least `ready_lanes` of its threads have a
// pair queued; the result does not depend on it, only the speed.
template <int kSlots, class Accept, class Body>
SPH_HD SPH_INLINE void for_each_neighbour_in_step(const CellGrid& g, const uint32_t* __restrict__ start,
                                                  const float4* __restrict__ pos, const CellCoord& c,
                                                  const Vec3f& oi, float support2, bool walks, int ready_lanes,
                                                  float4* queue, int stride, Accept&& accept, Body&& body) {
  StencilCursor cur;
  bool more = walks && cur.next_cell(g, start, c, oi, support2);
  int head = 0, count = 0;
  for (;;) {
    if (more && count < kSlots) {
      const float4 q = pos[cur.j];
      const Vec3f dr{cur.shifted.x - q.x, cur.shifted.y - q.y, cur.shifted.z - q.z};
      if (norm2(dr) < support2 && accept(cur.j, q)) {
        const int slot = head + count < kSlots ? head + count : head + count - kSlots;
        queue[slot * stride] =
            make_float4(dr.x, dr.y, dr.z, float_of((cur.j & kCellIndexMask) | (uint32_t(type_of(q)) << kCellIndexBits)));
        ++count;
      }
      if (++cur.j == cur.end) more = cur.next_cell(g, start, c, oi, support2);
    }
    const unsigned waiting = warp_ballot(count > 0);
    const bool walking = warp_ballot(more) != 0u;
    if (!waiting && !walking) break;
    if (!walking || popcount32(waiting) >= ready_lanes || warp_ballot(count == kSlots) != 0u) {
      if (count > 0) {
        const float4 e = queue[head * stride];
        head = head + 1 == kSlots ? 0 : head + 1;
        --count;
        const uint32_t w = bits_of(e.w);
        const Vec3f dr{e.x, e.y, e.z};
        body(w & kCellIndexMask, uint8_t(w >> kCellIndexBits), dr, norm2(dr));
      }
    }
  }
}

}  // namespace sph

#pragma once
// Per-particle neighbour lists kept over several steps (docs/PERFORMANCE.md, v15; DESIGN.md 4.6).
// At a rebuild (right after a sort) every active particle lists the candidates within 2h + skin
// that the interaction would take (fluid: every other particle; boundary: fluid ones), found by
// the walk of neighbour_walk.cuh on a stencil one cell wider (reach + 1: the reach-cell stencil
// covers only 2h beyond the query's cell), less the cells farther than 2h + skin from the particle. Until the next sort the particles keep their indices
// and their positions stay relative to their sorted cells, so an entry -- j and the cell offset
// (ox, oy, oz) of j's cell from i's -- gives r_ij = o_i - o_j - (ox, oy, oz) * cell_size through
// cell_shifted, exactly as the walk computes it (also through a periodic wrap). The interaction
// then tests r^2 < (2h)^2 on its entries only.
//
// One entry is a uint32: j in the low kListIndexBits bits, the offsets + 3 in 3 bits each above.
// Layout: entry k of particle i at list[k * stride + i] (coalesced over a warp's particles).
// Entries keep the walk's order (stencil rows, then sorted order), so on a rebuild step the
// interaction sums the pairs r < 2h in the walk's order: the same sums, to float rounding (the
// kernels' fused multiply-adds may differ; tests/gpu/test_gpu_list_interaction.cpp).
// Host-callable: tests/gpu/test_neighbour_list.cpp checks the lists against brute force.
#include <cmath>

#include "common/case_description.h"
#include "solver/cuda/neighbour_walk.cuh"

namespace sph {

inline constexpr int kListAxisBits = 3;  // offsets -3..3 along an axis
inline constexpr int kListIndexBits = 32 - 3 * kListAxisBits;
inline constexpr uint32_t kListIndexMask = (1u << kListIndexBits) - 1u;
inline constexpr int kListMaxReach = 3;
// The most particles a list can index.
inline constexpr uint64_t kListMaxParticles = uint64_t(1) << kListIndexBits;

SPH_HD SPH_INLINE uint32_t list_entry(uint32_t j, int ox, int oy, int oz) {
  return j | uint32_t(ox + kListMaxReach) << kListIndexBits |
         uint32_t(oy + kListMaxReach) << (kListIndexBits + kListAxisBits) |
         uint32_t(oz + kListMaxReach) << (kListIndexBits + 2 * kListAxisBits);
}

SPH_HD SPH_INLINE uint32_t list_index(uint32_t e) { return e & kListIndexMask; }

SPH_HD SPH_INLINE int list_axis_offset(uint32_t e, int axis) {
  return int((e >> (kListIndexBits + axis * kListAxisBits)) & ((1u << kListAxisBits) - 1u)) - kListMaxReach;
}

// r_ij of entry e of the particle at offset oi, j's position q: the walk's arithmetic.
SPH_HD SPH_INLINE Vec3f list_dr(const Vec3f& oi, uint32_t e, float csx, float csy, float csz, const float4& q) {
  return {cell_shifted(oi.x, list_axis_offset(e, 0), csx) - q.x, cell_shifted(oi.y, list_axis_offset(e, 1), csy) - q.y,
          cell_shifted(oi.z, list_axis_offset(e, 2), csz) - q.z};
}

// The grid the lists are built on: the cell grid with the stencil one cell wider.
inline CellGrid list_build_grid(const CellGrid& g) {
  CellGrid b = g;
  b.reach = g.reach + 1;
  return b;
}

// Why lists cannot serve this grid with this skin (m), or nullptr when they can: the wider
// stencil must cover 2h + skin along every axis, wrap once on a periodic axis (at least reach + 1
// cells), and the walk must be the plain one (periodic increments walk three seam classes).
inline const char* list_grid_refusal(const CellGrid& g, double support, double skin) {
  if (g.inc_axis >= 0) return "periodic increments (the walk shifts the query across the seam)";
  if (g.reach + 1 > kListMaxReach) return "the stencil is too wide for the entries' offsets";
  for (int a = 0; a < 3; ++a) {
    if (a == 1 && g.dim == 2) continue;
    if (double(g.reach + 1) * g.cell_size[a] < support + skin) return "the skin is wider than one cell";
    if (g.periodic[a] && g.nc[a] < g.reach + 1) return "a periodic axis shorter than the list's stencil";
  }
  return nullptr;
}

// The cell offset of the walk's candidate along one axis, from its dr = (o_i - k cell) - o_j:
// an integer well inside the float rounding of a few cells.
SPH_HD SPH_INLINE int walk_cell_offset(float oi, float q, float dr, float cell) {
  return int(rint((double(oi) - double(q) - double(dr)) / double(cell)));
}

// Calls emit(entry) for every candidate of particle i (at pos[i], in a cell of `build`, the
// list_build_grid) within support2 (that is (2h + skin)^2) that the interaction takes: j != i,
// and j fluid unless i is. A boundary particle skips the rows of dry cells (fluid_cells), as the
// interaction's walk does.
template <class Emit>
SPH_HD SPH_INLINE void for_each_list_entry(const CellGrid& build, const uint32_t* __restrict__ start,
                                           const float4* __restrict__ pos, uint32_t i, float support2,
                                           const uint8_t* fluid_cells, Emit&& emit) {
  const uint8_t fluid_type = uint8_t(ParticleType::Fluid);
  const float4 qi = pos[i];
  const bool fluid = type_of(qi) == fluid_type;
  const Vec3f oi = offset_of(qi);
  const float csx = float(build.cell_size.x), csy = float(build.cell_size.y), csz = float(build.cell_size.z);
  for_each_neighbour_within(
      build, start, pos, cell_coord_of_index(build, cell_index_of(qi)), oi, support2, build.reach, support2,
      [&](uint32_t j, const Vec3f& dr, float, const float4& q) {
        if (j == i || !(fluid || type_of(q) == fluid_type)) return;
        emit(list_entry(j, walk_cell_offset(oi.x, q.x, dr.x, csx), walk_cell_offset(oi.y, q.y, dr.y, csy),
                        walk_cell_offset(oi.z, q.z, dr.z, csz)));
      },
      fluid ? nullptr : fluid_cells);
}

}  // namespace sph

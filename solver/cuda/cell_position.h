#pragma once
// Positions on the device (docs/DESIGN.md section 7.3: "float relative to the cell"): one float4 per
// particle, xyz = the position minus the origin of the particle's cell, w = the cell index
// (30 bits) and the particle type (2 bits) as raw bits. The cell is the one the particle was
// sorted into; until the next sort the offset may leave [0, cell size) (by the distance moved
// since), and the absolute position stays origin(cell) + offset.
//
// Why: the pair loop reads 16 bytes per candidate instead of 24 (double xy + z) and computes
// r_ij in float, exactly: r_ij = (o_i - o_j) - k * cell_size for neighbour cells |k| <= reach
// (1 or 2: k * cell_size is exact) along each axis, also through a periodic wrap (the period is
// a whole number of cells).
// Precision: an offset below 2h carries 2^-24 * 2h of rounding, whatever the domain size; a
// 10^5-step run at 10^4 dp is as accurate as at 10 dp (tests/gpu/test_neighbour_walk.cpp, CellPosition.*).
// Host-callable: the upload/download and the host tests use the same functions.
#include <cuda_runtime.h>

#include <cstdint>
#include <cstring>

#include "common/hd.h"
#include "common/vec.h"
#include "solver/physics/cell_grid.h"

namespace sph {

inline constexpr int kCellIndexBits = 30;
inline constexpr uint32_t kCellIndexMask = (1u << kCellIndexBits) - 1u;

// The GPU's cells: of h in 3D (reach 2; in warp lockstep the 5x5x5 stencil takes 0.60 of the
// 3x3x3 one's iterations and 0.65 of its body runs at 5.3 M, bench/lockstep_stats.h; the DBC
// step 22 % shorter on an H100, docs/PERFORMANCE.md v12), of 2h in 2D (reach 1: a 2h cell there
// holds only about 7 particles).
constexpr int gpu_cell_reach(int dim) { return dim == 3 ? 2 : 1; }

SPH_HD SPH_INLINE uint32_t bits_of(float f) {
#if defined(__CUDA_ARCH__)
  return __float_as_uint(f);
#else
  uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
#endif
}

SPH_HD SPH_INLINE float float_of(uint32_t u) {
#if defined(__CUDA_ARCH__)
  return __uint_as_float(u);
#else
  float f;
  std::memcpy(&f, &u, sizeof f);
  return f;
#endif
}

SPH_HD SPH_INLINE uint32_t cell_index_of(const float4& p) { return bits_of(p.w) & kCellIndexMask; }
SPH_HD SPH_INLINE uint8_t type_of(const float4& p) { return uint8_t(bits_of(p.w) >> kCellIndexBits); }
SPH_HD SPH_INLINE Vec3f offset_of(const float4& p) { return {p.x, p.y, p.z}; }

struct CellCoord {
  int x = 0, y = 0, z = 0;
};

SPH_HD SPH_INLINE CellCoord cell_coord_of_index(const CellGrid& g, uint32_t cell) {
  const uint32_t nx = uint32_t(g.nc[0]), ny = uint32_t(g.nc[1]);
  const uint32_t row = cell / nx;
  return {int(cell - row * nx), int(row % ny), int(row / ny)};
}

SPH_HD SPH_INLINE CellCoord cell_coord_of(const CellGrid& g, const Vec3d& x) {
  return {g.coord(x.x, 0), g.dim == 3 ? g.coord(x.y, 1) : 0, g.coord(x.z, 2)};
}

// fma on both sides so that host and device agree to the bit.
SPH_HD SPH_INLINE Vec3d cell_origin(const CellGrid& g, const CellCoord& c) {
  return {fma(double(c.x), g.cell_size.x, g.origin.x), fma(double(c.y), g.cell_size.y, g.origin.y),
          fma(double(c.z), g.cell_size.z, g.origin.z)};
}

SPH_HD SPH_INLINE float4 make_cell_position(const Vec3f& offset, uint32_t cell, uint8_t type) {
  return make_float4(offset.x, offset.y, offset.z, float_of((cell & kCellIndexMask) | (uint32_t(type) << kCellIndexBits)));
}

// x relative to cell c (c's index and coordinates given).
SPH_HD SPH_INLINE float4 cell_position_in(const CellGrid& g, const Vec3d& x, const CellCoord& c, uint32_t cell,
                                          uint8_t type) {
  const Vec3d o = cell_origin(g, c);
  return make_cell_position(Vec3f(float(x.x - o.x), float(x.y - o.y), float(x.z - o.z)), cell, type);
}

// x in the cell that contains it (the cell list's cell).
SPH_HD SPH_INLINE float4 cell_position(const CellGrid& g, const Vec3d& x, uint8_t type) {
  const CellCoord c = cell_coord_of(g, x);
  return cell_position_in(g, x, c, uint32_t(g.index(c.x, c.y, c.z)), type);
}

// x stored relative to the cell p already refers to (between sorts).
SPH_HD SPH_INLINE float4 cell_position_same_cell(const CellGrid& g, const float4& p, const Vec3d& x) {
  const uint32_t cell = cell_index_of(p);
  return cell_position_in(g, x, cell_coord_of_index(g, cell), cell, type_of(p));
}

SPH_HD SPH_INLINE Vec3d absolute_position(const CellGrid& g, const float4& p) {
  const Vec3d o = cell_origin(g, cell_coord_of_index(g, cell_index_of(p)));
  return {o.x + double(p.x), o.y + double(p.y), o.z + double(p.z)};
}

}  // namespace sph

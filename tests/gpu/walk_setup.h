#pragma once
// The random particle layout of the neighbour-walk tests (host and device): particles of types
// k % 3 in sorted order, listed by the CPU CellList and laid out as the CUDA backend holds them
// (sorted, cell-relative float4, the CSR of cell starts with the flagged bucket).
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "solver/cpu/cell_list.h"
#include "solver/cuda/cell_position.h"

namespace sph {

struct WalkCase {
  int dim;
  bool px, py;
  int reach = 1;        // cells of support / reach (cell_grid.h)
  double len_x = 0;     // > 0: the x period in kernel supports (a short period), else 1 m
  int inc_axis = -1;    // periodic increments on this axis (cell_grid.h), in supports
  Vec3d inc{};
};

// The grids every walk test runs on: 2D and 3D, without periodicity and periodic along x, y or
// both, with cells of 2h and of h; periods of 1, 1.5 and 2.4 kernel supports (a cell visited
// through several images); periodic increments on x and on y
// (INSTANTIATE_TEST_SUITE_P(Grids, Suite, ::testing::ValuesIn(kWalkCases))).
inline const WalkCase kWalkCases[] = {
    {2, false, false}, {2, true, false}, {3, false, false}, {3, true, true}, {3, false, true},
    {2, true, false, 2}, {3, false, false, 2}, {3, true, true, 2}, {3, false, true, 2},
    {2, true, false, 1, 1.0}, {2, true, false, 1, 1.5}, {2, true, false, 2, 1.0}, {3, true, true, 1, 2.4},
    {3, true, false, 2, 1.5}, {2, true, false, 1, 0, 0, {0, 0, 0.37}}, {2, true, false, 2, 1.5, 0, {0, 0, -1.3}},
    {3, true, true, 1, 0, 0, {0, 0.61, 0.23}}, {3, true, true, 2, 2.4, 0, {0, -0.4, 0.9}},
    {3, true, false, 1, 0, 0, {0, 0.5, 0.3}}, {3, false, true, 2, 0, 1, {0.7, 0, -0.35}},
    {3, true, true, 1, 0, 1, {0.45, 0, 0.2}}};

// The case's domain: x from -0.3 (1 m long, or len_x supports), y 0.1..0.6 in 3D, z -0.2..0.5.
inline void walk_domain(const WalkCase& s, double support, Vec3d& lo, Vec3d& hi) {
  lo = {-0.3, s.dim == 3 ? 0.1 : 0.0, -0.2};
  hi = {s.len_x > 0 ? lo.x + s.len_x * support : 0.7, s.dim == 3 ? 0.6 : 0.0, 0.5};
}

inline PeriodicIncrements walk_increments(const WalkCase& s, double support) {
  return {s.inc_axis, s.inc * support};
}

// Random particles (type k % 3 in sorted order) in the case's grid, listed by the CPU CellList
// and laid out as the device holds them: sorted, cell-relative, with the CSR of cell starts.
struct WalkSetup {
  Vec3d lo, hi;
  CellGrid grid;
  double support = 0.11;
  CellList cells;
  std::vector<Vec3d> sorted;
  std::vector<uint32_t> start;
  std::vector<float4> rel;
};

inline void make_walk_setup(const WalkCase& s, WalkSetup& w) {
  walk_domain(s, w.support, w.lo, w.hi);
  const Vec3d lo = w.lo, hi = w.hi;
  bool ok = false;
  w.grid = make_cell_grid(lo, hi, w.support, s.dim, s.px, s.py, ok, s.reach, walk_increments(s, w.support));
  ASSERT_TRUE(ok);
  ASSERT_EQ(w.grid.inc_axis, s.inc_axis);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  const size_t n = s.dim == 2 ? 3000 : 6000;
  std::vector<Vec3d> pos(n);
  for (auto& x : pos)
    x = {lo.x + (hi.x - lo.x) * (s.px ? u(rng) : 1.1 * u(rng) - 0.05),
         s.dim == 3 ? lo.y + (hi.y - lo.y) * (s.py ? u(rng) : 1.1 * u(rng) - 0.05) : 0.0,
         lo.z + (hi.z - lo.z) * (1.1 * u(rng) - 0.05)};
  std::vector<uint8_t> flagged(n, 0);
  for (size_t i = 0; i < n; i += 97) flagged[i] = 1;

  w.cells.build(w.grid, pos.data(), flagged.data(), n);
  w.sorted.resize(n);
  for (size_t k = 0; k < n; ++k) w.sorted[k] = pos[w.cells.order()[k]];
  // The device's CSR of cell starts: start[c] for cells and the flagged bucket, then n.
  const int nc = w.grid.cell_count();
  w.start.resize(size_t(nc) + 2);
  for (int c = 0; c <= nc; ++c) w.start[c] = w.cells.begin(c);
  w.start[nc + 1] = uint32_t(n);
  w.rel.resize(n);
  for (size_t k = 0; k < n; ++k) w.rel[k] = cell_position(w.grid, w.sorted[k], uint8_t(k % 3));
}

}  // namespace sph

// The CUDA backend's neighbour walk (solver/cuda/neighbour_walk.cuh, run here on the host, on
// the cell-relative float positions of solver/cuda/cell_position.h) visits the pairs the CPU
// CellList (cells of 2h) visits -- which tests/solver checks against brute force -- with r_ij
// equal to the CPU's double r_ij within float rounding of the support: in the same order on
// cells of 2h, the same set on cells of h. Pairs may differ only where r_ij lies within that
// rounding of the cut-off (where the kernel is 0). Random particles in 2D and 3D, with and
// without periodicity, some flagged.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <tuple>
#include <vector>

#include "common/case_description.h"
#include "solver/cpu/cell_list.h"
#include "solver/cuda/neighbour_walk.cuh"
#include "walk_setup.h"

namespace sph {
namespace {

class GpuNeighbourWalk : public ::testing::TestWithParam<WalkCase> {};

TEST_P(GpuNeighbourWalk, SamePairsAsCpuCellList) {
  WalkSetup w;
  make_walk_setup(GetParam(), w);
  if (HasFatalFailure()) return;
  const CellGrid& grid = w.grid;
  const CellList& cells = w.cells;
  // The CPU's cells of 2h over the particles in the walk's order: ref.order()[m] = walk index.
  const bool same_grid = grid.reach == 1;
  bool ok = false;
  const CellGrid grid2h = make_cell_grid(w.lo, w.hi, w.support, grid.dim, grid.periodic[0], grid.periodic[1], ok, 1,
                                         {grid.inc_axis, grid.inc});
  ASSERT_TRUE(ok);
  std::vector<uint8_t> tail(w.sorted.size(), 0);
  for (size_t k = cells.active_count(); k < tail.size(); ++k) tail[k] = 1;
  CellList ref;
  ref.build(grid2h, w.sorted.data(), tail.data(), w.sorted.size());
  std::vector<Vec3d> ref_pos(w.sorted.size());
  for (size_t m = 0; m < ref_pos.size(); ++m) ref_pos[m] = w.sorted[ref.order()[m]];
  if (same_grid) ASSERT_TRUE(std::is_sorted(ref.order().begin(), ref.order().end()));  // one sort: one order
  const double support = w.support, support2 = support * support;
  const std::vector<Vec3d>& sorted = w.sorted;
  const std::vector<uint32_t>& start = w.start;
  const std::vector<float4>& rel = w.rel;

  // Float rounding of an offset (< 2 cells) and of the cell shift: a few ulps of 3 supports.
  const double tol = 4.0 * 3.0 * support * 0x1p-24;
  size_t pairs = 0, at_cutoff = 0;
  double worst = 0;
  for (size_t i = 0; i < cells.active_count(); ++i) {
    std::vector<std::tuple<uint32_t, Vec3d, double>> cpu;
    std::vector<std::tuple<uint32_t, Vec3f, float>> gpu;
    ref.for_each_neighbour(sorted[i], ref_pos.data(), support2, [&](uint32_t m, const Vec3d& dr, double r2) {
      cpu.emplace_back(ref.order()[m], dr, r2);
    });
    const CellCoord c = cell_coord_of_index(grid, cell_index_of(rel[i]));
    ASSERT_EQ(uint32_t(grid.cell_of(sorted[i])), cell_index_of(rel[i]));
    ASSERT_EQ(uint8_t(i % 3), type_of(rel[i]));
    for_each_neighbour(grid, start.data(), rel.data(), c, offset_of(rel[i]), float(support2),
                       [&](uint32_t j, const Vec3f& dr, float r2, const float4& q) {
                         EXPECT_EQ(cell_index_of(q), cell_index_of(rel[j]));
                         gpu.emplace_back(j, dr, r2);
                       });
    if (!same_grid) {  // the same pairs, in another order (a short period: j once per image)
      const auto by_j = [](const auto& x, const auto& y) {
        const auto& dx = std::get<1>(x);
        const auto& dy = std::get<1>(y);
        return std::tie(std::get<0>(x), dx.x, dx.y, dx.z) < std::tie(std::get<0>(y), dy.x, dy.y, dy.z);
      };
      std::sort(cpu.begin(), cpu.end(), by_j);
      std::sort(gpu.begin(), gpu.end(), by_j);
    }
    size_t a = 0, b = 0;
    while (a < cpu.size() || b < gpu.size()) {
      // The same pair: the same j through the same image (r_ij equal up to rounding; two images
      // of j differ by a period, at least 2h).
      if (a < cpu.size() && b < gpu.size() && std::get<0>(cpu[a]) == std::get<0>(gpu[b])) {
        const Vec3d d = std::get<1>(cpu[a]) - Vec3d(std::get<1>(gpu[b]));
        const double diff = std::max({std::fabs(d.x), std::fabs(d.y), std::fabs(d.z)});
        if (diff < 0.5 * support) {
          worst = std::max(worst, diff);
          ++a, ++b;
          continue;
        }
      }
      // A pair seen by one walk only must sit at the cut-off.
      const bool cpu_only =
          b == gpu.size() || (a < cpu.size() && std::fabs(std::sqrt(std::get<2>(cpu[a])) - support) < tol);
      const double r = cpu_only ? std::sqrt(std::get<2>(cpu[a])) : std::sqrt(double(std::get<2>(gpu[b])));
      ASSERT_LT(std::fabs(r - support), tol) << "particle " << i << ": pair at r = " << r << " seen by one walk only";
      // A period of exactly 2h puts every particle's own images at the cut-off: not counted.
      const uint32_t j = cpu_only ? std::get<0>(cpu[a]) : std::get<0>(gpu[b]);
      if (j != i) ++at_cutoff;
      if (cpu_only) ++a;
      else ++b;
    }
    pairs += cpu.size();
  }
  EXPECT_LT(worst, tol);
  EXPECT_GT(pairs, 10 * cells.active_count());  // the walk found neighbours at all
  EXPECT_LE(at_cutoff, pairs / 10000);           // and almost none sit at the cut-off
}

// With fluid_cells, the walk skips the rows of cells that hold no fluid (type Fluid = 2), and
// nothing else: the fluid neighbours it reports are the plain walk's, in the same order. Fluid
// only where x < 0.1 here, so that many rows are dry.
TEST_P(GpuNeighbourWalk, FluidCellsSkipOnlyRowsWithoutFluid) {
  WalkSetup w;
  make_walk_setup(GetParam(), w);
  if (HasFatalFailure()) return;
  const uint8_t fluid = uint8_t(ParticleType::Fluid);
  for (size_t k = 0; k < w.rel.size(); ++k)
    if (w.sorted[k].x >= 0.1 && type_of(w.rel[k]) == fluid) w.rel[k] = cell_position(w.grid, w.sorted[k], 0);
  std::vector<uint8_t> wet(size_t(w.grid.cell_count()), 0);
  for (size_t k = 0; k < w.cells.active_count(); ++k)
    if (type_of(w.rel[k]) == fluid) wet[cell_index_of(w.rel[k])] = 1;
  const float support2 = float(w.support * w.support);
  size_t fluid_pairs = 0, calls_plain = 0, calls_skipping = 0;
  for (size_t i = 0; i < w.cells.active_count(); ++i) {
    const CellCoord c = cell_coord_of_index(w.grid, cell_index_of(w.rel[i]));
    std::vector<uint32_t> plain, skipping;
    for_each_neighbour(w.grid, w.start.data(), w.rel.data(), c, offset_of(w.rel[i]), support2,
                       [&](uint32_t j, const Vec3f&, float, const float4& q) {
                         ++calls_plain;
                         if (type_of(q) == fluid) plain.push_back(j);
                       });
    for_each_neighbour(
        w.grid, w.start.data(), w.rel.data(), c, offset_of(w.rel[i]), support2,
        [&](uint32_t j, const Vec3f&, float, const float4& q) {
          ++calls_skipping;
          if (type_of(q) == fluid) skipping.push_back(j);
        },
        wet.data());
    ASSERT_EQ(plain, skipping) << "particle " << i;
    fluid_pairs += plain.size();
  }
  EXPECT_GT(fluid_pairs, w.cells.active_count());  // fluid neighbours were found at all
  // and the dry rows (most of a long box) were skipped
  if (GetParam().len_x == 0) EXPECT_LT(calls_skipping, calls_plain * 3 / 4);
}

// Integration in cell-relative float (docs/DESIGN.md section 7.3): 10^5 steps of a particle re-binned
// at every step as the solver does. Each store rounds once to the float grid of an offset below
// two cells, so the error is bounded by steps * 2^-24 * 2 cells whatever the domain size: the
// same at 9000 dp from the origin as at 0 (global float positions would carry 2^-24 * 10^4 dp
// per step there). A fast particle (0.02 h per step, the CFL's order) and a creeping one (1e-5
// of that, below one float step per step: the worst case) are both checked.
TEST(CellPosition, LongRunErrorIsBoundedAndIndependentOfTheDomainSize) {
  const double dp = 0.01, h = 2 * dp, steps = 100000;
  bool ok = false;
  const CellGrid grid = make_cell_grid({0, 0, 0}, {2e4 * dp, 0, 100 * dp}, 2 * h, 2, false, false, ok);
  ASSERT_TRUE(ok);
  const double bound = steps * 0x1p-24 * 2 * grid.cell_size.x;
  for (double speed : {0.02 * h, 2e-7 * h}) {  // displacement per step
    double err[2] = {0, 0};
    for (int k = 0; k < 2; ++k) {
      Vec3d exact{k * 9000 * dp + 0.123 * dp, 0, 50.3 * dp};
      float4 p = cell_position(grid, exact, 2);
      for (int step = 0; step < steps; ++step) {
        const Vec3d dx = Vec3d{1.0 + 0.01 * std::sin(0.001 * step), 0, 0.1 * std::cos(0.001 * step)} * speed;
        exact += dx;
        p = cell_position_same_cell(grid, p, absolute_position(grid, p) + dx);  // the integrator's store
        p = cell_position(grid, absolute_position(grid, p), type_of(p));        // the sort's re-binning
      }
      const Vec3d got = absolute_position(grid, p);
      err[k] = std::max(std::fabs(got.x - exact.x), std::fabs(got.z - exact.z));
      EXPECT_EQ(type_of(p), 2);
    }
    EXPECT_LT(err[0], bound) << "displacement per step " << speed / h << " h";
    EXPECT_NEAR(err[1], err[0], 0.01 * bound) << "displacement per step " << speed / h << " h";
    if (speed > 1e-3 * h) EXPECT_LT(err[0], 1e-4 * dp);  // a moving particle: far inside the bound
  }
}

INSTANTIATE_TEST_SUITE_P(Grids, GpuNeighbourWalk, ::testing::ValuesIn(kWalkCases));

}  // namespace
}  // namespace sph

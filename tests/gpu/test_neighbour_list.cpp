// The CUDA backend's neighbour lists (solver/cuda/neighbour_list.cuh), built here on the host
// from the device's cell-relative positions: each particle's list holds exactly the pairs within
// 2h + skin of a brute-force search over all particles and their periodic images (fluid: every
// other particle; boundary: fluid ones), with r_ij from the entry's offsets equal to x_i - x_j
// within float rounding, and in the interaction walk's order: the entries within 2h are the
// walk's pairs, one by one, with the same r_ij to the bit. And the walk of the other passes
// between the lists' sorts (for_each_neighbour_since_sort) misses no pair after the particles moved.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "common/case_description.h"
#include "solver/cuda/neighbour_list.cuh"
#include "walk_setup.h"

namespace sph {
namespace {

struct ListCase {
  WalkCase grid;
  double skin;  // fraction of the support
};

// 2D (cells of 2h) and 3D (cells of h and of 2h), open and periodic in x, y or both, a period of
// 2.4 supports in x and y (j through two images) and of 1.5 supports with cells of h.
const ListCase kListCases[] = {
    {{2, false, false, 1}, 0.15}, {{2, true, false, 1}, 0.15},  {{2, true, false, 1}, 0.9},
    {{3, false, false, 2}, 0.15}, {{3, true, true, 2}, 0.15},   {{3, false, true, 2}, 0.45},
    {{3, true, true, 1}, 0.2},    {{3, true, true, 1, 2.4}, 0.2}, {{3, true, false, 2, 1.5}, 0.15},
};

class GpuNeighbourList : public ::testing::TestWithParam<ListCase> {};

struct Pair {
  uint32_t j;
  Vec3d dr;
};

// Every pair (i, j, image) with |x_i - x_j - image| < radius that particle i's list must hold.
std::vector<Pair> brute_force(const WalkSetup& w, size_t i, size_t active, double radius) {
  const uint8_t fluid = uint8_t(ParticleType::Fluid);
  const bool fluid_i = type_of(w.rel[i]) == fluid;
  const CellGrid& g = w.grid;
  const int kx = g.periodic[0] ? 3 : 0, ky = g.periodic[1] ? 3 : 0;
  std::vector<Pair> out;
  for (int ix = -kx; ix <= kx; ++ix)
    for (int iy = -ky; iy <= ky; ++iy)
      for (size_t j = 0; j < active; ++j) {
        if (j == i || !(fluid_i || type_of(w.rel[j]) == fluid)) continue;
        const Vec3d image{ix * g.period[0], iy * g.period[1], 0};
        const Vec3d dr = w.sorted[i] - (w.sorted[j] + image);
        if (norm2(dr) < radius * radius) out.push_back({uint32_t(j), dr});
      }
  return out;
}

std::vector<uint8_t> wet_cells(const WalkSetup& w) {
  std::vector<uint8_t> wet(size_t(w.grid.cell_count()), 0);
  for (size_t k = 0; k < w.cells.active_count(); ++k)
    if (type_of(w.rel[k]) == uint8_t(ParticleType::Fluid)) wet[cell_index_of(w.rel[k])] = 1;
  return wet;
}

TEST_P(GpuNeighbourList, HoldsExactlyThePairsWithinTheSkinOfBruteForce) {
  WalkSetup w;
  make_walk_setup(GetParam().grid, w);
  if (HasFatalFailure()) return;
  const double radius = w.support * (1 + GetParam().skin);
  ASSERT_EQ(list_grid_refusal(w.grid, w.support, radius - w.support), nullptr);
  const CellGrid build = list_build_grid(w.grid);
  const std::vector<uint8_t> wet = wet_cells(w);
  const float csx = float(w.grid.cell_size.x), csy = float(w.grid.cell_size.y), csz = float(w.grid.cell_size.z);
  // Float rounding of an offset (< 2 cells) and of the cell shift (< 4 cells).
  const double tol = 4.0 * 4.0 * radius * 0x1p-24;
  const size_t active = w.cells.active_count();
  size_t entries = 0, at_cutoff = 0;
  double worst = 0;
  for (size_t i = 0; i < active; i += 3) {  // a third of the particles: brute force is n^2
    std::vector<Pair> expected = brute_force(w, i, active, radius);
    std::vector<bool> matched(expected.size(), false);
    std::vector<uint32_t> list;
    for_each_list_entry(build, w.start.data(), w.rel.data(), uint32_t(i), float(radius * radius), wet.data(),
                        [&](uint32_t e) { list.push_back(e); });
    for (uint32_t e : list) {
      const uint32_t j = list_index(e);
      ASSERT_LT(j, active);
      const Vec3d dr(list_dr(offset_of(w.rel[i]), e, csx, csy, csz, w.rel[j]));
      bool found = false;
      for (size_t m = 0; m < expected.size() && !found; ++m) {
        if (matched[m] || expected[m].j != j) continue;
        const Vec3d d = expected[m].dr - dr;
        const double diff = std::max({std::fabs(d.x), std::fabs(d.y), std::fabs(d.z)});
        if (diff < tol) {
          matched[m] = found = true;
          worst = std::max(worst, diff);
        }
      }
      if (!found) {  // listed, not within the radius: must sit at the cut-off
        ASSERT_LT(std::fabs(norm(dr) - radius), tol) << "particle " << i << ": entry j = " << j << " at r = " << norm(dr);
        ++at_cutoff;
      }
    }
    for (size_t m = 0; m < expected.size(); ++m)
      if (!matched[m]) {
        ASSERT_LT(std::fabs(norm(expected[m].dr) - radius), tol)
            << "particle " << i << ": pair j = " << expected[m].j << " at r = " << norm(expected[m].dr) << " not listed";
        ++at_cutoff;
      }
    entries += list.size();
  }
  EXPECT_LT(worst, tol);
  EXPECT_GT(entries, 10 * active / 3);  // the lists hold neighbours at all
  EXPECT_LE(at_cutoff, entries / 10000);
}

TEST_P(GpuNeighbourList, EntriesWithinTheSupportAreTheWalksPairsInItsOrder) {
  WalkSetup w;
  make_walk_setup(GetParam().grid, w);
  if (HasFatalFailure()) return;
  const double radius = w.support * (1 + GetParam().skin);
  const CellGrid build = list_build_grid(w.grid);
  const std::vector<uint8_t> wet = wet_cells(w);
  const float csx = float(w.grid.cell_size.x), csy = float(w.grid.cell_size.y), csz = float(w.grid.cell_size.z);
  const float support2 = float(w.support * w.support);
  const uint8_t fluid = uint8_t(ParticleType::Fluid);
  struct Seen {
    uint32_t j;
    float dr[3], r2;
    bool operator==(const Seen& o) const { return std::memcmp(this, &o, sizeof *this) == 0; }
  };
  size_t pairs = 0;
  for (size_t i = 0; i < w.cells.active_count(); ++i) {
    const float4 qi = w.rel[i];
    const bool fluid_i = type_of(qi) == fluid;
    std::vector<Seen> walk, listed;
    // The interaction's walk (cuda_interaction.cu): its accept test, its dry-row skipping.
    for_each_neighbour(
        w.grid, w.start.data(), w.rel.data(), cell_coord_of_index(w.grid, cell_index_of(qi)), offset_of(qi), support2,
        [&](uint32_t j, const Vec3f& dr, float r2, const float4& q) {
          if (j != i && (fluid_i || type_of(q) == fluid)) walk.push_back({j, {dr.x, dr.y, dr.z}, r2});
        },
        fluid_i ? nullptr : wet.data());
    for_each_list_entry(build, w.start.data(), w.rel.data(), uint32_t(i), float(radius * radius), wet.data(),
                        [&](uint32_t e) {
                          const uint32_t j = list_index(e);
                          const Vec3f dr = list_dr(offset_of(qi), e, csx, csy, csz, w.rel[j]);
                          const float r2 = norm2(dr);
                          if (r2 < support2) listed.push_back({j, {dr.x, dr.y, dr.z}, r2});
                        });
    ASSERT_EQ(walk.size(), listed.size()) << "particle " << i;
    for (size_t k = 0; k < walk.size(); ++k)
      ASSERT_TRUE(walk[k] == listed[k]) << "particle " << i << ", pair " << k << ": walk j = " << walk[k].j
                                        << ", list j = " << listed[k].j;
    pairs += walk.size();
  }
  EXPECT_GT(pairs, 10 * w.cells.active_count());
}

// Between the lists' sorts the other walkers (mDBC ghost nodes, probes, ...) walk the old cell
// list with for_each_neighbour_since_sort: after every particle moved by up to `drift` (half the
// skin, its position kept relative to its sorted cell as the integrator keeps it), the walk finds
// exactly the pairs within 2h of brute force at the new positions (fluid and boundary alike).
TEST_P(GpuNeighbourList, WalkSinceTheSortFindsThePairsAfterTheParticlesMoved) {
  WalkSetup w;
  make_walk_setup(GetParam().grid, w);
  if (HasFatalFailure()) return;
  const double drift = 0.5 * GetParam().skin * w.support;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  const size_t active = w.cells.active_count();
  for (size_t k = 0; k < active; ++k) {
    Vec3d d{u(rng), w.grid.dim == 3 ? u(rng) : 0.0, u(rng)};
    while (norm(d) > 1) d = d * 0.5;
    w.sorted[k] = w.sorted[k] + d * drift;
    w.rel[k] = cell_position_same_cell(w.grid, w.rel[k], w.sorted[k]);
  }
  const double tol = 4.0 * 4.0 * w.support * 0x1p-24;
  size_t pairs = 0, at_cutoff = 0;
  for (size_t i = 0; i < active; i += 3) {
    std::vector<Pair> expected = brute_force(w, i, active, w.support);
    std::vector<bool> matched(expected.size(), false);
    size_t found_pairs = 0;
    const float4 qi = w.rel[i];
    const bool fluid_i = type_of(qi) == uint8_t(ParticleType::Fluid);
    for_each_neighbour_since_sort(
        w.grid, w.start.data(), w.rel.data(), cell_coord_of_index(w.grid, cell_index_of(qi)), offset_of(qi),
        float(w.support * w.support), float(drift), [&](uint32_t j, const Vec3f& dr, float, const float4& q) {
          if (j == i || !(fluid_i || type_of(q) == uint8_t(ParticleType::Fluid))) return;
          ++found_pairs;
          for (size_t m = 0; m < expected.size(); ++m) {
            if (matched[m] || expected[m].j != j) continue;
            const Vec3d d = expected[m].dr - Vec3d(dr);
            if (std::max({std::fabs(d.x), std::fabs(d.y), std::fabs(d.z)}) < tol) {
              matched[m] = true;
              return;
            }
          }
          EXPECT_LT(std::fabs(norm(Vec3d(dr)) - w.support), tol) << "particle " << i << ": j = " << j << " walked";
          ++at_cutoff;
        });
    for (size_t m = 0; m < expected.size(); ++m)
      if (!matched[m]) {
        ASSERT_LT(std::fabs(norm(expected[m].dr) - w.support), tol)
            << "particle " << i << ": pair j = " << expected[m].j << " at r = " << norm(expected[m].dr) << " missed";
        ++at_cutoff;
      }
    pairs += found_pairs;
  }
  EXPECT_GT(pairs, 10 * active / 3);
  EXPECT_LE(at_cutoff, pairs / 10000);
}

INSTANTIATE_TEST_SUITE_P(Grids, GpuNeighbourList, ::testing::ValuesIn(kListCases));

TEST(NeighbourListEntry, PacksTheIndexAndEveryOffset) {
  for (uint32_t j : {0u, 12345u, kListIndexMask})
    for (int ox = -3; ox <= 3; ++ox)
      for (int oy = -3; oy <= 3; ++oy)
        for (int oz = -3; oz <= 3; ++oz) {
          const uint32_t e = list_entry(j, ox, oy, oz);
          ASSERT_EQ(list_index(e), j);
          ASSERT_EQ(list_axis_offset(e, 0), ox);
          ASSERT_EQ(list_axis_offset(e, 1), oy);
          ASSERT_EQ(list_axis_offset(e, 2), oz);
        }
}

// The lists serve a grid whose stencil, one cell wider, covers 2h + skin and wraps once.
TEST(NeighbourListEntry, RefusesGridsTheWiderStencilCannotServe) {
  const double support = 0.1;
  bool ok = false;
  const CellGrid h3 = make_cell_grid({0, 0, 0}, {1, 1, 1}, support, 3, false, false, ok, 2);  // cells of h
  ASSERT_TRUE(ok);
  EXPECT_EQ(list_grid_refusal(h3, support, 0.5 * support), nullptr);  // 3 cells of h = 2h + h
  EXPECT_NE(list_grid_refusal(h3, support, 0.51 * support), nullptr);
  const CellGrid short_x = make_cell_grid({0, 0, 0}, {0.1, 1, 1}, support, 3, true, false, ok, 2);  // 2 cells
  ASSERT_TRUE(ok);
  EXPECT_NE(list_grid_refusal(short_x, support, 0.1 * support), nullptr);
  const CellGrid incs = make_cell_grid({0, 0, 0}, {1, 0, 1}, support, 2, true, false, ok, 1, {0, {0, 0, 0.3}});
  ASSERT_TRUE(ok);
  ASSERT_EQ(incs.inc_axis, 0);
  EXPECT_NE(list_grid_refusal(incs, support, 0.1 * support), nullptr);
}

}  // namespace
}  // namespace sph

// The cell list finds exactly the pairs a brute-force search finds (every periodic image within
// the support, once each), on random particles in 2D and 3D, with and without periodicity, with
// periods down to one kernel support and with periodic increments (x_j's image k periods up
// along the increment axis is x_j + k L e_axis - k inc).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "solver/cpu/cell_list.h"

namespace sph {
namespace {

struct GridCase {
  int dim;
  bool px, py;
  double len_x = 0;   // > 0: the x period in kernel supports, else 1 m
  int inc_axis = -1;  // periodic increments on this axis, in supports
  Vec3d inc{};
};

class NeighbourSearch : public ::testing::TestWithParam<GridCase> {};

TEST_P(NeighbourSearch, EqualsBruteForce) {
  const GridCase s = GetParam();
  const double support = 0.11;
  const Vec3d lo{-0.3, s.dim == 3 ? 0.1 : 0.0, -0.2};
  const Vec3d hi{s.len_x > 0 ? lo.x + s.len_x * support : 0.7, s.dim == 3 ? 0.6 : 0.0, 0.5};
  bool ok = false;
  const CellGrid grid = make_cell_grid(lo, hi, support, s.dim, s.px, s.py, ok, 1, {s.inc_axis, s.inc * support});
  ASSERT_TRUE(ok);
  ASSERT_EQ(grid.inc_axis, s.inc_axis);
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(0, 1);
  const size_t n = s.dim == 2 ? 3000 : 6000;
  std::vector<Vec3d> pos(n);
  for (auto& x : pos) {
    // A few particles outside the domain on non-periodic axes (clamped to edge cells).
    x = {lo.x + (hi.x - lo.x) * (s.px ? u(rng) : 1.1 * u(rng) - 0.05),
         s.dim == 3 ? lo.y + (hi.y - lo.y) * (s.py ? u(rng) : 1.1 * u(rng) - 0.05) : 0.0,
         lo.z + (hi.z - lo.z) * (1.1 * u(rng) - 0.05)};
  }
  std::vector<uint8_t> flagged(n, 0);
  flagged[7] = flagged[100] = 1;  // flagged particles are nobody's neighbours
  CellList cl;
  cl.build(grid, pos.data(), flagged.data(), n);
  std::vector<Vec3d> sorted(n);
  std::vector<uint32_t> orig(n);
  for (size_t k = 0; k < n; ++k) {
    sorted[k] = pos[cl.order()[k]];
    orig[k] = cl.order()[k];
  }
  ASSERT_EQ(cl.active_count(), n - 2);
  const double s2 = support * support;
  // One period up along x and y: the translation of an image (with the increments).
  Vec3d up[2] = {{hi.x - lo.x, 0, 0}, {0, hi.y - lo.y, 0}};
  if (s.inc_axis >= 0) up[s.inc_axis] = up[s.inc_axis] - s.inc * support;
  const bool per[2] = {s.px, s.py && s.dim == 3};
  const int kmax = 2;  // |x_i - x_j| < L and L >= 2h: no image 2 periods away is within 2h
  size_t pairs = 0, repeated = 0;
  for (size_t a = 0; a < cl.active_count(); ++a) {
    std::vector<uint32_t> found;
    cl.for_each_neighbour(sorted[a], sorted.data(), s2, [&](uint32_t j, const Vec3d& dr, double r2) {
      found.push_back(orig[j]);
      EXPECT_NEAR(norm2(dr), r2, 1e-15);
    });
    std::vector<uint32_t> brute;
    for (size_t j = 0; j < n; ++j) {
      if (flagged[j]) continue;
      for (int kx = per[0] ? -kmax : 0; kx <= (per[0] ? kmax : 0); ++kx)
        for (int ky = per[1] ? -kmax : 0; ky <= (per[1] ? kmax : 0); ++ky) {
          const Vec3d d = sorted[a] - (pos[j] + up[0] * double(kx) + up[1] * double(ky));
          if (norm2(d) < s2) brute.push_back(uint32_t(j));
        }
    }
    std::sort(found.begin(), found.end());
    std::sort(brute.begin(), brute.end());
    ASSERT_EQ(found, brute) << "particle " << orig[a] << " at " << sorted[a].x << "," << sorted[a].y << ","
                            << sorted[a].z;
    pairs += brute.size();
    repeated += brute.size() - size_t(std::unique(brute.begin(), brute.end()) - brute.begin());
  }
  // A period under 2 supports has particles meet through two images of the other.
  if (s.len_x > 0 && s.len_x < 2) EXPECT_GT(repeated, n);
  EXPECT_GT(pairs, 10 * n);  // the test exercises real neighbourhoods
}

INSTANTIATE_TEST_SUITE_P(Cases, NeighbourSearch,
                         ::testing::Values(GridCase{2, false, false}, GridCase{2, true, false}, GridCase{3, false, false},
                                           GridCase{3, true, false}, GridCase{3, true, true}, GridCase{3, false, true},
                                           GridCase{2, true, false, 1.0}, GridCase{2, true, false, 1.5},
                                           GridCase{2, true, false, 2.0}, GridCase{3, true, true, 1.2},
                                           GridCase{2, true, false, 0, 0, {0, 0, 0.37}},
                                           GridCase{2, true, false, 1.3, 0, {0, 0, -1.3}},
                                           GridCase{3, true, true, 0, 0, {0, 0.61, 0.23}},
                                           GridCase{3, true, false, 1.5, 0, {0, 0.5, 0.3}},
                                           GridCase{3, false, true, 0, 1, {0.7, 0, -0.35}},
                                           GridCase{3, true, true, 0, 1, {0.45, 0, 0.2}}));

}  // namespace
}  // namespace sph

// The slab decomposition of several MPI ranks (solver/mpi/slab_decomposition.h; no MPI needed):
// the cuts balance the particle counts against a brute-force count of each slab.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "solver/mpi/slab_decomposition.h"

namespace sph::mpi {
namespace {

// Counts per slab by brute force for coordinates xs and the cuts.
std::vector<size_t> slab_counts(const std::vector<double>& xs, const std::vector<double>& cuts) {
  std::vector<size_t> n(cuts.size() + 1, 0);
  for (double x : xs) {
    size_t r = 0;
    while (r < cuts.size() && x >= cuts[r]) ++r;
    ++n[r];
  }
  return n;
}

void expect_balanced(const std::vector<double>& xs, double bin, int ranks) {
  const auto [lo, hi] = std::minmax_element(xs.begin(), xs.end());
  SlabHistogram h(*lo, *hi, bin);
  for (double x : xs) h.add(x);
  ASSERT_EQ(h.total(), xs.size());
  const std::vector<double> cuts = slab_cuts(h, ranks);
  ASSERT_EQ(cuts.size(), size_t(ranks - 1));
  EXPECT_TRUE(std::is_sorted(cuts.begin(), cuts.end()));
  const uint64_t largest_bin = *std::max_element(h.counts.begin(), h.counts.end());
  const std::vector<size_t> n = slab_counts(xs, cuts);
  const double share = double(xs.size()) / ranks;
  for (int r = 0; r < ranks; ++r) {
    // Each cut lies within half a bin's content of its quantile: a slab within one bin's.
    EXPECT_LE(std::fabs(double(n[size_t(r)]) - share), double(largest_bin)) << "slab " << r << " of " << ranks;
    for (double x : xs) EXPECT_EQ(slab_of(cuts, x) == r, (r == 0 || x >= cuts[size_t(r - 1)]) &&
                                                            (r == ranks - 1 || x < cuts[size_t(r)]));
  }
}

TEST(SlabDecomposition, UniformLatticeSplitsEvenly) {
  // 100 lattice columns of 7 particles: 4 slabs of 25 columns exactly.
  std::vector<double> xs;
  for (int i = 0; i < 100; ++i)
    for (int k = 0; k < 7; ++k) xs.push_back((i + 0.5) * 0.01);
  expect_balanced(xs, 0.0025, 4);
  SlabHistogram h(0.005, 0.995, 0.0025);
  for (double x : xs) h.add(x);
  const std::vector<size_t> n = slab_counts(xs, slab_cuts(h, 4));
  for (size_t c : n) EXPECT_EQ(c, 175u);
}

TEST(SlabDecomposition, SkewedDistributionBalancesCounts) {
  // A dam-break-like load: most particles in the first fifth, a thin layer beyond.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> column(0, 0.2), bed(0.2, 1.0);
  std::vector<double> xs;
  for (int i = 0; i < 20000; ++i) xs.push_back(column(rng));
  for (int i = 0; i < 2000; ++i) xs.push_back(bed(rng));
  for (int ranks : {2, 3, 4, 8}) expect_balanced(xs, 0.001, ranks);
}

TEST(SlabDecomposition, OneRankHasNoCut) {
  SlabHistogram h(0, 1, 0.1);
  h.add(0.5);
  EXPECT_TRUE(slab_cuts(h, 1).empty());
  EXPECT_EQ(slab_of({}, 123.0), 0);
}

TEST(SlabDecomposition, AxisIsTheLongestNonPeriodic) {
  const Vec3d lo{0, 0, 0}, hi{2, 3, 1};
  EXPECT_EQ(slab_axis(lo, hi, 3, false, false), 1);
  EXPECT_EQ(slab_axis(lo, hi, 3, false, true), 0);
  EXPECT_EQ(slab_axis(lo, hi, 3, true, true), 2);
  EXPECT_EQ(slab_axis(lo, hi, 2, false, false), 0);  // y is not an axis in 2D
  EXPECT_EQ(slab_axis(lo, hi, 2, true, false), 2);
}

}  // namespace
}  // namespace sph::mpi

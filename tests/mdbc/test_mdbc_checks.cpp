// The numerical checks: empty / nearly empty kernels, switch-off, determinant and the scaled
// condition number.
#include <gtest/gtest.h>

#include <cstdio>

#include "mdbc_test_util.h"

namespace sph {
namespace {

using mdbc_test::FluidPoint;

constexpr double kDp = 0.01, kRho0 = 1000, kH = 1.3 * kDp;

MdbcNewParams<double> still_params() {
  MdbcNewParams<double> p;
  p.rho0 = kRho0; p.c0 = 30; p.dp = kDp; p.gravity = Vec3d();
  return p;
}

TEST(MdbcChecks, NoNeighbours) {
  const MdbcGhostSums<2> s;  // nothing within 2h of the ghost
  const Vec3d n(0, 0, 0.5 * kDp);
  const auto orig = mdbc_original<2>(s, n, kRho0, kDp);
  EXPECT_EQ(orig.branch, MdbcBranch::Rho0NoNeighbours);
  EXPECT_EQ(orig.rho, kRho0);
  const auto nw = mdbc_new<2>(s, n, Vec3d(0.2, 0, 0), Vec3d(), still_params());
  EXPECT_EQ(nw.branch, MdbcBranch::Off);
  EXPECT_TRUE(nw.off());
  EXPECT_EQ(nw.rho, kRho0);
}

// A neighbour beyond the support adds nothing: still switched off.
TEST(MdbcChecks, NeighbourOutsideSupportIgnored) {
  std::vector<FluidPoint> one{{Vec3d(0, 0, 2.0 * kH + 1e-9), 1005, kRho0 * kDp * kDp, {}}};
  const MdbcGhostSums<2> s = mdbc_test::gather<2>(one, Vec3d(), KernelType::Wendland, kH);
  EXPECT_EQ(s.count, 0);
  EXPECT_EQ(mdbc_new<2>(s, Vec3d(0, 0, kDp / 2), Vec3d(), Vec3d(), still_params()).branch, MdbcBranch::Off);
}

// sub = sum V |F| r^2 >= 0 and is 0 only without a neighbour at 0 < r < 2h; a lone fluid
// particle sitting exactly on the ghost node gives S > 0 but sub = 0: off.
TEST(MdbcChecks, ZeroSubmersionSwitchesOff) {
  std::vector<FluidPoint> one{{Vec3d(0.1, 0, 0.2), 1005, kRho0 * kDp * kDp, {}}};
  const MdbcGhostSums<2> s = mdbc_test::gather<2>(one, Vec3d(0.1, 0, 0.2), KernelType::Wendland, kH);
  EXPECT_GT(s.kernel_sum(), 0.0);
  EXPECT_EQ(s.sub, 0.0);
  const auto nw = mdbc_new<2>(s, Vec3d(0, 0, kDp / 2), Vec3d(), Vec3d(), still_params());
  EXPECT_EQ(nw.branch, MdbcBranch::Off);
  EXPECT_EQ(nw.rho, kRho0);
}

// One fluid particle at r = 1.9 h: S = V W(1.9h) << 0.1, A has rank 1.
TEST(MdbcChecks, NearlyEmptyKernel) {
  for (double rho_j : {1012.0, 990.0}) {
    std::vector<FluidPoint> one{{Vec3d(0.3 * kH, 0, 1.9 * kH * std::sqrt(1 - 0.09 / 3.61)), rho_j,
                                 kRho0 * kDp * kDp, {}}};
    const MdbcGhostSums<2> s = mdbc_test::gather<2>(one, Vec3d(), KernelType::Wendland, kH);
    ASSERT_EQ(s.count, 1);
    ASSERT_LT(s.kernel_sum(), 0.1);
    EXPECT_GT(s.sub, 0.0);
    const auto nw = mdbc_new<2>(s, Vec3d(0, 0, kDp / 2), Vec3d(), Vec3d(), still_params());
    EXPECT_EQ(nw.branch, MdbcBranch::ShepardLowKernelSum);
    EXPECT_NEAR(nw.rho_ghost, std::max(kRho0, rho_j), 1e-9);  // Shepard of one particle = rho_j
    EXPECT_NEAR(nw.rho, std::max(kRho0, rho_j), 1e-9);        // g = 0: P_b = P_g
    const auto orig = mdbc_original<2>(s, Vec3d(0, 0, kDp / 2), kRho0, kDp);
    EXPECT_EQ(orig.branch, MdbcBranch::ShepardDet);
    EXPECT_NEAR(orig.rho, rho_j, 1e-9);
    std::printf("[nearly empty] S = %.4g, rho_j %.0f -> new %.3f, original %.3f\n", s.kernel_sum(), rho_j,
                nw.rho, orig.rho);
  }
}

// Fluid on one thin line: A is singular, the determinant check catches it (both modes).
TEST(MdbcChecks, ThinLineSingular) {
  std::vector<FluidPoint> line = mdbc_test::lattice(2, kDp, {0, 0, 0}, {}, 8,
                                                    [](const Vec3d& x) { return std::fabs(x.z - 0.0) < 1e-12; });
  for (auto& p : line) { p.rho = 1003; p.mass = kRho0 * kDp * kDp; }
  const MdbcGhostSums<2> s = mdbc_test::gather<2>(line, Vec3d(0.001, 0, 0.5 * kDp), KernelType::Wendland, kH);
  ASSERT_GE(s.kernel_sum(), 0.1);
  const auto nw = mdbc_new<2>(s, Vec3d(0, 0, kDp / 2), Vec3d(), Vec3d(), still_params());
  EXPECT_EQ(nw.branch, MdbcBranch::ShepardDet);
  EXPECT_NEAR(nw.rho_ghost, 1003.0, 1e-9);
}

// The ghost node 0.9 dp (2D; 0.8 dp in 3D) below a two-layer film (fluid on one side only, at a distance):
// S > 0.1 and |det A| > 1e-3, so the determinant test alone keeps the first-order branch,
// but the scaled condition number is > 50 and the new mDBC falls back to Shepard.
template <int D>
void check_condition_fires(double h, double gap) {
  std::vector<FluidPoint> film = mdbc_test::lattice(D, kDp, {0, 0, gap}, {}, 10, [](const Vec3d& x) {
    return x.z > 0 && x.z < 2.0 * kDp;
  });
  for (auto& p : film) { p.rho = 1002; p.mass = kRho0 * std::pow(kDp, D); }
  const MdbcGhostSums<D> s = mdbc_test::gather<D>(film, Vec3d(), KernelType::Wendland, h);
  const MdbcGhostSolve<D, double> g = mdbc_solve_ghost(s, kDp, true);
  std::printf("[condition %dD h=%.2fdp gap=%.2fdp] S = %.3f det = %.4g cond = %.1f\n", D, h / kDp, gap, s.kernel_sum(), g.det, g.condition);
  EXPECT_GE(s.kernel_sum(), kMdbcMinKernelSum);
  EXPECT_GE(std::fabs(g.det), kMdbcMinDet);
  EXPECT_GT(g.condition, kMdbcMaxCondition);
  const auto nw = mdbc_new<D>(s, Vec3d(0, 0, kDp / 2), Vec3d(), Vec3d(), still_params());
  EXPECT_EQ(nw.branch, MdbcBranch::ShepardCondition);
  EXPECT_NEAR(nw.rho_ghost, 1002.0, 1e-9);
  EXPECT_EQ(mdbc_original<D>(s, Vec3d(0, 0, kDp / 2), kRho0, kDp).branch, MdbcBranch::FirstOrder);
}

TEST(MdbcChecks, ConditionNumberFires2D) { check_condition_fires<2>(1.3 * kDp, 0.9); }
TEST(MdbcChecks, ConditionNumberFires3D) { check_condition_fires<3>(1.3 * kDp, 0.8); }

// The determinant and the scaled condition number are dimensionless: the same neighbourhood
// drawn with dp = 0.01 m and dp = 10 m (masses rho0 dp^d) gives the same numbers; a flat-wall
// ghost (layer 1) and a full kernel stay far below 50.
template <int D>
void check_unit_invariance(double ghost_z, double expect_below) {
  double det[2], cond[2], literal[2];
  const double dps[2] = {0.01, 10.0};
  for (int u = 0; u < 2; ++u) {
    const double dp = dps[u];
    std::vector<FluidPoint> fluid = mdbc_test::lattice(D, dp, {0, 0, 0.5}, {}, 8,
                                                       [](const Vec3d& x) { return x.z > 0; });
    for (auto& p : fluid) { p.rho = 1000; p.mass = kRho0 * std::pow(dp, D); }
    const MdbcGhostSums<D> s = mdbc_test::gather<D>(fluid, Vec3d(0, 0, ghost_z * dp), KernelType::Wendland, 1.3 * dp);
    const MdbcGhostSolve<D, double> g = mdbc_solve_ghost(s, dp, true);
    det[u] = g.det;
    cond[u] = g.condition;
    // The unscaled dp^2 ||A|| ||A^-1|| for the record (not what the header uses).
    SmallMatrix<D + 1, double> a;
    for (int i = 0; i <= D; ++i) for (int j = 0; j <= D; ++j) a.a[i][j] = s.A[i][j];
    literal[u] = dp * dp * inf_norm(a) * inverse_inf_norm(lu_factor(a));
  }
  std::printf("[units %dD ghost %.1fdp] det %.6f / %.6f, cond %.4f / %.4f (unscaled dp^2|A||A^-1|: %.3g / %.3g)\n",
              D, ghost_z, det[0], det[1], cond[0], cond[1], literal[0], literal[1]);
  EXPECT_NEAR(det[1], det[0], 1e-9 * std::fabs(det[0]));
  EXPECT_NEAR(cond[1], cond[0], 1e-9 * cond[0]);
  EXPECT_LT(cond[0], expect_below);
}

TEST(MdbcChecks, ScaledConditionUnitFree2D) {
  check_unit_invariance<2>(0.5, 10.0);
  check_unit_invariance<2>(3.5, 2.0);
}
TEST(MdbcChecks, ScaledConditionUnitFree3D) {
  check_unit_invariance<3>(0.5, 10.0);
  check_unit_invariance<3>(3.5, 2.0);
}

TEST(MdbcChecks, KeepMinForOriginal) {
  EXPECT_EQ(mdbc_original_keep_min(998.0, 1000.0), 1000.0);
  EXPECT_EQ(mdbc_original_keep_min(1003.5, 1000.0), 1003.5);
}

}  // namespace
}  // namespace sph

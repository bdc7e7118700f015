// Pressure cloning under still (or uniformly accelerated) water: the boundary particles of a
// 3-layer wall get the hydrostatic pressure of their own depth.
#include <gtest/gtest.h>

#include <cstdio>

#include "common/eos.h"
#include "mdbc_test_util.h"

namespace sph {
namespace {

using mdbc_test::FluidPoint;

constexpr double kDp = 0.01, kRho0 = 1000, kG = 9.81, kDepth = 1.0;

struct CloneCase {
  const char* name;
  Vec3d nhat;        // wall normal into the fluid
  Vec3d iface;       // a point of the interface (boundary particles lie behind it)
  Vec3d offset;      // fluid lattice offset in dp
  Vec3d accel;       // the tank's (wall's) acceleration a_b
};

// Fluid at rest in the tank frame: grad P = rho0 (g - a), P = 0 at z = kDepth above x = 0;
// P = rho0 (g - a) . (x - x_s) with x_s = (0, 0, kDepth).
double hydrostatic(const Vec3d& g_minus_a, const Vec3d& x) {
  return kRho0 * dot(g_minus_a, Vec3d(x - Vec3d(0, 0, kDepth)));
}

void check_clone(const CloneCase& cc, double coefsound) {
  const double h = 1.3 * kDp;
  const Vec3d gravity(0, 0, -kG);
  const Vec3d g_minus_a = gravity - cc.accel;
  EosCoeffs<double> eos;
  const double c0 = coefsound * std::sqrt(kG * kDepth);  // 10: the smallest c0 docs/DESIGN.md section 2.4 allows
  eos.rho0 = kRho0; eos.gamma = 7; eos.B = c0 * c0 * kRho0 / 7; eos.inv_rho0 = 1 / kRho0;
  std::vector<FluidPoint> fluid = mdbc_test::lattice(2, kDp, cc.offset, cc.iface, 10, [&](const Vec3d& x) {
    return dot(Vec3d(x - cc.iface), cc.nhat) > 1e-9;
  });
  for (FluidPoint& p : fluid) {
    p.rho = tait_density(eos, hydrostatic(g_minus_a, p.x));  // rho from Tait, as gencase starts it
    p.mass = kRho0 * kDp * kDp;
  }
  MdbcNewParams<double> prm;
  prm.rho0 = kRho0; prm.c0 = c0; prm.dp = kDp; prm.gravity = gravity; prm.no_slip = true;
  for (double layer : {0.5, 1.5, 2.5}) {
    const Vec3d n_b = (layer * kDp) * cc.nhat;
    const Vec3d x_b = cc.iface - n_b;
    const MdbcGhostSums<2> s = mdbc_test::gather<2>(fluid, Vec3d(x_b + 2.0 * n_b), KernelType::Wendland, h);
    const auto r = mdbc_new<2>(s, n_b, Vec3d(0.3, 0, 0), cc.accel, prm);
    const double p_ref = hydrostatic(g_minus_a, x_b);
    const double p_tait = tait_pressure(eos, r.rho);      // what the momentum equation uses
    const double p_lin = c0 * c0 * (r.rho - kRho0);       // the clone's linear-EOS P_b
    const double err_tait = (p_tait - p_ref) / p_ref, err_lin = (p_lin - p_ref) / p_ref;
    std::printf("[clone %s c0=%.0f sqrt(gH)] layer %.1f (%s): P_ref %.2f Pa, Tait(rho_b) %.2f (%+.3f%%), linear P_b %.2f (%+.3f%%)\n",
                cc.name, coefsound, layer, mdbc_branch_name(r.branch), p_ref, p_tait, 100 * err_tait, p_lin, 100 * err_lin);
    EXPECT_EQ(r.branch, MdbcBranch::FirstOrder);
    EXPECT_LT(std::fabs(err_tait), 0.01);
  }
}

const double s2 = std::sqrt(0.5);

TEST(MdbcCloning, StillWaterFloor) {
  for (double cs : {10.0, 20.0}) check_clone({"floor", {0, 0, 1}, {0, 0, 0}, {0, 0, 0.5}, {0, 0, 0}}, cs);
}
// The mDBC talk's bump (docs/DESIGN.md section 9.1): its left face rises at 45 degrees (0.85, 0) -> (1.1, 0.25).
TEST(MdbcCloning, StillWaterBumpSlope) {
  for (double cs : {10.0, 20.0}) check_clone({"bump-slope", {-s2, 0, s2}, {0, 0, 0}, {0.5, 0, 0.5}, {0, 0, 0}}, cs);
}
TEST(MdbcCloning, FloorAcceleratingUp) {
  for (double cs : {10.0, 20.0}) check_clone({"floor-accel-up", {0, 0, 1}, {0, 0, 0}, {0, 0, 0.5}, {0, 0, 3.0}}, cs);
}
// A side wall of a tank accelerating sideways: the fluid presses on the wall it moves away from.
TEST(MdbcCloning, SideWallAcceleratingSideways) {
  for (double cs : {10.0, 20.0}) check_clone({"sidewall-accel-x", {1, 0, 0}, {0, 0, 0.3}, {0.5, 0, 0}, {2.0, 0, 0}}, cs);
}

// The sign of the clone term on its own: with a uniform fluid (P_g = 0) under gravity the
// floor particle at depth 2|n_b| below its ghost gets exactly rho0 |g| 2|n_b|.
TEST(MdbcCloning, CloneTermSign) {
  std::vector<FluidPoint> fluid = mdbc_test::lattice(2, kDp, {0, 0, 0.5}, {}, 8,
                                                     [](const Vec3d& x) { return x.z > 0; });
  for (auto& p : fluid) { p.rho = kRho0; p.mass = kRho0 * kDp * kDp; }
  MdbcNewParams<double> prm;
  prm.rho0 = kRho0; prm.c0 = 40; prm.dp = kDp; prm.gravity = Vec3d(0, 0, -kG);
  const Vec3d n_b(0, 0, 1.5 * kDp);
  const MdbcGhostSums<2> s = mdbc_test::gather<2>(fluid, Vec3d(2.0 * n_b - n_b), KernelType::Wendland, 1.3 * kDp);
  const auto r = mdbc_new<2>(s, n_b, Vec3d(), Vec3d(), prm);
  EXPECT_NEAR(40.0 * 40.0 * (r.rho - kRho0), kRho0 * kG * 3.0 * kDp, 1e-7);
}

}  // namespace
}  // namespace sph

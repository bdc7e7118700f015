// Particle shifting (solver/physics/shifting.h): the sums on a lattice against the lattice
// sums of the kernel, the pair term and the CPU pass against a double-precision brute force,
// the direction of the shift, the free-surface check and the boundary modes; the density
// correction (ShiftCorrection = 1) on a linear field and against the kernel sums' change.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "solver/cpu/cpu_backend.h"
#include "solver/cpu/cpu_shifting.h"
#include "solver/physics/shifting.h"
#include "tank_builder.h"

namespace sph::test {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRho0 = 1000;

// F(r) of the kernels (gradW = F r_ij), written out in double apart from common/kernels.h.
double kernel_f_double(KernelType k, double h, double r) {
  const double q = r / h;
  if (q >= 2) return 0;
  if (k == KernelType::Wendland) {
    const double aD = 7.0 / (4.0 * kPi * h * h);
    return -5.0 * aD * std::pow(1.0 - 0.5 * q, 3) / (h * h);
  }
  const double aD = 10.0 / (7.0 * kPi * h * h);
  if (q <= 1) return aD * (-3.0 + 2.25 * q) / (h * h);
  return -0.75 * aD * (2.0 - q) * (2.0 - q) / (h * h * q);
}

PhysicsParams params_2d(double dp, double hdp, KernelType k, ShiftMode mode, double tfs) {
  PhysicsParams p;
  p.dim = 2;
  p.kernel = k;
  p.h = float(hdp * dp);
  p.dp = float(dp);
  p.kc = make_kernel_coeffs<float>(k, 2, hdp * dp);
  p.rho0 = float(kRho0);
  p.mass_fluid = p.mass_bound = float(kRho0 * dp * dp);
  p.shifting.mode = mode;
  p.shifting.coef = 2;
  p.shifting.tfs = float(tfs);
  p.shifting.max_dist = float(0.1 * dp);
  return p;
}

// A 2D particle set in x-z.
struct Cloud {
  std::vector<Vec3d> x;
  std::vector<ParticleType> type;
  std::vector<float> rho, mass;
  void add(const Vec3d& at, ParticleType t, float m, float r = float(kRho0)) {
    x.push_back(at);
    type.push_back(t);
    mass.push_back(m);
    rho.push_back(r);
  }
};

// Rows iz0..iz1 and columns -n..n of a square lattice of spacing dp around the origin.
Cloud lattice(double dp, int n, int iz0, int iz1, ParticleType t = ParticleType::Fluid) {
  Cloud c;
  for (int iz = iz0; iz <= iz1; ++iz)
    for (int ix = -n; ix <= n; ++ix) c.add({ix * dp, 0, iz * dp}, t, float(kRho0 * dp * dp));
  return c;
}

size_t index_at(const Cloud& c, const Vec3d& at) {
  for (size_t k = 0; k < c.x.size(); ++k)
    if (norm(c.x[k] - at) < 1e-12) return k;
  ADD_FAILURE() << "no particle at the given point";
  return 0;
}

// The header's sums for particle i, every other particle within 2h, in float as a backend; with
// side > 0 through the minimum image on a doubly periodic (x, z) square of that side.
template <KernelType K>
ShiftAccum header_sums(const PhysicsParams& p, const Cloud& c, size_t i, double side = 0) {
  ShiftAccum a;
  for (size_t j = 0; j < c.x.size(); ++j) {
    if (j == i) continue;
    Vec3d dr = c.x[i] - c.x[j];
    if (side > 0) {
      dr.x -= side * std::round(dr.x / side);
      dr.z -= side * std::round(dr.z / side);
    }
    const double r2 = norm2(dr);
    if (r2 >= 4.0 * double(p.h) * double(p.h)) continue;
    ShiftNeighbour nj;
    nj.mass = c.mass[j];
    nj.rho = c.rho[j];
    nj.type = c.type[j];
    shift_pair<KernelOnlyVariant<K>>(p, c.rho[i], nj, Vec3f(dr), float(r2), a);
  }
  return a;
}

ShiftAccum sums(const PhysicsParams& p, const Cloud& c, size_t i) {
  return p.kernel == KernelType::Wendland ? header_sums<KernelType::Wendland>(p, c, i)
                                          : header_sums<KernelType::CubicSpline>(p, c, i);
}

// Shepard error E(D) = sum_j D^2 W(|x_j|) - 1 of a square lattice of spacing D (double).
double lattice_shepard_error(KernelType k, double h, double spacing) {
  const KernelCoeffs<double> kc = make_kernel_coeffs<double>(k, 2, h);
  const int n = int(2 * h / spacing) + 2;
  double s = 0;
  for (int a = -n; a <= n; ++a)
    for (int b = -n; b <= n; ++b) {
      const double r = spacing * std::hypot(double(a), double(b));
      s += spacing * spacing * (k == KernelType::Wendland ? wendland_w(kc, r) : cubic_w(kc, r));
    }
  return s - 1;
}

// (a) Inside an unperturbed lattice grad C = 0 by symmetry, and div r is the lattice sum of
// -V F r^2 = -d S/ds, S(s) the Shepard sum of the lattice scaled by s with V kept: from
// E(D) above, div r = 2 (1 + E(dp)) - dp E'(dp) (2 in the continuum). The tolerance is float
// rounding of ~30 terms of size ~1.
TEST(Shifting, UnperturbedLatticeHasNoGradientAndDivergenceFromTheKernelsLatticeSums) {
  const double dp = 0.01;
  for (KernelType k : {KernelType::Wendland, KernelType::CubicSpline})
    for (double hdp : {1.3, 1.7, 2.0}) {
      const PhysicsParams p = params_2d(dp, hdp, k, ShiftMode::Full, 0);
      const Cloud c = lattice(dp, 10, -10, 10);
      const ShiftAccum a = sums(p, c, index_at(c, {0, 0, 0}));
      const double h = hdp * dp, e = lattice_shepard_error(k, h, dp);
      const double de = (lattice_shepard_error(k, h, dp * (1 + 1e-4)) - lattice_shepard_error(k, h, dp * (1 - 1e-4))) /
                        (2e-4 * dp);
      const double expected = 2 * (1 + e) - dp * de;
      std::printf("%s h = %.1f dp: Shepard error %.3g, div r %.6f (from the lattice sums %.6f), |grad C| dp %.2g\n",
                  k == KernelType::Wendland ? "Wendland" : "cubic", hdp, e, a.div_r, expected,
                  double(norm(a.grad_c)) * dp);
      EXPECT_NEAR(a.div_r, expected, 2e-5);
      EXPECT_LT(double(norm(a.grad_c)) * dp, 1e-5);
      EXPECT_FALSE(a.blocked);
      // The check is sharp: at h = 1.3 dp the lattice's div r is 2.6 % below 2 (Wendland).
      if (k == KernelType::Wendland && hdp == 1.3) EXPECT_LT(a.div_r, 1.96f);
    }
}

// (b) shift_pair's float sums against a double brute force on a random perturbed set with
// fluid, fixed and moving boundary particles, unequal densities and a switched-off (mass 0)
// boundary particle; and shift_displacement against the same formula in double.
TEST(Shifting, PairSumsMatchDoubleBruteForceOnARandomSet) {
  const double dp = 0.01, hdp = 1.3, h = hdp * dp;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.3 * dp, 0.3 * dp), dens(980, 1020);
  Cloud c;
  for (int iz = -3; iz <= 12; ++iz)
    for (int ix = -8; ix <= 8; ++ix) {
      const ParticleType t = iz < -1 ? ParticleType::Fixed : iz < 0 ? ParticleType::Moving : ParticleType::Fluid;
      const Vec3d at{ix * dp + (t == ParticleType::Fluid ? jitter(rng) : 0), 0,
                     iz * dp + (t == ParticleType::Fluid ? jitter(rng) : 0)};
      c.add(at, t, float(kRho0 * dp * dp), float(dens(rng)));
    }
  c.mass[index_at(c, {0, 0, -dp})] = 0;  // a switched-off mDBC particle: takes no part
  for (KernelType k : {KernelType::Wendland, KernelType::CubicSpline}) {
    PhysicsParams p = params_2d(dp, hdp, k, ShiftMode::Full, 1.5);
    p.shifting.correct_density = true;
    PhysicsParams plain = p;
    plain.shifting.correct_density = false;
    double worst_grad = 0, worst_div = 0, worst_shift = 0, worst_grad_rho = 0, worst_drho = 0;
    int checked = 0, surface = 0, capped = 0;
    for (double dt : {1e-3, 1e-2})  // the longer step reaches the 0.1 dp cap
    for (size_t i = 0; i < c.x.size(); ++i) {
      if (c.type[i] != ParticleType::Fluid || std::fabs(c.x[i].x) > 4 * dp) continue;
      Vec3d g{}, g_rho{};
      double div = 0, abs_terms = 0, abs_rho_terms = 0;
      for (size_t j = 0; j < c.x.size(); ++j) {
        const Vec3d dr = c.x[i] - c.x[j];
        const double r = norm(dr);
        if (j == i || r >= 2 * h || c.mass[j] == 0) continue;
        const double vol = double(c.mass[j]) / double(c.rho[j]), f = kernel_f_double(k, h, r);
        const double drho = double(c.rho[j]) - double(c.rho[i]);
        g += dr * (vol * f);
        g_rho += dr * (vol * f * drho);
        div -= vol * f * r * r;
        abs_terms += vol * std::fabs(f) * r;
        abs_rho_terms += vol * std::fabs(f * drho) * r;
      }
      const ShiftAccum a = sums(p, c, i);
      worst_grad = std::max(worst_grad, norm(Vec3d(a.grad_c) - g) / abs_terms);
      worst_div = std::max(worst_div, std::fabs(double(a.div_r) - div) / (abs_terms * dp));
      worst_grad_rho = std::max(worst_grad_rho, norm(Vec3d(a.grad_rho) - g_rho) / abs_rho_terms);
      const ShiftAccum a_plain = sums(plain, c, i);  // ShiftCorrection = 0: no gradient, no change
      EXPECT_EQ(a_plain.grad_rho, Vec3f{});
      EXPECT_EQ(a_plain.grad_c, a.grad_c);
      ++checked;
      // The displacement in double: D = 2 h |u| dt, ramp above ShiftTFS, cap 0.1 dp.
      const Vec3f vel{0.8f, 0.f, -0.3f};
      if (std::fabs(div - 1.5) < 1e-4) continue;  // rounding could cross the threshold
      Vec3d ref{};
      if (div >= 1.5) {
        ref = g * (-2 * h * norm(Vec3d(vel)) * dt * (div - 1.5) / (2 - 1.5));
        if (norm(ref) > 0.1 * dp) {
          ref *= 0.1 * dp / norm(ref);
          ++capped;
        }
      } else {
        ++surface;
      }
      const Vec3d shift = shift_displacement(p, a, vel, dt);
      worst_shift = std::max(worst_shift, norm(shift - ref) / dp);
      // d rho = dr_s . (grad rho + 2 rho_i grad C), on the double shift and sums.
      const double rho_i = c.rho[i];
      const double drho_ref = dot(ref, g_rho + g * (2 * rho_i));
      const double drho_scale = norm(ref) * (abs_rho_terms + 2 * rho_i * abs_terms);
      if (norm(ref) > 0)
        worst_drho = std::max(worst_drho,
                              std::fabs(double(shift_density_change(p, a, c.rho[i], shift)) - drho_ref) / drho_scale);
      EXPECT_EQ(shift_density_change(plain, a, c.rho[i], shift), 0.f);
    }
    std::printf("%s: %d fluid particles (%d at the free surface, %d capped): worst |grad C - ref| %.2g of sum |terms|, "
                "|div r - ref| %.2g, |shift - ref| %.2g dp, |grad rho - ref| %.2g of sum |terms|, |d rho - ref| %.2g\n",
                k == KernelType::Wendland ? "Wendland" : "cubic", checked, surface, capped, worst_grad, worst_div,
                worst_shift, worst_grad_rho, worst_drho);
    EXPECT_GT(checked, 200);
    EXPECT_GT(surface, 10);  // the top rows
    EXPECT_GT(capped, 0);
    EXPECT_LT(worst_grad, 1e-5);
    EXPECT_LT(worst_div, 1e-5);
    EXPECT_LT(worst_shift, 2e-6);
    EXPECT_LT(worst_grad_rho, 1e-5);
    EXPECT_LT(worst_drho, 1e-5);
  }
}

// (c) A particle moved off its lattice site is shifted back toward it, in proportion.
TEST(Shifting, DisplacedParticleIsShiftedBackTowardItsSite) {
  const double dp = 0.01;
  const PhysicsParams p = params_2d(dp, 1.3, KernelType::Wendland, ShiftMode::Full, 1.5);
  const Vec3f vel{1.f, 0.f, 0.f};
  const double dt = 1e-3;  // D = 2 h |u| dt = 2.6e-5 m^2: well below the cap
  for (const Vec3d off : {Vec3d{0.15 * dp, 0, 0}, Vec3d{-0.1 * dp, 0, 0.2 * dp}, Vec3d{0, 0, -0.05 * dp}}) {
    Cloud c = lattice(dp, 10, -10, 10);
    const size_t i = index_at(c, {0, 0, 0});
    c.x[i] = off;
    const Vec3d s = shift_displacement(p, sums(p, c, i), vel, dt);
    const double cosine = dot(s, -off) / (norm(s) * norm(off));
    std::printf("offset (%.2f, %.2f) dp: shift (%.4f, %.4f) dp, cosine to the way back %.5f\n", off.x / dp, off.z / dp,
                s.x / dp, s.z / dp, cosine);
    EXPECT_GT(cosine, 0.999);
    EXPECT_GT(norm(s), 0.05 * norm(off));  // a real restoring shift...
    EXPECT_LT(norm(s), norm(off));         // ... that does not overshoot the site
    c.x[i] = -off;  // mirrored offset, mirrored shift
    const Vec3d m = shift_displacement(p, sums(p, c, i), vel, dt);
    EXPECT_LT(norm(m + s), 1e-6 * norm(s));
  }
}

// (d) At a free surface (half a kernel of neighbours) div r is 1.25 in 2D, below ShiftTFS
// = 1.5, and the particle is not shifted; without the check it would be pushed out of the
// fluid (grad C points into the fluid). Three rows down the kernel is full again.
TEST(Shifting, FreeSurfaceParticleIsNotShifted) {
  const double dp = 0.01;
  const Cloud c = lattice(dp, 10, -12, 0);  // fluid z <= 0, nothing above
  const Vec3f vel{0.5f, 0.f, 0.f};
  const size_t top = index_at(c, {0, 0, 0}), deep = index_at(c, {0, 0, -3 * dp});
  const PhysicsParams checked = params_2d(dp, 1.3, KernelType::Wendland, ShiftMode::Full, 1.5);
  const PhysicsParams unchecked = params_2d(dp, 1.3, KernelType::Wendland, ShiftMode::Full, 0);
  const ShiftAccum a = sums(checked, c, top);
  const Vec3d without = shift_displacement(unchecked, a, vel, 1e-3);
  std::printf("surface: div r %.4f (3 rows down %.4f), shift without the check (%.3f, %.3f) dp\n", a.div_r,
              sums(checked, c, deep).div_r, without.x / dp, without.z / dp);
  EXPECT_GT(a.div_r, 1.0f);  // half a kernel, plus the surface row's own terms
  EXPECT_LT(a.div_r, checked.shifting.tfs);
  EXPECT_EQ(shift_displacement(checked, a, vel, 1e-3), Vec3d{});
  EXPECT_GT(without.z, 0.01 * dp);  // outward, out of the fluid
  EXPECT_GT(sums(checked, c, deep).div_r, 1.9f);
}

// (e) Modes 1 and 2: a fluid particle with a boundary neighbour of the excluded kind is not
// shifted (DualSPHysics); mode 3 sums the wall and shifts it; far from the wall every mode
// gives the same shift. A switched-off (mass 0) wall excludes nothing.
TEST(Shifting, BoundaryModesExcludeBoundaryNeighbours) {
  const double dp = 0.01;
  const Vec3f vel{0.5f, 0.f, 0.f};
  const double dt = 1e-3;
  auto shift_of = [&](ShiftMode mode, ParticleType wall, float wall_mass, const Vec3d& site) {
    Cloud c = lattice(dp, 10, 0, 14);  // fluid rows z = 0..14 dp
    for (int iz = -3; iz < 0; ++iz)
      for (int ix = -10; ix <= 10; ++ix) c.add({ix * dp, 0, iz * dp}, wall, wall_mass);
    const size_t i = index_at(c, site);
    c.x[i] += Vec3d{0.1 * dp, 0, 0.1 * dp};  // off its site, so that it has a shift
    const PhysicsParams p = params_2d(dp, 1.3, KernelType::Wendland, mode, 0);
    return shift_displacement(p, sums(p, c, i), vel, dt);
  };
  const float m = float(kRho0 * dp * dp);
  const Vec3d near_wall{0, 0, dp}, far{0, 0, 6 * dp};  // 1 dp and 6 dp (> 2h) above the wall
  const Vec3d full = shift_of(ShiftMode::Full, ParticleType::Fixed, m, near_wall);
  EXPECT_GT(norm(full), 0.01 * dp);
  EXPECT_LT(full.z, 0.0);  // back toward its site, the wall counted as fluid would be
  EXPECT_EQ(shift_of(ShiftMode::NoBound, ParticleType::Fixed, m, near_wall), Vec3d{});
  EXPECT_EQ(shift_of(ShiftMode::NoBound, ParticleType::Moving, m, near_wall), Vec3d{});
  EXPECT_EQ(shift_of(ShiftMode::NoFixed, ParticleType::Fixed, m, near_wall), Vec3d{});
  EXPECT_EQ(shift_of(ShiftMode::NoFixed, ParticleType::Moving, m, near_wall), full);  // moving walls count
  // A switched-off wall takes no part: mode 1 shifts, as if the wall were not there.
  const Vec3d off_wall = shift_of(ShiftMode::NoBound, ParticleType::Fixed, 0.f, near_wall);
  std::printf("near the wall: shift (%.4f, %.4f) dp with the wall, (%.4f, %.4f) dp without\n", full.x / dp, full.z / dp,
              off_wall.x / dp, off_wall.z / dp);
  EXPECT_LT(off_wall.z, full.z - 0.2 * std::fabs(full.z));  // fluid alone pushes it toward the wall
  EXPECT_EQ(off_wall, shift_of(ShiftMode::Full, ParticleType::Fixed, 0.f, near_wall));
  const Vec3d far_full = shift_of(ShiftMode::Full, ParticleType::Fixed, m, far);
  EXPECT_GT(norm(far_full), 0.01 * dp);
  EXPECT_EQ(shift_of(ShiftMode::NoBound, ParticleType::Fixed, m, far), far_full);
  EXPECT_EQ(shift_of(ShiftMode::NoFixed, ParticleType::Fixed, m, far), far_full);
}

// (f) ShiftCorrection = 1 on a linear density field rho = rho0 + G . x: at a lattice site
// grad rho is G times the lattice's div r / dim (the moment matrix -sum V F r r^T is
// isotropic on a square lattice), i.e. G to the kernel's consistency error (2.6 % for
// Wendland at h = 1.3 dp, from test (a)); off its site the Taylor part of the correction gives
// the field's value at the shifted position, G . dr_s, to the same order; the whole change
// adds 2 rho_i dr_s . grad C.
TEST(Shifting, DensityCorrectionFollowsALinearField) {
  const double dp = 0.01;
  const Vec3d grad{100.0, 0, -60.0};  // kg/m^4: 1 and 0.6 kg/m^3 per dp
  for (KernelType k : {KernelType::Wendland, KernelType::CubicSpline})
    for (double hdp : {1.3, 2.0}) {
      PhysicsParams p = params_2d(dp, hdp, k, ShiftMode::Full, 0);
      p.shifting.correct_density = true;
      auto field = [&](Cloud& c) {
        for (size_t j = 0; j < c.x.size(); ++j) c.rho[j] = float(kRho0 + dot(grad, c.x[j]));
      };
      Cloud c = lattice(dp, 10, -10, 10);
      field(c);
      const size_t i = index_at(c, {0, 0, 0});
      const ShiftAccum a = sums(p, c, i);
      const Vec3d expected = grad * (double(a.div_r) / 2);
      const double consistency = std::fabs(1 - double(a.div_r) / 2);
      std::printf("%s h = %.1f dp: grad rho (%.4f, %.4f) against G (div r / 2) (%.4f, %.4f), consistency error %.3g\n",
                  k == KernelType::Wendland ? "Wendland" : "cubic", hdp, a.grad_rho.x, a.grad_rho.z, expected.x,
                  expected.z, consistency);
      // V_j = m / rho_j varies with the field: a relative 2h |G| / rho0 = 3e-3 at most.
      EXPECT_LT(norm(Vec3d(a.grad_rho) - expected), 5e-3 * norm(grad));
      EXPECT_LT(norm(Vec3d(a.grad_rho) - grad), (consistency + 5e-3) * norm(grad));

      const Vec3f vel{1.f, 0.f, 0.f};
      for (const Vec3d off : {Vec3d{0.15 * dp, 0, 0}, Vec3d{-0.1 * dp, 0, 0.2 * dp}, Vec3d{0.05 * dp, 0, -0.1 * dp}}) {
        Cloud d = c;
        d.x[i] = off;
        field(d);
        const ShiftAccum b = sums(p, d, i);
        const Vec3d s = shift_displacement(p, b, vel, 1e-3);
        ASSERT_GT(norm(s), 0.01 * norm(off));
        const double taylor = dot(Vec3d(s), Vec3d(b.grad_rho)), exact = dot(grad, s);
        const double change = shift_density_change(p, b, d.rho[i], s);
        const double disorder = 2 * double(d.rho[i]) * dot(s, Vec3d(b.grad_c));
        std::printf("  offset (%.2f, %.2f) dp: Taylor %.4g against G . dr_s %.4g; + 2 rho dr_s . grad C %.4g\n",
                    off.x / dp, off.z / dp, taylor, exact, disorder);
        EXPECT_LT(std::fabs(taylor - exact), (consistency + 0.03) * norm(grad) * norm(s));
        EXPECT_NEAR(change, taylor + disorder, 1e-5 * (std::fabs(taylor) + std::fabs(disorder)));
        EXPECT_LT(disorder, 0.0);  // dr_s = -D grad C: the kernel sum falls as the particle goes back
      }
    }
}

// Sums of particle i with the minimum image on a doubly periodic square of side `side`.
ShiftAccum periodic_sums(const PhysicsParams& p, const Cloud& c, size_t i, double side) {
  return header_sums<KernelType::Wendland>(p, c, i, side);
}

// (g) Why the correction has the 2 rho_i dr_s . grad C term. The continuity equation is the
// time derivative of the kernel sum rho~_i = sum_j m W_ij, so each particle's density follows
// its kernel sum; shifting a disordered set lowers the kernel sums, and a density that does not
// follow climbs against them step after step (examples/05_cylinder/README.md). On a
// doubly periodic jittered lattice of uniform density: the total change of the kernel sums
// when every particle moves by its shift (double brute force) against the sum of the density
// changes; the Taylor part alone (Lind et al. 2012) is zero for a uniform field.
TEST(Shifting, DensityCorrectionRestoresTheKernelSumsChange) {
  const double dp = 0.01, hdp = 1.3, h = hdp * dp;
  const int n = 24;
  const double side = n * dp;
  PhysicsParams p = params_2d(dp, hdp, KernelType::Wendland, ShiftMode::Full, 0);
  p.shifting.correct_density = true;
  const KernelCoeffs<double> kc = make_kernel_coeffs<double>(KernelType::Wendland, 2, h);
  auto kernel_sums = [&](const std::vector<Vec3d>& x) {
    double total = 0;
    for (size_t i = 0; i < x.size(); ++i)
      for (size_t j = 0; j < x.size(); ++j) {
        Vec3d dr = x[i] - x[j];
        dr.x -= side * std::round(dr.x / side);
        dr.z -= side * std::round(dr.z / side);
        const double r = norm(dr);
        if (r < 2 * h) total += kRho0 * dp * dp * wendland_w(kc, r);
      }
    return total;
  };
  for (double amp : {0.1, 0.25}) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> jitter(-amp * dp, amp * dp);
    Cloud c;
    for (int iz = 0; iz < n; ++iz)
      for (int ix = 0; ix < n; ++ix)
        c.add({ix * dp + jitter(rng), 0, iz * dp + jitter(rng)}, ParticleType::Fluid, float(kRho0 * dp * dp));
    const double ks0 = kernel_sums(c.x);
    const Vec3f vel{0.5f, 0.f, 0.2f};
    double error[2];
    for (int k = 0; k < 2; ++k) {
      const double dt = k == 0 ? 2e-4 : 2e-5;  // shifts of ~1e-2 and ~1e-3 dp
      std::vector<Vec3d> moved(c.x.size());
      double sum_change = 0, sum_taylor = 0, largest = 0;
      for (size_t i = 0; i < c.x.size(); ++i) {
        const ShiftAccum a = periodic_sums(p, c, i, side);
        const Vec3d s = shift_displacement(p, a, vel, dt);
        moved[i] = c.x[i] + s;
        sum_change += shift_density_change(p, a, c.rho[i], s);
        sum_taylor += dot(Vec3d(a.grad_rho), s);
        largest = std::max(largest, norm(s));
      }
      const double ks_change = kernel_sums(moved) - ks0;
      error[k] = sum_change / ks_change - 1;
      std::printf("jitter %.2f dp, dt %.0e s: largest shift %.2g dp; kernel sums change %.5g, density changes %.5g "
                  "(%+.2f %%), Taylor part alone %.2g kg/m^3\n",
                  amp, dt, largest / dp, ks_change, sum_change, 100 * error[k], sum_taylor);
      EXPECT_LT(ks_change, 0.0);  // shifting orders the set: the kernel sums fall
      EXPECT_EQ(sum_taylor, 0.0);  // uniform density: rho_j - rho_i = 0 exactly
    }
    // First order in the shift: the difference is the second-order term, 10x smaller at dt / 10.
    EXPECT_LT(std::fabs(error[0]), 0.03);
    EXPECT_LT(std::fabs(error[1]), 0.003);
  }
}

// The CPU pass: walk over the cell list (periodic in x, walls, a free surface), the shift of
// each fluid particle added to x^n, against a double brute force over all particles
// (minimum image across the period); boundary particles and x itself stay. With
// ShiftCorrection = 1 (random fluid densities) the density change added to rho^n against the
// same brute force; without it rho^n stays.
void expect_cpu_pass_matches_brute_force(int correction) {
  TankSpec t;
  t.dp = 0.02;
  t.length = 0.4;
  t.height = 0.4;
  t.fluid_length = 0.4;
  t.fluid_height = 0.3;
  t.periodic_x = true;
  BuiltCase bc = build_tank(t, [](CaseDescription& cd) {
    cd.parameters.shifting = 3;
    cd.parameters.shift_tfs = 1.5;
  });
  bc.cd.parameters.shift_correction = correction;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> jitter(-0.25 * t.dp, 0.25 * t.dp);
  std::uniform_real_distribution<float> speed(-1.f, 1.f), dens(990.f, 1010.f);
  ParticleArrays& p0 = bc.particles;
  for (size_t i = 0; i < p0.size(); ++i) {
    if (p0.type[i] != uint8_t(ParticleType::Fluid)) continue;
    p0.pos[i] += Vec3d{jitter(rng), 0, jitter(rng)};
    p0.vel[i] = {speed(rng), 0.f, speed(rng)};
    p0.rho[i] = dens(rng);
  }
  BackendSetup st = unit_test_setup(bc.cd, BoundModel::DBC, StepAlgorithm::Symplectic, 2);
  ASSERT_EQ(st.physics.shifting.mode, ShiftMode::Full);
  ASSERT_EQ(st.physics.shifting.correct_density, correction == 1);
  CpuBackend b;
  b.setup(st);
  b.upload(p0);
  b.build_neighbours();
  const std::vector<Vec3d> pos = b.positions(), pre = b.positions_pre();
  const std::vector<float> rho_pre = b.densities_pre();
  const double dt = 1e-2;  // caps some shifts at 0.1 dp, not all
  cpu_shifting_pass(b, dt);
  EXPECT_EQ(b.positions(), pos);

  const PhysicsParams& p = st.physics;
  const double h = p.h, period = t.length;
  int fluid = 0, shifted = 0, surface = 0, capped = 0;
  double worst = 0, worst_drho = 0, largest_drho = 0;
  for (size_t i = 0; i < b.size(); ++i) {
    const Vec3d moved = b.positions_pre()[i] - pre[i];
    const double drho = double(b.densities_pre()[i]) - double(rho_pre[i]);
    if (b.types()[i] != uint8_t(ParticleType::Fluid)) {
      EXPECT_EQ(moved, Vec3d{});
      EXPECT_EQ(drho, 0.0);
      continue;
    }
    ++fluid;
    Vec3d g{}, g_rho{};
    double div = 0, scale = 0;
    const double rho_i = b.densities()[i];
    for (size_t j = 0; j < b.size(); ++j) {
      Vec3d dr = pos[i] - pos[j];
      dr.x -= period * std::round(dr.x / period);
      const double r = norm(dr);
      if (j == i || r >= 2 * h) continue;
      const bool fl = b.types()[j] == uint8_t(ParticleType::Fluid);
      const double vol = double(fl ? p.mass_fluid : p.mass_bound) / double(b.densities()[j]);
      const double f = kernel_f_double(KernelType::Wendland, h, r);
      g += dr * (vol * f);
      g_rho += dr * (vol * f * (double(b.densities()[j]) - rho_i));
      div -= vol * f * r * r;
      scale += vol * std::fabs(f) * r * (std::fabs(double(b.densities()[j]) - rho_i) + 2 * rho_i);
    }
    if (std::fabs(div - 1.5) < 1e-4) continue;
    Vec3d ref{};
    if (div >= 1.5) {
      ref = g * (-2 * h * norm(Vec3d(b.velocities()[i])) * dt * (div - 1.5) / 0.5);
      if (norm(ref) > 0.1 * t.dp) {
        ref *= 0.1 * t.dp / norm(ref);
        ++capped;
      }
      shifted += norm(ref) > 1e-3 * t.dp;
    } else {
      ++surface;
    }
    worst = std::max(worst, norm(moved - ref) / t.dp);
    const double drho_ref = correction ? dot(ref, g_rho + g * (2 * rho_i)) : 0.0;
    largest_drho = std::max(largest_drho, std::fabs(drho_ref));
    if (!correction || norm(ref) == 0) {
      EXPECT_EQ(drho, 0.0);
    } else {  // less the rounding of rho^n + d rho in float (half an ulp, 3e-5 at 1000 kg/m^3)
      const double err = std::max(0.0, std::fabs(drho - drho_ref) - 1e-4);
      worst_drho = std::max(worst_drho, err / (norm(ref) * scale));
    }
  }
  std::printf("CPU pass, ShiftCorrection %d: %d fluid particles, %d shifted (%d capped), %d at the free surface; "
              "worst |shift - ref| %.2g dp; largest |d rho| %.3g kg/m^3, worst |d rho - ref| %.2g of its scale\n",
              correction, fluid, shifted, capped, surface, worst, largest_drho, worst_drho);
  EXPECT_GT(shifted, fluid / 2);
  EXPECT_GT(capped, 0);
  EXPECT_LT(capped, shifted / 2);
  EXPECT_GT(surface, 10);
  EXPECT_LT(worst, 2e-6);
  EXPECT_LT(worst_drho, 1e-4);
  if (correction) EXPECT_GT(largest_drho, 0.1);
}

TEST(Shifting, CpuPassMatchesBruteForce) { expect_cpu_pass_matches_brute_force(0); }
TEST(Shifting, CpuPassWithDensityCorrectionMatchesBruteForce) { expect_cpu_pass_matches_brute_force(1); }

}  // namespace
}  // namespace sph::test

#pragma once
// Particle shifting: Fickian shifting of Lind et al. (2012, J. Comput. Phys. 231:1499) with
// the diffusion coefficient of Skillen et al. (2013, CMAME 265:163), as DualSPHysics v4+
// applies it (Crespo et al. 2015, Comput. Phys. Commun. 187:204). Once per step each fluid
// particle i moves by
//
//   dr_s = -D grad C_i,  D = A h |u_i| dt,  A = |ShiftCoef| (DualSPHysics: ShiftCoef = -2),
//   grad C_i = sum_j V_j gradW_ij,  V_j = m_j / rho_j,
//
// which moves particles from crowded to sparse regions (it closes the gaps that the tensile
// instability opens where the pressure is negative). The velocity is not changed.
//
// Free surfaces (ShiftTFS > 0): a truncated kernel makes grad C large at the surface and
// shifting would push particles out of the fluid. The position divergence
// div r_i = -sum_j V_j r_ij . gradW_ij (about dim inside the fluid, about dim/2 at a flat
// surface) detects them: below ShiftTFS no shift, above it the shift is scaled by
// (div r - ShiftTFS) / (dim - ShiftTFS) (DualSPHysics v4's JSphCpu::RunShifting).
// Each step's shift is capped at 0.1 dp (DualSPHysics v5's "recommended" limit; here on the
// length of the vector, where DualSPHysics caps each component from above only).
//
// Modes (DualSPHysics's `Shifting`, JSphCpu::InteractionForcesFluid): 1 (NoBound) and 2
// (NoFixed) do not shift a fluid particle that has a boundary neighbour of the excluded kind
// (any boundary / a fixed boundary) within 2h; 3 (Full) sums every neighbour, boundary
// particles with their mass and density, and shifts every fluid particle. Switched-off mDBC
// particles (mass 0) take no part.
//
// ShiftCorrection = 1 (not DualSPHysics's, which leaves the density as it is): the density of
// the shifted particle changes by
//
//   d rho_i = dr_s . sum_j V_j (rho_i + rho_j) gradW_ij = dr_s . (grad rho_i + 2 rho_i grad C_i),
//   grad rho_i = sum_j V_j (rho_j - rho_i) gradW_ij.
//
// Why: the continuity equation is the time derivative of the kernel sum (d/dt sum_j m W_ij =
// sum_j m v_ij . gradW_ij), so each particle's density follows its kernel sum, which the flow's
// particle disorder raises. Shifting undoes the disorder and lowers the kernel sums, which the
// continuity equation never sees: without the correction each cycle ratchets the density of a
// closed domain up while its kernel sums stay put. Over all particles the shifts change the
// kernel sums by 2 sum_i dr_i . sum_j m_j gradW_ij, which the 2 rho_i grad C_i term gives back.
// The form: the ALE continuity of a particle carried by v + dr_s/dt, D rho/Dt = -rho div(v +
// dr_s/dt) + div(rho dr_s/dt) (as in delta-plus-SPH's consistent shifting), with the solver's
// continuity for the first term and the symmetric sum for the flux, gives
// sum_j V_j [2 rho_i dr_i + (rho_j - rho_i) dr_j] . gradW_ij; taking dr_j as dr_i there (the
// error is a product of two differences) makes it one pass, the formula above. grad rho alone,
// the Taylor correction of Lind et al. (2012), is zero for a uniform density and so leaves the
// ratchet. The velocity is not corrected: a Taylor term there would not conserve momentum. (The
// runs of examples/05 that chose this form are in the commit that added it, bf8c08c.)
//
// The backends gather the sums per fluid particle in a pass at the start of the Symplectic
// corrector (positions and velocities at n+1/2, the neighbour list of the corrector's
// interaction: DualSPHysics computes them in that interaction) and add dr_s to x^n, so that
// x^{n+1} = x^n + dt (v^n + v^{n+1})/2 + dr_s.
#include "solver/physics/pair_terms.h"

namespace sph {

// A variant that fixes the kernel only: all the shifting pass needs at compile time.
template <KernelType K>
struct KernelOnlyVariant {
  SPH_HD static constexpr KernelType kernel(const PhysicsParams&) { return K; }
};

struct ShiftAccum {
  Vec3f grad_c;          // sum_j V_j gradW_ij
  float div_r = 0;       // -sum_j V_j r_ij . gradW_ij
  bool blocked = false;  // a neighbour of a kind the mode excludes: no shift
  Vec3f grad_rho;        // sum_j V_j (rho_j - rho_i) gradW_ij (ShiftCorrection = 1 only)
};

struct ShiftNeighbour {
  float mass = 0;  // 0 for switched-off mDBC particles
  float rho = 0;
  ParticleType type = ParticleType::Fluid;
};

SPH_HD SPH_INLINE bool shift_mode_excludes(ShiftMode mode, ParticleType type) {
  if (type == ParticleType::Fluid) return false;
  return mode == ShiftMode::NoBound || (mode == ShiftMode::NoFixed && type == ParticleType::Fixed);
}

// Fluid particle i (density rho_i) with neighbour j (j != i), dr = r_ij = x_i - x_j,
// r2 = |dr|^2 < (2h)^2.
template <class O>
SPH_HD SPH_INLINE void shift_pair(const PhysicsParams& p, float rho_i, const ShiftNeighbour& nj, const Vec3f& dr,
                                  float r2, ShiftAccum& a) {
  if (nj.mass == 0.f) return;
  if (shift_mode_excludes(p.shifting.mode, nj.type)) {
    a.blocked = true;
    return;
  }
  const Vec3f gradw = dr * pair_kernel_f<O>(p, sqrtf(r2));
  const float vol = nj.mass / nj.rho;
  a.grad_c += gradw * vol;
  a.div_r -= vol * dot(dr, gradw);
  if (p.shifting.correct_density) a.grad_rho += gradw * (vol * (nj.rho - rho_i));
}

// The shift of fluid particle i from its sums, its velocity and the step.
SPH_HD SPH_INLINE Vec3d shift_displacement(const PhysicsParams& p, const ShiftAccum& a, const Vec3f& vel, double dt) {
  const ShiftingParams& s = p.shifting;
  if (a.blocked) return Vec3d{};
  double d = double(s.coef) * double(p.h) * sqrt(double(norm2(vel))) * dt;
  if (s.tfs > 0.f) {
    if (a.div_r < s.tfs) return Vec3d{};
    d *= (double(a.div_r) - double(s.tfs)) / (double(p.dim) - double(s.tfs));
  }
  Vec3d dr = Vec3d(a.grad_c) * (-d);
  const double len2 = norm2(dr), cap = double(s.max_dist);
  if (len2 > cap * cap) dr *= cap / sqrt(len2);
  return dr;
}

// The density change of fluid particle i for its shift (0 unless ShiftCorrection = 1).
SPH_HD SPH_INLINE float shift_density_change(const PhysicsParams& p, const ShiftAccum& a, float rho_i,
                                             const Vec3d& shift) {
  if (!p.shifting.correct_density) return 0.f;
  const Vec3f s(shift);
  return dot(s, a.grad_rho) + 2.f * rho_i * dot(s, a.grad_c);
}

}  // namespace sph

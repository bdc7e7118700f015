#pragma once
// Modified dynamic boundary conditions (docs/DESIGN.md section 5), written once for the CPU and
// CUDA backends. Per boundary particle b with a normal n_b (closest interface point - x_b):
//   1. MdbcGhostSums<D> s;  for each fluid j with |x_g - x_j| < 2h, x_g = x_b + 2 n_b:
//        s.add_neighbour<K>(kc, x_g - x_j, m_j, rho_j, v_j);      (or s.add(d, W, F, ...))
//   2. SlipMode 1: mdbc_original(s, n_b, rho0)            -> rho_b (velocity: the wall's)
//      SlipMode 2/3: mdbc_new(s, n_b, U, a_b, params)     -> rho_b, tangential t_b, branch
// D = 2 works in the x-z plane (Vec3 components 0 and 2; y ignored), D = 3 uses x, y, z.
// Sums are accumulated in R (double by default) whatever the input float type T.
#include <cmath>

#include "common/hd.h"
#include "common/kernels.h"
#include "common/vec.h"
#include "solver/physics/params.h"
#include "solver/physics/small_linalg.h"

namespace sph {

// Which reconstruction a boundary particle took; the run log counts them.
enum class MdbcBranch : int {
  FirstOrder = 0,           // A^-1 b, then (SlipMode 1) linear extrapolation to x_b
  ShepardLowKernelSum = 1,  // new mDBC: S < 0.1, rho_g = max(rho0, Shepard)
  ShepardDet = 2,           // |det A| < 1e-3, Shepard
  ShepardCondition = 3,     // new mDBC: scaled condition number > 50, Shepard
  Rho0NoNeighbours = 4,     // SlipMode 1: no fluid in the kernel, rho_b = rho0
  Off = 5,                  // new mDBC: sub <= 0, switched off (mass 0 for the fluid)
};
constexpr int kMdbcBranchCount = 6;

SPH_HD constexpr const char* mdbc_branch_name(MdbcBranch b) {
  switch (b) {
    case MdbcBranch::FirstOrder: return "first-order";
    case MdbcBranch::ShepardLowKernelSum: return "shepard-low-kernel-sum";
    case MdbcBranch::ShepardDet: return "shepard-det";
    case MdbcBranch::ShepardCondition: return "shepard-condition";
    case MdbcBranch::Rho0NoNeighbours: return "rho0-no-neighbours";
    case MdbcBranch::Off: return "off";
  }
  return "?";
}

// The thresholds of docs/DESIGN.md section 5.5 (the mDBC talk's checks, section 9.1).
constexpr double kMdbcMinKernelSum = 0.1;
constexpr double kMdbcMinDet = 1e-3;
constexpr double kMdbcMaxCondition = 50.0;

// Vec3 component used for the k-th spatial axis of a D-dimensional case.
template <int D>
SPH_HD constexpr int mdbc_axis(int k) { return D == 2 ? (k == 0 ? 0 : 2) : k; }

// Ghost-node sums of one boundary particle. The system (Liu & Liu 2006, first order):
// Taylor rho_j = rho_g + (x_j - x_g) . grad rho_g, multiplied by V_j W_gj and by V_j gradW_gj
// and summed, gives A [rho_g, grad rho_g] = b with
//   A[0][0] = sum V W,       A[0][1+k] = sum V W (x_j - x_g)_k
//   A[1+i][0] = sum V dW_i,  A[1+i][1+k] = sum V dW_i (x_j - x_g)_k,
//   b[0] = sum m W (= sum rho_j V_j W), b[1+i] = sum m dW_i,
// gradW_gj = F(r) (x_g - x_j). Any weight used identically in a row of A and in b keeps a
// linear field exact, so the sign of gradW does not matter; the unknowns are [rho_g, +grad
// rho_g] because the columns use (x_j - x_g), the direction of the Taylor expansion.
// b is summed about a reference density: b = sum V (rho_j - rho_ref) [W, dW], which is the b
// above minus rho_ref times A's first column, so the solution is [rho_g - rho_ref, grad rho_g]
// and the solve adds rho_ref back. With rho_ref = rho0 the terms are the small deviations
// (kg/m^3) instead of rho_j ~ 1000, so b's rows, which cancel to the gradient, lose no digits
// and the sums can be accumulated in float (the GPU pass); rho_ref = 0 gives the plain sums.
template <int D, class R = double>
struct MdbcGhostSums {
  static constexpr int N = D + 1;
  SPH_HD explicit MdbcGhostSums(R reference_density = R(0)) : rho_ref(reference_density) {}
  R rho_ref;          // the reference density of b (see above)
  R A[N][N] = {};
  R b[N] = {};
  R u_sum[3] = {};    // sum V W v_j (all three components; y is 0 in 2D)
  R sub = 0;          // -sum V (x_g - x_j) . gradW_gj: the divergence of position
  int count = 0;      // neighbours that contributed (r < 2h)

  // S = sum V W, the Shepard kernel sum (A[0][0]); the Shepard density is rho_ref + b[0] / S.
  SPH_HD R kernel_sum() const { return A[0][0]; }
  SPH_HD R shepard_density() const { return rho_ref + b[0] / A[0][0]; }

  // d = x_g - x_j; w = W(|d|), f = F(|d|) (gradW_gj = f d); the caller has checked r < 2h.
  template <class T>
  SPH_HD SPH_INLINE void add(const Vec3<T>& d, T w, T f, T mass, T rho, const Vec3<T>& v) {
    const R vol = R(mass) / R(rho);
    const R vw = vol * R(w);
    const R vdrho = vol * (R(rho) - rho_ref);  // m - V rho_ref
    R dj[D];   // x_j - x_g
    R gw[D];   // gradW_gj
    for (int k = 0; k < D; ++k) {
      const R dk = R(d[mdbc_axis<D>(k)]);
      dj[k] = -dk;
      gw[k] = R(f) * dk;
    }
    A[0][0] += vw;
    b[0] += vdrho * R(w);
    R d_dot_gw = 0;
    for (int k = 0; k < D; ++k) {
      A[0][1 + k] += vw * dj[k];
      const R vg = vol * gw[k];
      A[1 + k][0] += vg;
      for (int c = 0; c < D; ++c) A[1 + k][1 + c] += vg * dj[c];
      b[1 + k] += vdrho * gw[k];
      d_dot_gw += dj[k] * gw[k];  // (x_j - x_g) . gradW = -(x_g - x_j) . gradW
    }
    u_sum[0] += vw * R(v.x);
    u_sum[1] += vw * R(v.y);
    u_sum[2] += vw * R(v.z);
    sub += vol * d_dot_gw;
    ++count;
  }

  // Evaluates the kernel and adds j when |d| < 2h; returns whether it did.
  template <KernelType K, class T>
  SPH_HD SPH_INLINE bool add_neighbour(const KernelCoeffs<T>& kc, const Vec3<T>& d, T mass, T rho,
                                       const Vec3<T>& v) {
    T r2 = T(0);
    for (int k = 0; k < D; ++k) r2 += d[mdbc_axis<D>(k)] * d[mdbc_axis<D>(k)];
    if (r2 >= kc.support2) return false;
    const T r = sqrt(r2);
    add(d, kernel_w<K>(kc, r), kernel_f<K>(kc, r), mass, rho, v);
    return true;
  }
};

// Ghost density from the sums: first order if well posed, else Shepard. Shared by both modes.
template <int D, class R>
struct MdbcGhostSolve {
  R rho = 0;         // rho_g
  R grad[3] = {};    // grad rho_g (Vec3 components; valid for FirstOrder)
  R det = 0;         // det A (dimensionless: see below)
  R condition = 0;   // ||Ahat||_inf ||Ahat^-1||_inf (0 if not computed)
  MdbcBranch branch = MdbcBranch::FirstOrder;
};

// Condition number, made dimensionless. A's entries carry units by row and column:
// A[0][0] ~ 1, A[0][1+k] ~ L, A[1+i][0] ~ 1/L, A[1+i][1+k] ~ 1, so A = Dr^-1 Ahat Dc^-1 with
// Dr = diag(1, L, ..), Dc = diag(1, 1/L, ..) and Ahat dimensionless; det A = det Ahat (so the
// 1e-3 determinant test is unit-free as is). ||A||_inf ||A^-1||_inf itself is not: in SI with
// dp = 0.01 m it is dominated by the 1/L column and dp^2 times it tends to a first-column
// measure that is ~0 in the interior and ~0.7 at a wall; with dp = 10 m it is ~100 in the bulk.
// So "dp^2 ||A|| ||A^-1||" is read as the condition number with lengths measured in dp, i.e.
// cond_inf(Ahat) with L = dp, which equals the expression of docs/DESIGN.md section 5.5 whenever dp = 1 and is the
// same number in any unit system and for any dp. Typical values (Wendland, h = 1.3 dp, 2D):
// full kernel 1.04, ghost 0.5 dp from a flat wall 4.4, a 90-degree corner 5.4; so 50 marks a
// neighbourhood an order of magnitude worse than a corner (e.g. a ghost under a 2-layer film).
// Computing it on Ahat also factorises the better-scaled matrix.
template <int D, class R>
SPH_HD inline MdbcGhostSolve<D, R> mdbc_solve_ghost(const MdbcGhostSums<D, R>& s, R dp,
                                                   bool condition_check) {
  constexpr int N = D + 1;
  MdbcGhostSolve<D, R> out;
  const R shepard = s.kernel_sum() > R(0) ? s.shepard_density() : R(0);
  SmallMatrix<N, R> ah;
  R bh[N];
  for (int i = 0; i < N; ++i) {
    const R row = (i == 0) ? R(1) : dp;
    bh[i] = s.b[i] * row;
    for (int j = 0; j < N; ++j) ah.a[i][j] = s.A[i][j] * row / ((j == 0) ? R(1) : dp);
  }
  const SmallLu<N, R> lu = lu_factor(ah);
  out.det = lu.det;
  if (lu.singular || fabs(lu.det) < R(kMdbcMinDet)) {
    out.rho = shepard;
    out.branch = MdbcBranch::ShepardDet;
    return out;
  }
  if (condition_check) {
    out.condition = inf_norm(ah) * inverse_inf_norm(lu);
    if (!(out.condition <= R(kMdbcMaxCondition))) {
      out.rho = shepard;
      out.branch = MdbcBranch::ShepardCondition;
      return out;
    }
  }
  R y[N];
  lu_solve(lu, bh, y);  // y = Dc^-1 [rho_g, grad]: grad_k = y_k / dp
  out.rho = s.rho_ref + y[0];
  for (int k = 0; k < D; ++k) out.grad[mdbc_axis<D>(k)] = y[1 + k] / dp;
  out.branch = MdbcBranch::FirstOrder;
  return out;
}

template <class T>
struct MdbcOriginalResult {
  T rho = 0;
  MdbcBranch branch = MdbcBranch::FirstOrder;
};

// SlipMode 1 (the original mDBC): rho_b = rho_g + (x_b - x_g) . grad rho_g with x_b - x_g =
// -2 n_b; Shepard if |det A| < 1e-3; rho0 without fluid. No condition-number check. dp only
// scales the system (the result does not depend on it).
template <int D, class R, class T>
SPH_HD inline MdbcOriginalResult<T> mdbc_original(const MdbcGhostSums<D, R>& s, const Vec3<T>& normal,
                                                  T rho0, T dp) {
  MdbcOriginalResult<T> out;
  if (!(s.kernel_sum() > R(0))) {
    out.rho = rho0;
    out.branch = MdbcBranch::Rho0NoNeighbours;
    return out;
  }
  const MdbcGhostSolve<D, R> g = mdbc_solve_ghost(s, R(dp), false);
  R rho = g.rho;
  if (g.branch == MdbcBranch::FirstOrder)
    for (int k = 0; k < D; ++k) rho += R(-2) * R(normal[mdbc_axis<D>(k)]) * g.grad[mdbc_axis<D>(k)];
  out.rho = T(rho);
  out.branch = g.branch;
  return out;
}

// SlipMode 1 between corrections: the integrated boundary density is kept >= rho0.
template <class T>
SPH_HD SPH_INLINE T mdbc_original_keep_min(T rho, T rho0) { return rho < rho0 ? rho0 : rho; }

// u - (u . nhat) nhat
template <class T, class R>
SPH_HD SPH_INLINE Vec3<T> mdbc_tangential(const R (&u)[3], const R (&nhat)[3]) {
  R un = 0;
  for (int c = 0; c < 3; ++c) un += u[c] * nhat[c];
  return Vec3<T>(T(u[0] - un * nhat[0]), T(u[1] - un * nhat[1]), T(u[2] - un * nhat[2]));
}

template <class T>
struct MdbcNewParams {
  T rho0 = 1000;
  T c0 = 0;            // speed of sound: linear EOS at the ghost, P = c0^2 (rho - rho0)
  T dp = 0;            // length unit of the condition number
  Vec3<T> gravity{};
  bool no_slip = true;  // SlipMode 2 (true) or 3 (free-slip)
};

// The new mDBC's parameters of a run, as every user builds them.
SPH_HD SPH_INLINE MdbcNewParams<float> mdbc_new_params(const PhysicsParams& p) {
  MdbcNewParams<float> np;
  np.rho0 = p.rho0;
  np.c0 = p.c0;
  np.dp = p.dp;
  np.gravity = p.gravity;
  np.no_slip = p.slip != SlipMode::FreeSlip;
  return np;
}

template <class T>
struct MdbcNewResult {
  T rho = 0;              // rho_b (may be below rho0: negative pressure is allowed)
  Vec3<T> tangential{};   // t_b, for the viscous term of fluid-boundary pairs only
  MdbcBranch branch = MdbcBranch::FirstOrder;
  T rho_ghost = 0;        // rho_g (diagnostics)
  SPH_HD bool off() const { return branch == MdbcBranch::Off; }
};

// SlipMode 2 (no-slip) and 3 (free-slip), the new mDBC. wall_velocity U and wall_accel a_b
// come from the motion (zero for fixed walls). If the result is off, the backend must give b
// mass 0 in every fluid interaction until the next correction switches it on again.
template <int D, class R, class T>
SPH_HD inline MdbcNewResult<T> mdbc_new(const MdbcGhostSums<D, R>& s, const Vec3<T>& normal,
                                        const Vec3<T>& wall_velocity, const Vec3<T>& wall_accel,
                                        const MdbcNewParams<T>& p) {
  MdbcNewResult<T> out;
  R nlen2 = 0;
  for (int k = 0; k < D; ++k) nlen2 += R(normal[mdbc_axis<D>(k)]) * R(normal[mdbc_axis<D>(k)]);
  const R nlen = sqrt(nlen2);
  R nhat[3] = {};
  if (nlen > R(0))
    for (int k = 0; k < D; ++k) nhat[mdbc_axis<D>(k)] = R(normal[mdbc_axis<D>(k)]) / nlen;

  const R wall_u[3] = {R(wall_velocity.x), R(wall_velocity.y), R(wall_velocity.z)};

  // 1. Numerical checks.
  if (!(s.sub > R(0))) {
    out.rho = p.rho0;
    out.rho_ghost = p.rho0;
    out.branch = MdbcBranch::Off;
    out.tangential = mdbc_tangential<T>(wall_u, nhat);
    return out;
  }
  R rho_g;
  if (s.kernel_sum() < R(kMdbcMinKernelSum)) {
    const R shepard = s.shepard_density();  // sub > 0 implies a neighbour inside 2h, so S > 0
    rho_g = shepard > R(p.rho0) ? shepard : R(p.rho0);
    out.branch = MdbcBranch::ShepardLowKernelSum;
  } else {
    const MdbcGhostSolve<D, R> g = mdbc_solve_ghost(s, R(p.dp), true);
    rho_g = g.rho;
    out.branch = g.branch;
  }

  // 2. Pressure cloning: P_b = P_g + rho0 ((g - a_b) . nhat) ((x_b - x_g) . nhat), with
  // (x_b - x_g) . nhat = -2 |n_b|. Under still water on a floor (g . nhat = -|g|) this adds
  // +2 rho0 |g| |n_b| = rho0 |g| (z_g - z_b): hydrostatic growth with depth (the momentum
  // equation at rest in the wall frame, grad P = rho (g - a_b)). The same product with
  // (x_g - x_b), as the mDBC talk's slide prints it (docs/DESIGN.md section 5.6), would subtract it.
  const R c02 = R(p.c0) * R(p.c0);
  const R p_g = c02 * (rho_g - R(p.rho0));
  R g_minus_a_n = 0;
  for (int c = 0; c < 3; ++c) g_minus_a_n += (R(p.gravity[c]) - R(wall_accel[c])) * nhat[c];
  const R p_b = p_g + R(p.rho0) * g_minus_a_n * (R(-2) * nlen);
  out.rho = T(R(p.rho0) + p_b / c02);
  out.rho_ghost = T(rho_g);

  // 3. Velocity: u_g by Shepard; no-slip mirrors it about the wall velocity.
  R u_b[3];
  for (int c = 0; c < 3; ++c) {
    const R u_g = s.u_sum[c] / s.kernel_sum();
    u_b[c] = p.no_slip ? R(2) * wall_u[c] - u_g : u_g;
  }
  out.tangential = mdbc_tangential<T>(u_b, nhat);
  return out;
}

}  // namespace sph

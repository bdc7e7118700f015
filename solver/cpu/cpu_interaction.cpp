// The CPU interaction pass: gather over the cell list, one OpenMP thread per block of
// particles, pair terms from solver/physics/pair_terms.h. Instantiated for the fixed
// variants of solver/physics/variants.h and the generic path.
#include <omp.h>

#include <cmath>

#include "solver/cpu/cpu_backend.h"
#include "solver/cpu/neighbour_source.h"
#include "solver/physics/walls.h"

namespace sph {

template <class O>
void CpuBackend::sps_pass() {
  const PhysicsParams& p = setup_.physics;
  const NeighbourSource<O> src{p,       type_.data(), vel_.data(), nullptr, rho_.data(), press_.data(),
                               nullptr, nullptr, data_or_null(boundmode_), false, false};
  const size_t n = cells_.active_count();
  const double support2 = walk_support2<double>(p);
#pragma omp parallel for schedule(dynamic, 256)
  for (size_t i = 0; i < n; ++i) {
    if (type_[i] != uint8_t(ParticleType::Fluid)) {
      tau_[i] = Sym3f{};
      continue;
    }
    VelGrad g;
    const Vec3f vi = vel_[i];
    cells_.for_each_neighbour(pos_[i], pos_.data(), support2, [&](uint32_t j, const Vec3d& dr, double r2) {
      if (j == i) return;
      sps_gradient_pair<O>(p, vi, src(j), Vec3f(dr), float(r2), g);
    });
    tau_[i] = sps_tau(p, g, rho_[i]);
  }
}

template <class O>
InteractionResult CpuBackend::interact_impl() {
  const PhysicsParams& p = setup_.physics;
  const size_t n = cells_.active_count();
  const bool cubic = O::kernel(p) == KernelType::CubicSpline;
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < n; ++i) {
    press_[i] = tait_pressure(p.eos, rho_[i]);
    if (cubic) tensile_[i] = tensile_coef(press_[i], rho_[i]);
  }
  if (p.sps) sps_pass<O>();

  const Vec3f* vel_visc = wall_has_tangential(O::bound(p)) ? data_or_null(vel_visc_) : nullptr;
  const NeighbourSource<O> src{p,        type_.data(), vel_.data(), vel_visc, rho_.data(), press_.data(),
                               data_or_null(tensile_), data_or_null(tau_), data_or_null(boundmode_), cubic, p.sps};
  const double support2 = walk_support2<double>(p);
  const bool all_vel = setup_.dt_all_particles;
  double max_ace2 = 0, max_vel2 = 0, max_visc = 0;
#pragma omp parallel for schedule(dynamic, 256) reduction(max : max_ace2, max_vel2, max_visc)
  for (size_t i = 0; i < n; ++i) {
    if (is_halo(i)) continue;  // several ranks: its owner computes it
    if (type_[i] == uint8_t(ParticleType::Fluid)) {
      const SelfData si = src.self(uint32_t(i));
      FluidAccum a;
      cells_.for_each_neighbour(pos_[i], pos_.data(), support2, [&](uint32_t j, const Vec3d& dr, double r2) {
        if (j == i) return;
        fluid_pair<O>(p, si, src(j), Vec3f(dr), float(r2), a);
      });
      ace_[i] = a.acc;
      drho_[i] = fluid_drho<O>(p, a);
      max_ace2 = fmax(max_ace2, double(norm2(a.acc)));
      max_vel2 = fmax(max_vel2, double(norm2(si.vel)));
      max_visc = fmax(max_visc, double(a.visc_dt));
    } else {
      ace_[i] = Vec3f{};
      if (all_vel) max_vel2 = fmax(max_vel2, double(norm2(vel_[i])));
      if (!wall_integrates_density(O::bound(p), boundmode_.data(), i) || !cell_near_fluid_[grid_.cell_of(pos_[i])]) {
        drho_[i] = 0;
        continue;
      }
      BoundAccum a;
      const Vec3f vi = vel_[i];
      const float rhoi = rho_[i];
      cells_.for_each_neighbour(pos_[i], pos_.data(), support2, [&](uint32_t j, const Vec3d& dr, double r2) {
        if (j == i || type_[j] != uint8_t(ParticleType::Fluid)) return;
        bound_pair<O>(p, vi, rhoi, src(j), Vec3f(dr), float(r2), a);
      });
      drho_[i] = a.drho;
    }
  }
  InteractionResult r;
  r.reductions.max_ace = std::sqrt(max_ace2);
  r.reductions.max_vel = std::sqrt(max_vel2);
  r.reductions.max_visc = max_visc;
  r.flagged = id_.size() - n;
  for (size_t i = n; i < id_.size(); ++i) r.flagged -= is_halo(i);  // a flagged halo copy: its owner counts it
  return r;
}

InteractionResult CpuBackend::interact() {
  const double t0 = omp_get_wtime();
  InteractionResult r;
  switch (variant_) {
#define SPH_CPU_VARIANT_CASE(i, D, K, V, DD, B, S) \
  case i: r = interact_impl<FixedVariant<D, K, V, DD, B, S>>(); break;
    SPH_FIXED_VARIANTS(SPH_CPU_VARIANT_CASE)
#undef SPH_CPU_VARIANT_CASE
    default: r = interact_impl<GenericVariant>(); break;
  }
  timings_.interaction += omp_get_wtime() - t0;
  return r;
}

}  // namespace sph

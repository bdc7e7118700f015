// The CPU interaction pass: gather over the cell list, one OpenMP thread per block of
// particles, pair terms from solver/physics/pair_terms.h. Instantiated for the fixed
// variants of solver/physics/variants.h and the generic path. On several MPI ranks it may run in
// two parts around a halo refresh in flight (HaloBackend::interact_interior, interact_rest).
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "solver/cpu/cpu_backend.h"
#include "solver/cpu/neighbour_source.h"
#include "solver/mpi/slab_decomposition.h"
#include "solver/physics/walls.h"

namespace sph {

// How many blocks the interior part of a split pass walks, calling progress() between them: a few
// calls let MPI move a refresh's messages on (each needs a handshake of both ranks), and each call
// (MPI_Test) and the OpenMP region each block opens cost microseconds.
constexpr size_t kInteriorBlocks = 8;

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

bool CpuBackend::in_interior(size_t i) const {
  const double x = mpi::axis_value(pos_[i], interior_.axis);
  return x > interior_.lo && x < interior_.hi;
}

// The parts of a split pass: the interior computes the pressures of every owned particle (the
// interior's neighbours are owned) and the pair sums of the particles in the band; the rest, the
// halo copies' pressures (from their refreshed density) and the other owned particles' sums.
template <class O>
InteractionResult CpuBackend::interact_impl(InteractionPart part, size_t& computed,
                                            const std::function<void()>* progress) {
  const PhysicsParams& p = setup_.physics;
  const size_t n = cells_.active_count();
  const bool cubic = O::kernel(p) == KernelType::CubicSpline;
  const bool all = part == InteractionPart::All, rest = part == InteractionPart::Rest;
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < n; ++i) {
    if (!all && is_halo(i) != rest) continue;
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
  size_t count = 0;
  // The interior part in blocks of the particle range, calling progress() between them (the
  // reductions accumulate over the blocks).
  const size_t blocks = progress ? kInteriorBlocks : 1;
  for (size_t block = 0; block < blocks; ++block) {
    if (block > 0) (*progress)();
    const size_t begin = n * block / blocks, end = n * (block + 1) / blocks;
#pragma omp parallel for schedule(dynamic, 256) reduction(max : max_ace2, max_vel2, max_visc) reduction(+ : count)
    for (size_t i = begin; i < end; ++i) {
      if (is_halo(i)) continue;  // several ranks: its owner computes it
      if (!all && in_interior(i) == rest) continue;
      ++count;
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
  }
  InteractionResult r;
  r.reductions.max_ace = std::sqrt(max_ace2);
  r.reductions.max_vel = std::sqrt(max_vel2);
  r.reductions.max_visc = max_visc;
  computed = count;
  if (part == InteractionPart::Interior) return r;
  r.flagged = id_.size() - n;
  for (size_t i = n; i < id_.size(); ++i) r.flagged -= is_halo(i);  // a flagged halo copy: its owner counts it
  return r;
}

InteractionResult CpuBackend::run_interaction(InteractionPart part, size_t& computed,
                                              const std::function<void()>* progress) {
  const double t0 = omp_get_wtime();
  InteractionResult r;
  switch (variant_) {
#define SPH_CPU_VARIANT_CASE(i, D, K, V, DD, B, S) \
  case i: r = interact_impl<FixedVariant<D, K, V, DD, B, S>>(part, computed, progress); break;
    SPH_FIXED_VARIANTS(SPH_CPU_VARIANT_CASE)
#undef SPH_CPU_VARIANT_CASE
    default: r = interact_impl<GenericVariant>(part, computed, progress); break;
  }
  timings_.interaction += omp_get_wtime() - t0;
  return r;
}

InteractionResult CpuBackend::interact() {
  size_t computed = 0;
  return run_interaction(InteractionPart::All, computed);
}

size_t CpuBackend::interact_interior(const SlabInterior& band, const std::function<void()>& progress) {
  // SPS reads its neighbours' tau, a pass over every particle before the pair sums (several ranks refuse it).
  if (setup_.physics.sps) fail("interact_interior: the SPS turbulence model cannot split the interaction");
  if (interior_done_) fail("interact_interior: called twice without interact_rest()");
  interior_ = band;
  size_t computed = 0;
  interior_result_ = run_interaction(InteractionPart::Interior, computed, &progress);
  interior_done_ = true;
  return computed;
}

InteractionResult CpuBackend::interact_rest() {
  if (!interior_done_) fail("interact_rest: without interact_interior() first");
  interior_done_ = false;
  size_t computed = 0;
  InteractionResult r = run_interaction(InteractionPart::Rest, computed);
  // The maxima of the two parts are the whole pass's: max commutes with sqrt (both monotone and
  // correctly rounded), so this equals the square root of the largest square.
  StepReductions& m = r.reductions;
  const StepReductions& a = interior_result_.reductions;
  m = {std::max(m.max_ace, a.max_ace), std::max(m.max_vel, a.max_vel), std::max(m.max_visc, a.max_visc)};
  return r;
}

}  // namespace sph

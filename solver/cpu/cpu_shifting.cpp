// The CPU shifting pass: one OpenMP iteration per fluid particle, a gather over the cell list
// in the order the CUDA backend's walk uses, so both sum each particle's pairs in one order.
#include "solver/cpu/cpu_shifting.h"

#include "solver/cpu/cpu_backend.h"
#include "solver/physics/boundmode.h"
#include "solver/physics/shifting.h"

namespace sph {

namespace {

template <KernelType K>
void pass(CpuBackend& b, double dt) {
  using O = KernelOnlyVariant<K>;
  const PhysicsParams& p = b.setup_.physics;
  const CellList& cells = b.cells();
  const size_t n = cells.active_count();
  const double support2 = 4.0 * double(p.h) * double(p.h);
  const bool has_boundmode = !b.boundmode_.empty();
  auto neighbour = [&](uint32_t j) {
    ShiftNeighbour nj;
    nj.type = ParticleType(b.type_[j]);
    nj.rho = b.rho_[j];
    if (nj.type == ParticleType::Fluid) nj.mass = p.mass_fluid;
    else nj.mass = has_boundmode && boundmode_is_off(b.boundmode_[j]) ? 0.f : p.mass_bound;
    return nj;
  };
#pragma omp parallel for schedule(dynamic, 256)
  for (size_t i = 0; i < n; ++i) {
    if (b.type_[i] != uint8_t(ParticleType::Fluid)) continue;
    ShiftAccum a;
    cells.for_each_neighbour(b.pos_[i], b.pos_.data(), support2, [&](uint32_t j, const Vec3d& dr, double r2) {
      if (j == i) return;
      shift_pair<O>(p, b.rho_[i], neighbour(j), Vec3f(dr), float(r2), a);
    });
    const Vec3d shift = shift_displacement(p, a, b.vel_[i], dt);
    b.pos_pre_[i] += shift;
    b.rho_pre_[i] += shift_density_change(p, a, b.rho_[i], shift);
  }
}

}  // namespace

void cpu_shifting_pass(CpuBackend& b, double dt) {
  if (b.setup_.physics.kernel == KernelType::Wendland) pass<KernelType::Wendland>(b, dt);
  else pass<KernelType::CubicSpline>(b, dt);
}

}  // namespace sph

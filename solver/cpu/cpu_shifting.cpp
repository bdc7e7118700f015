// The CPU shifting pass: one OpenMP iteration per fluid particle, a gather over the cell list
// in the order the CUDA backend's walk uses, so both sum each particle's pairs in one order.
#include "solver/cpu/cpu_shifting.h"

#include "solver/cpu/cpu_backend.h"
#include "solver/physics/shifting.h"
#include "solver/physics/walls.h"

namespace sph {

template <KernelType K>
void CpuBackend::shifting_pass(double dt) {
  using O = KernelOnlyVariant<K>;
  const PhysicsParams& p = setup_.physics;
  const size_t n = cells_.active_count();
  const double support2 = walk_support2<double>(p);
  const uint8_t* boundmode = boundmode_.empty() ? nullptr : boundmode_.data();
  auto neighbour = [&](uint32_t j) {
    ShiftNeighbour nj;
    nj.type = ParticleType(type_[j]);
    nj.rho = rho_[j];
    if (nj.type == ParticleType::Fluid) nj.mass = p.mass_fluid;
    else nj.mass = wall_neighbour_mass(p.bound, boundmode, j, p.mass_bound);
    return nj;
  };
#pragma omp parallel for schedule(dynamic, 256)
  for (size_t i = 0; i < n; ++i) {
    if (type_[i] != uint8_t(ParticleType::Fluid)) continue;
    ShiftAccum a;
    cells_.for_each_neighbour(pos_[i], pos_.data(), support2, [&](uint32_t j, const Vec3d& dr, double r2) {
      if (j == i) return;
      shift_pair<O>(p, rho_[i], neighbour(j), Vec3f(dr), float(r2), a);
    });
    const Vec3d shift = shift_displacement(p, a, vel_[i], dt);
    pos_pre_[i] += shift;
    rho_pre_[i] += shift_density_change(p, a, rho_[i], shift);
  }
}

void cpu_shifting_pass(CpuBackend& b, double dt) {
  if (b.setup_.physics.kernel == KernelType::Wendland) b.shifting_pass<KernelType::Wendland>(dt);
  else b.shifting_pass<KernelType::CubicSpline>(dt);
}

}  // namespace sph

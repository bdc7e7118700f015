// The CPU mDBC pass: one OpenMP iteration per boundary particle. The ghost node
// x_g = x_b + 2 n_b lies up to ~4h from x_b, so its neighbours are looked up from the ghost's
// own cell (cells of size >= 2h, 3x3(x3) stencil), with the ghost wrapped into the period on
// periodic axes; the cell list wraps the stencil. Only fluid neighbours enter the sums. When
// it runs and what the correction writes are physics/walls.h's rules.
#include "solver/cpu/cpu_mdbc.h"

#include "solver/cpu/cpu_backend.h"
#include "solver/physics/boundmode.h"
#include "solver/physics/mdbc.h"
#include "solver/physics/walls.h"

namespace sph {

template <int D, KernelType K>
void CpuBackend::mdbc_pass(const MotionStep* motions, int motion_count) {
  const PhysicsParams& p = setup_.physics;
  const CellGrid& grid = cells_.grid();
  const size_t n = cells_.active_count();
  const double support2 = walk_support2<double>(p);
  const MdbcNewParams<float> np = mdbc_new_params(p);
  const uint8_t fluid = uint8_t(ParticleType::Fluid);
#pragma omp parallel for schedule(dynamic, 256)
  for (size_t i = 0; i < n; ++i) {
    if (type_[i] == fluid || is_halo(i)) continue;  // a halo copy takes its owner's correction
    const Vec3f nb = normal_[i];
    if (!wall_has_normal(nb)) {  // stays DBC
      boundmode_[i] = kBoundModeDbc;
      continue;
    }
    const Vec3d xg = grid.wrapped(mdbc_ghost_node(pos_[i], nb));
    MdbcGhostSums<D, double> s(p.rho0);
    // A ghost with no fluid in its stencil (a dry wall) skips the walk: the sums stay empty.
    if (cell_near_fluid_[grid.cell_of(xg)])
      cells_.for_each_neighbour(xg, pos_.data(), support2, [&](uint32_t j, const Vec3d& dr, double) {
        if (type_[j] != fluid) return;
        s.template add_neighbour<K, float>(p.kc, Vec3f(dr), p.mass_fluid, rho_[j], vel_[j]);
      });
    Vec3f accel{};
    if (wall_uses_acceleration(p.bound)) {
      const int slot = motion_slot(i);
      if (type_[i] == uint8_t(ParticleType::Moving) && slot >= 0 && slot < motion_count)
        accel = Vec3f(motion_acceleration(motions[slot], pos_[i]));
    }
    const WallCorrection<float> r = mdbc_correct(p.bound, s, nb, vel_[i], accel, np);
    rho_[i] = r.rho;
    if (wall_has_tangential(p.bound)) vel_visc_[i] = r.tangential;
    boundmode_[i] = r.boundmode;
  }
}

void cpu_mdbc_pass(CpuBackend& b, Stage stage, const MotionStep* motions, int motion_count) {
  const PhysicsParams& p = b.setup_.physics;
  // The original mDBC corrects before the predictor only (docs/DESIGN.md section 5.10).
  if (!wall_corrects(p.bound, stage)) return;
  const bool wendland = p.kernel == KernelType::Wendland;
  if (p.dim == 2) {
    if (wendland) b.mdbc_pass<2, KernelType::Wendland>(motions, motion_count);
    else b.mdbc_pass<2, KernelType::CubicSpline>(motions, motion_count);
  } else {
    if (wendland) b.mdbc_pass<3, KernelType::Wendland>(motions, motion_count);
    else b.mdbc_pass<3, KernelType::CubicSpline>(motions, motion_count);
  }
}

}  // namespace sph

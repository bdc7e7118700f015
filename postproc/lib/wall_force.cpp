#include "postproc/lib/wall_force.h"

#include <cmath>

#include "solver/physics/boundmode.h"
#include "solver/physics/mdbc.h"
#include "solver/physics/pair_terms.h"
#include "solver/physics/variants.h"
#include "solver/physics/walls.h"

namespace sph {

namespace {

// The new mDBC's tangential wall velocity t_b (what the solver's viscous term uses for wall
// particle b, solver/physics/walls.h): the ghost node's sums over the snapshot's fluid.
template <int D, KernelType K>
Vec3f new_mdbc_tangential(const SnapshotField& field, const PhysicsParams& pp, size_t b) {
  const ParticleArrays& p = field.particles();
  const Vec3f nb = p.normal[b];
  const Vec3d xg = mdbc_ghost_node(p.pos[b], nb);  // (not wrapped: the snapshot's grid has no period)
  MdbcGhostSums<D, double> sums(pp.rho0);
  field.fluid_grid().for_each_within(xg, field.support(), [&](uint32_t j, double) {
    sums.template add_neighbour<K, float>(pp.kc, Vec3f(xg - p.pos[j]), pp.mass_fluid, p.rho[j], p.vel[j]);
  });
  return mdbc_correct(pp.bound, sums, nb, p.vel[b], Vec3f{}, mdbc_new_params(pp)).tangential;
}

Vec3f tangential_velocity(const SnapshotField& field, const PhysicsParams& pp, size_t b) {
  const bool wendland = pp.kernel == KernelType::Wendland;
  if (pp.dim == 2)
    return wendland ? new_mdbc_tangential<2, KernelType::Wendland>(field, pp, b)
                    : new_mdbc_tangential<2, KernelType::CubicSpline>(field, pp, b);
  return wendland ? new_mdbc_tangential<3, KernelType::Wendland>(field, pp, b)
                  : new_mdbc_tangential<3, KernelType::CubicSpline>(field, pp, b);
}

}  // namespace

// The pair term is the solver's own (solver/physics/pair_terms.h, fluid_pair): the
// acceleration a fluid particle j gets from wall particle b. The force on b is -m_j times
// it. The pressure part comes from a call with the viscosity off, the viscous part from a
// call with both pressures (and the tensile terms) zero, so neither is a difference of
// nearly equal floats.
WallLoad wall_load(const SnapshotField& field, const CaseDescription& cd, const std::vector<uint32_t>& wall, const Vec3d& centre) {
  const ParticleArrays& p = field.particles();
  const auto& press = field.pressure();
  // The case's wall model (the snapshot's case.xml has solve's --boundary in it).
  const PhysicsParams pp = make_physics_params(cd, wall_bound(wall_model_of(cd.parameters)));
  PhysicsParams pp_pressure = pp;
  pp_pressure.visco = 0;
  const bool cubic = pp.kernel == KernelType::CubicSpline;
  const bool have_modes = p.boundmode.size() == p.size();
  // The new mDBC: the viscous term takes the wall's tangential ghost velocity, as in the
  // solver; particles without a normal (or left as DBC) keep their own velocity.
  const bool tangential = wall_has_tangential(pp.bound) && p.normal.size() == p.size();
  const double mj = cd.constants.mass_fluid;

  WallLoad total;
#pragma omp parallel
  {
    WallLoad local;
#pragma omp for schedule(static)
    for (long long s = 0; s < (long long)wall.size(); ++s) {
      const uint32_t b = wall[size_t(s)];
      // A switched-off particle has mass 0: it takes no part.
      const float mass_b = have_modes ? wall_mass(p.boundmode[b], pp.mass_bound) : pp.mass_bound;
      if (mass_b == 0.f) continue;
      const Vec3d xb = p.pos[b];
      NeighbourData nb;
      nb.vel = p.vel[b];
      nb.vel_visc = p.vel[b];
      nb.rho = p.rho[b];
      nb.press = float(press[b]);
      nb.tensile = cubic ? tensile_coef(nb.press, nb.rho) : 0.f;
      nb.mass = mass_b;
      nb.fluid = false;
      NeighbourData nb_visc = nb;
      if (tangential && wall_has_normal(p.normal[b]) && (!have_modes || p.boundmode[b] != kBoundModeDbc))
        nb_visc.vel_visc = tangential_velocity(field, pp, b);
      nb_visc.press = 0;
      nb_visc.tensile = 0;
      Vec3d fp{}, fv{};
      field.fluid_grid().for_each_within(xb, field.support(), [&](uint32_t j, double r2) {
        if (r2 <= 0) return;
        SelfData sj;
        sj.vel = p.vel[j];
        sj.rho = p.rho[j];
        sj.press = float(press[j]);
        sj.tensile = cubic ? tensile_coef(sj.press, sj.rho) : 0.f;
        const Vec3f r_jb(p.pos[j] - xb);
        FluidAccum a_pressure, a_visc;
        fluid_pair<GenericVariant>(pp_pressure, sj, nb, r_jb, float(r2), a_pressure);
        SelfData sj_visc = sj;
        sj_visc.press = 0;
        sj_visc.tensile = 0;
        fluid_pair<GenericVariant>(pp, sj_visc, nb_visc, r_jb, float(r2), a_visc);
        fp -= Vec3d(a_pressure.acc) * mj;
        fv -= Vec3d(a_visc.acc) * mj;
      });
      const Vec3d arm = xb - centre;
      local.force_pressure += fp;
      local.force_viscous += fv;
      local.moment_pressure += cross(arm, fp);
      local.moment_viscous += cross(arm, fv);
    }
#pragma omp critical
    {
      total.force_pressure += local.force_pressure;
      total.force_viscous += local.force_viscous;
      total.moment_pressure += local.moment_pressure;
      total.moment_viscous += local.moment_viscous;
    }
  }
  return total;
}

}  // namespace sph

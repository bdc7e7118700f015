// The pair terms as continuum operators on a lattice: Lo & Shao's laminar term gives
// nu d2v/dz2 for a shear wave (interior particles); on a hydrostatic density field at rest,
// Molteni's density diffusion is large where the kernel is truncated (free surfaces) and
// Fourtakas' rhoH correction removes it.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/cpu/cpu_backend.h"
#include "tank_builder.h"

namespace sph::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A periodic-in-x fluid slab without walls, and a CPU backend set up on it.
struct Slab {
  BuiltCase bc;
  CpuBackend b;
};

void make_slab(Slab& s, double dp, double depth, Vec3d gravity, ViscoTreatment visco, double nu,
               DensityDiffusion ddt) {
  TankSpec t;
  t.dp = dp;
  t.length = 0.3;
  t.height = depth;
  t.fluid_length = 0.3;
  t.fluid_height = depth;
  t.periodic_x = true;
  t.floor = false;
  t.gravity = gravity;
  t.speedsound = 20;
  t.hdp = 2.0;
  s.bc = build_tank(t, [&](CaseDescription& cd) {
    cd.parameters.visco_treatment = visco;
    cd.parameters.visco = nu;
    cd.parameters.density_dt = ddt;
    cd.parameters.domain_min.z = -1;
    cd.parameters.domain_max.z = 2;
  });
  BackendSetup st = unit_test_setup(s.bc.cd, BoundModel::DBC, StepAlgorithm::Symplectic, 1);
  s.b.setup(st);
}

// Max relative error of the laminar acceleration against nu U k^2 sin(k z) (interior).
double shear_wave_error(double dp) {
  const double depth = 0.3, nu = 1e-3, U = 0.1, k = 2 * kPi / depth;
  Slab s;
  make_slab(s, dp, depth, {0, 0, 0}, ViscoTreatment::Laminar, nu, DensityDiffusion::None);
  ParticleArrays& p = s.bc.particles;
  for (size_t i = 0; i < p.size(); ++i) {
    p.vel[i] = {float(U * std::sin(k * p.pos[i].z)), 0, 0};
    p.rho[i] = 1000;
  }
  s.b.upload(p);
  s.b.build_neighbours();
  s.b.interact();
  const double h = s.bc.cd.constants.h, amp = nu * U * k * k;
  double worst = 0;
  for (size_t i = 0; i < s.b.size(); ++i) {
    const double z = s.b.positions()[i].z;
    if (z < 2 * h || z > depth - 2 * h) continue;  // full kernel support only
    const double ref = -amp * std::sin(k * z);
    worst = std::max(worst, std::fabs(double(s.b.accelerations()[i].x) - ref) / amp);
    EXPECT_NEAR(s.b.accelerations()[i].z, 0.0, 1e-6 * amp);
  }
  return worst;
}

TEST(PairOperators, LaminarViscosityGivesTheLaplacian) {
  const double e1 = shear_wave_error(0.3 / 30), e2 = shear_wave_error(0.3 / 60);
  std::printf("laminar shear wave: max error %.3f%% (dp = L/30), %.3f%% (dp = L/60)\n", 100 * e1, 100 * e2);
  // With h/dp fixed the lattice sums keep a resolution-independent bias; the (0.1 h)^2 in
  // 1/(r^2 + eta^2) alone lowers the nearest neighbours' weight by 4%, about 1-2% overall.
  EXPECT_LT(e2, 0.03);
  EXPECT_LT(e2, e1);
}

// max |drho/dt| over particles within 2h of a free surface (truncated kernel), at rest.
double surface_ddt(DensityDiffusion ddt) {
  const double depth = 0.3;
  Slab s;
  make_slab(s, 0.005, depth, {0, 0, -9.81}, ViscoTreatment::Artificial, 0.01, ddt);
  s.b.upload(s.bc.particles);  // hydrostatic density, at rest: continuity gives 0
  s.b.build_neighbours();
  s.b.interact();
  const double h = s.bc.cd.constants.h;
  double worst = 0;
  for (size_t i = 0; i < s.b.size(); ++i) {
    const double z = s.b.positions()[i].z;
    if (z > 2 * h && z < depth - 2 * h) continue;
    worst = std::max(worst, std::fabs(double(s.b.density_rates()[i])));
  }
  return worst;
}

TEST(PairOperators, FourtakasDiffusionKeepsHydrostaticDensity) {
  const double molteni = surface_ddt(DensityDiffusion::Molteni);
  const double fourtakas = surface_ddt(DensityDiffusion::FourtakasFull);
  std::printf("hydrostatic field, |drho/dt| max near the free surfaces: Molteni %.4g, Fourtakas %.4g kg/m^3/s\n",
              molteni, fourtakas);
  EXPECT_GT(molteni, 1.0);
  // What remains is Tait's nonlinearity, (1 - 1/gamma) rho0 g (H - z) / B ~ 3% here (c0 = 20
  // m/s), against 200% had rhoH the wrong sign.
  EXPECT_LT(fourtakas, 0.1 * molteni);
}

}  // namespace
}  // namespace sph::test

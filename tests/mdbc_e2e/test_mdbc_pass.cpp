// The CPU mDBC pass against brute force: ghost-node sums over every fluid particle (minimum
// image along the periodic axis), then physics/mdbc.h. Normals are tilted and long, so ghosts
// lie up to ~3h from their particle, in other cells, and across the period.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "solver/cpu/cpu_backend.h"
#include "solver/physics/mdbc.h"
#include "tank_builder.h"

namespace sph::test {
namespace {

void run_case(BoundModel model, SlipMode slip, bool moving = false) {
  TankSpec s;
  s.dim = 2;
  s.dp = 0.02;
  s.hdp = 1.3;
  s.length = 0.4;
  s.height = 0.3;
  s.fluid_length = 0.4;
  s.fluid_height = 0.3;
  s.periodic_x = true;
  BuiltCase bc = build_tank(s, [&](CaseDescription& cd) {
    cd.parameters.boundary = BoundaryMethod::MDBC;
    cd.parameters.slip_mode = slip;
  });
  ParticleArrays& p = bc.particles;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const double h = bc.cd.constants.h;
  p.normal.assign(p.size(), Vec3f{});
  for (size_t i = 0; i < p.size(); ++i) {
    if (p.type[i] == uint8_t(ParticleType::Fluid)) {
      p.pos[i] += Vec3d{0.3 * s.dp * u(rng), 0, 0.3 * s.dp * u(rng)};
      p.vel[i] = Vec3f(float(0.1 * u(rng)), 0.f, float(0.1 * u(rng)));
      p.rho[i] *= float(1 + 0.01 * u(rng));
    } else if (moving) {  // a wall moving with velocity U and acceleration (motion slot 0)
      p.type[i] = uint8_t(ParticleType::Moving);
      p.vel[i] = Vec3f(0.3f, 0.f, -0.2f);
    }
    if (p.type[i] != uint8_t(ParticleType::Fluid) && i % 5 != 0) {  // every fifth keeps n = 0 (DBC)
      p.normal[i] = Vec3f(float(0.9 * h * u(rng)), 0.f, float(-p.pos[i].z + 0.5 * h * (1 + u(rng))));
    }
  }
  BackendSetup set;
  set.physics = make_physics_params(bc.cd, model);
  set.exclusion.domain_min = bc.cd.parameters.domain_min;
  set.exclusion.domain_max = bc.cd.parameters.domain_max;
  set.exclusion.check_x = false;
  set.exclusion.check_y = false;
  set.exclusion.rho_min = 500;
  set.exclusion.rho_max = 1500;
  set.threads = 1;
  MotionStep ms;
  ms.acc = {0.5, 0, 2.0};
  if (moving) {
    set.motion_of_mk.assign(size_t(p.mk[0]) + 1, -1);
    set.motion_of_mk[p.mk[0]] = 0;  // the tank's boundary mk
  }
  CpuBackend b;
  b.setup(set);
  b.upload(p);
  b.build_neighbours();
  b.boundary_correction(Stage::Predictor, &ms, moving ? 1 : 0);

  const PhysicsParams& pp = set.physics;
  const double period = s.length;
  MdbcNewParams<float> np;
  np.rho0 = pp.rho0;
  np.c0 = pp.c0;
  np.dp = pp.dp;
  np.gravity = pp.gravity;
  np.no_slip = slip != SlipMode::FreeSlip;
  int checked = 0, far_ghosts = 0, wrapped = 0, dbc = 0;
  for (size_t i = 0; i < b.size(); ++i) {
    if (b.types()[i] == uint8_t(ParticleType::Fluid)) continue;
    const Vec3f n = b.normals()[i];
    if (n.x == 0.f && n.z == 0.f) {
      EXPECT_EQ(b.boundmodes()[i], kBoundModeDbc);
      ++dbc;
      continue;
    }
    const Vec3d xg = b.positions()[i] + Vec3d(n) * 2.0;
    far_ghosts += norm(xg - b.positions()[i]) > 2 * h;
    MdbcGhostSums<2, double> sums;
    bool crossed = false;
    for (size_t j = 0; j < b.size(); ++j) {
      if (b.types()[j] != uint8_t(ParticleType::Fluid)) continue;
      Vec3d d = xg - b.positions()[j];
      const double img = period * std::round(d.x / period);
      crossed |= img != 0 && d.x * d.x + d.z * d.z >= 4 * h * h && (d.x - img) * (d.x - img) + d.z * d.z < 4 * h * h;
      d.x -= img;
      sums.add_neighbour<KernelType::Wendland, float>(pp.kc, Vec3f(d), pp.mass_fluid, b.densities()[j], b.velocities()[j]);
    }
    wrapped += crossed;
    float rho_ref;
    uint8_t mode_ref;
    if (model == BoundModel::MdbcVelZero) {
      const MdbcOriginalResult<float> r = mdbc_original(sums, n, pp.rho0, pp.dp);
      rho_ref = r.rho;
      mode_ref = uint8_t(1 + int(r.branch));
    } else {
      const Vec3f accel = moving ? Vec3f(ms.acc) : Vec3f{};
      const MdbcNewResult<float> r = mdbc_new(sums, n, b.velocities()[i], accel, np);
      rho_ref = r.rho;
      mode_ref = uint8_t(1 + int(r.branch));
      EXPECT_NEAR(b.tangential_velocities()[i].x, r.tangential.x, 1e-5f) << "particle " << i;
      EXPECT_NEAR(b.tangential_velocities()[i].z, r.tangential.z, 1e-5f) << "particle " << i;
    }
    EXPECT_EQ(b.boundmodes()[i], mode_ref) << "particle " << i;
    EXPECT_NEAR(b.densities()[i], rho_ref, 1e-5 * rho_ref) << "particle " << i;
    ++checked;
  }
  std::printf("checked %d boundary particles (%d ghosts beyond 2h of their particle, %d with neighbours only "
              "through the period), %d without a normal\n", checked, far_ghosts, wrapped, dbc);
  EXPECT_GT(far_ghosts, 10);
  EXPECT_GT(wrapped, 0);
  EXPECT_GT(dbc, 0);
}

TEST(MdbcPass, NewMdbcMatchesBruteForceWithPeriodicGhosts) { run_case(BoundModel::MdbcNew, SlipMode::NoSlip); }
TEST(MdbcPass, FreeSlipMatchesBruteForce) { run_case(BoundModel::MdbcNew, SlipMode::FreeSlip); }
// Pressure cloning with the wall's acceleration from its motion, mirrored velocity about U.
TEST(MdbcPass, MovingWallUsesItsMotionAcceleration) { run_case(BoundModel::MdbcNew, SlipMode::NoSlip, true); }
TEST(MdbcPass, OriginalMdbcMatchesBruteForce) { run_case(BoundModel::MdbcVelZero, SlipMode::VelZero); }

}  // namespace
}  // namespace sph::test

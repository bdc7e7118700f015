// A moving wall without normals in a new-mDBC run (mixed walls): its particles stay DBC, so the
// fluid's viscous term must see the wall's velocity as the motion sets it each step, not the
// velocity they were uploaded with. The start-up Couette flow with its sliding plate's normals
// removed: near that plate, before anything from the fixed plate arrives (the diffusion length
// sqrt(nu t) is 2.5 dp at t = 0.1 s, the gap 25 dp), the rows move as in the all-DBC run, where
// the plate is DBC too. With the upload-time velocity (0) in the viscous term they stay at rest.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "backend_steps.h"
#include "channel_builder.h"

namespace sph::test {
namespace {

// Mean x velocity of the fluid rows k = 0, 1, 2 below the moving plate (from the top).
std::vector<double> top_rows(const ParticleArrays& p, double dp) {
  std::map<long, std::pair<double, int>> rows;
  for (size_t i = 0; i < p.size(); ++i)
    if (p.type[i] == uint8_t(ParticleType::Fluid)) {
      auto& r = rows[std::lround(p.pos[i].z / dp - 0.5)];
      r.first += p.vel[i].x;
      ++r.second;
    }
  std::vector<double> v;
  for (auto it = rows.rbegin(); it != rows.rend() && v.size() < 3; ++it) v.push_back(it->second.first / it->second.second);
  return v;
}

TEST(MovingDbcWall, InANewMdbcRunDragsTheFluidAsInADbcRun) {
  const int steps = 90;  // t = 0.1 s
  BuiltCase mixed = build_couette(25, SlipMode::NoSlip, 1.0, 1.0);
  for (size_t i = 0; i < mixed.particles.size(); ++i)
    if (mixed.particles.type[i] == uint8_t(ParticleType::Moving)) mixed.particles.normal[i] = Vec3f{};
  BuiltCase dbc = build_couette(25, SlipMode::NoSlip, 1.0, 1.0);
  dbc.cd.parameters.boundary = BoundaryMethod::DBC;
  auto a = make_cpu_backend(), b = make_cpu_backend();
  const SteppedRun rm = run_steps(*a, mixed.cd, mixed.particles, steps);
  const SteppedRun rd = run_steps(*b, dbc.cd, dbc.particles, steps);
  const double dp = mixed.cd.constants.dp;
  const std::vector<double> vm = top_rows(rm.particles, dp), vd = top_rows(rd.particles, dp);
  ASSERT_EQ(vm.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    std::printf("row %d below the plate at t = %.3f s: %.4f U (new mDBC run, DBC plate), %.4f U (DBC run)\n", k,
                rm.time, vm[k] / kCouetteU, vd[k] / kCouetteU);
    // The plate drags its rows (the first to over a third of U by now) ...
    EXPECT_GT(vd[k], 0.1 * kCouetteU);
    // ... as much as in the DBC run: 2 % of U, the sound the other plate's model sends across
    // (c0 = U 100 crosses the gap in 0.1 s); at rest, the difference is the rows' whole speed.
    EXPECT_NEAR(vm[k], vd[k], 0.02 * kCouetteU);
  }
}

}  // namespace
}  // namespace sph::test

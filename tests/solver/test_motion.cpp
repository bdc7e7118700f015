// Motions: the piston stroke against the worked values of reference_piston_wavemaker.md (Biesel transfer
// function); velocities and accelerations of every motion against finite differences of its
// position; the per-step rigid increments reproduce the absolute motion; moving DBC walls in a
// run follow their motion; a wall sliding along a periodic axis stays in the period.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "solver/physics/motion.h"
#include "solver/run/motion_driver.h"
#include "solver/run/output.h"
#include "solver/run/simulation.h"
#include "channel_builder.h"
#include "tank_builder.h"

namespace sph::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(Piston, StrokeMatchesWorkedValues) {
  // examples/02_wave_tank/reference_piston_wavemaker.md, g = 9.81: d, T, H -> kd, L, H/S, S.
  struct Row {
    double d, T, H, kd, L, hs, S;
  };
  const Row rows[] = {{0.66, 1.0, 0.05, 2.681, 1.547, 1.8864, 0.02651},
                      {0.50, 1.2, 0.04, 1.534, 2.048, 1.4168, 0.02823},
                      {1.00, 2.0, 0.10, 1.205, 5.215, 1.1626, 0.08601},
                      {0.40, 2.0, 0.05, 0.680, 3.695, 0.6772, 0.07383}};
  for (const Row& r : rows) {
    const double k = piston_wavenumber(r.d, r.T, 9.81);
    EXPECT_NEAR(k * r.d, r.kd, 6e-4) << "d = " << r.d;
    EXPECT_NEAR(2 * kPi / k, r.L, 6e-4) << "d = " << r.d;
    EXPECT_NEAR(piston_height_over_stroke(k, r.d), r.hs, 6e-5) << "d = " << r.d;
    EXPECT_NEAR(piston_stroke(r.H, k, r.d), r.S, 6e-6) << "d = " << r.d;
    // The dispersion relation itself.
    const double w = 2 * kPi / r.T;
    EXPECT_NEAR(w * w, 9.81 * k * std::tanh(k * r.d), 1e-12 * w * w);
  }
}

TEST(Piston, PaddleAmplitudeIsHalfTheStrokeAfterTheRamp) {
  MotionParams m;
  m.type = MotionType::Piston;
  m.depth = 0.66;
  m.wave_period = 1.0;
  m.wave_height = 0.05;
  m.ramp_time = 2.0;
  double lo = 1e9, hi = -1e9;
  for (double t = 3.0; t < 4.0; t += 1e-4) {
    const MotionSample s = motion_sample(m, t);
    lo = std::min(lo, s.disp.x);
    hi = std::max(hi, s.disp.x);
  }
  EXPECT_NEAR(hi - lo, 0.02651, 5e-5);  // full stroke S of the first row
  EXPECT_EQ(motion_sample(m, 0.0).disp.x, 0.0);
}

// v = dx/dt and a = dv/dt by central differences at several times, for each motion kind.
void check_derivatives(const MotionParams& m, double t0, double t1) {
  const double e = 1e-5;
  for (double t = t0; t < t1; t += (t1 - t0) / 37) {
    const MotionSample a = motion_sample(m, t - e), b = motion_sample(m, t + e), s = motion_sample(m, t);
    if (s.rotation) {
      const double scale = std::fabs(s.ang_vel) + 1;
      EXPECT_NEAR(s.ang_vel, (b.angle - a.angle) / (2 * e), 1e-6 * scale) << "t = " << t;
      EXPECT_NEAR(s.ang_acc, (b.ang_vel - a.ang_vel) / (2 * e), 1e-4 * (std::fabs(s.ang_acc) + 1)) << "t = " << t;
    } else {
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(s.vel[c], (b.disp[c] - a.disp[c]) / (2 * e), 1e-7 * (std::fabs(s.vel[c]) + 1)) << "t = " << t;
        EXPECT_NEAR(s.acc[c], (b.vel[c] - a.vel[c]) / (2 * e), 1e-4 * (std::fabs(s.acc[c]) + 1)) << "t = " << t;
      }
    }
  }
}

TEST(Motion, SinusoidalVelocityAndAccelerationAreDerivatives) {
  MotionParams rs;
  rs.type = MotionType::RectSinu;
  rs.start = 0.1;
  rs.ampl = {0.02, 0.01, 0.03};
  rs.freq = {1.3, 0.7, 2.1};
  rs.phase = {0.4, 0, 1.1};
  check_derivatives(rs, 0.2, 2.0);
  EXPECT_EQ(motion_sample(rs, 0.1).disp, Vec3d{});  // relative to the drawn position at start

  MotionParams rot;
  rot.type = MotionType::RotSinu;
  rot.axis_p1 = {0.5, 0, 0.2};
  rot.axis_p2 = {0.5, 1, 0.2};
  rot.rot_ampl_deg = 4;
  rot.rot_freq = 0.8;
  rot.rot_phase = 0.3;
  check_derivatives(rot, 0.05, 2.0);

  MotionParams pis;
  pis.type = MotionType::Piston;
  pis.depth = 0.5;
  pis.wave_period = 1.2;
  pis.wave_height = 0.04;
  pis.ramp_time = 1.5;
  pis.second_order = true;
  check_derivatives(pis, 0.05, 3.0);  // through the ramp and after it

  MotionParams rect;
  rect.type = MotionType::Rect;
  rect.start = 0.2;
  rect.duration = 1.0;
  rect.velocity = {0.3, 0, -0.1};
  check_derivatives(rect, 0.3, 1.1);
  EXPECT_NEAR(motion_sample(rect, 5.0).disp.x, 0.3, 1e-15);  // stops after its duration
  EXPECT_EQ(motion_sample(rect, 5.0).vel.x, 0.0);
}

TEST(Motion, RotationFromTableInterpolatesLinearly) {
  const double tt[] = {0, 0.5, 1.0, 2.0}, aa[] = {10, 20, 15, 15};
  MotionParams m;
  m.type = MotionType::RotFile;
  m.axis_p1 = {0, 0, 0};
  m.axis_p2 = {0, -1, 0};
  m.table_time = tt;
  m.table_angle_deg = aa;
  m.table_size = 4;
  const double deg = kPi / 180;
  EXPECT_NEAR(motion_sample(m, 0.25).angle, 5 * deg, 1e-14);
  EXPECT_NEAR(motion_sample(m, 0.75).angle, 7.5 * deg, 1e-14);
  EXPECT_NEAR(motion_sample(m, 0.75).ang_vel, -10 * deg, 1e-12);
  EXPECT_NEAR(motion_sample(m, 3.0).angle, 5 * deg, 1e-14);
}

TEST(Motion, StepIncrementsReproduceTheAbsoluteMotion) {
  CaseDescription cd;
  Motion mo;
  mo.mkbound = 0;
  MotionSegment rot;
  rot.kind = MotionKind::RotSinu;
  rot.axis_p1 = {0.5, 0, 0.2};
  rot.axis_p2 = {0.5, 1, 0.2};
  rot.rot_ampl_deg = 10;
  rot.rot_freq = 0.5;
  MotionSegment sin;
  sin.kind = MotionKind::RectSinu;
  sin.ampl = {0.05, 0, 0};
  sin.freq = {0.9, 0, 0};
  mo.segments = {rot};
  cd.motions = {mo, Motion{1, {sin}}};
  MotionDriver drv(cd);
  Vec3d x{0.9, 0, 0.4}, y{0.1, 0, 0.3};
  const Vec3d x0 = x, y0 = y;
  double t = 0;
  const double dt = 1.3e-3;
  for (int k = 0; k < 1000; ++k) {
    const auto& st = drv.steps(t, t + dt);
    const Vec3d xn = motion_apply(st[0], x);
    const Vec3d v = motion_velocity(st[0], xn);
    // The point's velocity is the derivative of its path (central difference over the step).
    if (k > 0) {
      const Vec3d xp = motion_apply(drv.steps(t + dt, t + 2 * dt)[0], xn);
      const Vec3d fd = (xp - x) / (2 * dt);
      EXPECT_NEAR(v.x, fd.x, 2e-5);
      EXPECT_NEAR(v.z, fd.z, 2e-5);
    }
    x = xn;
    y = motion_apply(drv.steps(t, t + dt)[1], y);
    t += dt;
  }
  const double ang = 10 * kPi / 180 * std::sin(2 * kPi * 0.5 * t);
  const Vec3d ref = rotate_about(x0, rot.axis_p1, {0, 1, 0}, ang);
  EXPECT_NEAR(x.x, ref.x, 1e-12);
  EXPECT_NEAR(x.z, ref.z, 1e-12);
  EXPECT_NEAR(y.x, y0.x + 0.05 * std::sin(2 * kPi * 0.9 * t), 1e-12);
}

TEST(Motion, MovingWallFollowsPistonInARun) {
  TankSpec s;
  s.dp = 0.02;
  s.length = 0.6;
  s.height = 0.4;
  s.fluid_length = 0.6;
  s.fluid_height = 0.3;
  BuiltCase bc = build_tank(s, [](CaseDescription& cd) {
    cd.parameters.time_max = 0.05;
    cd.parameters.time_out = 0.05;
  });
  // The left wall (x < 0, above the floor layers) becomes a piston.
  ParticleArrays& p = bc.particles;
  ParticleArrays moved, rest;
  auto take = [](ParticleArrays& dst, const ParticleArrays& src, size_t i, uint8_t type, uint16_t mk) {
    dst.id.push_back(0);
    dst.pos.push_back(src.pos[i]);
    dst.vel.push_back(src.vel[i]);
    dst.rho.push_back(src.rho[i]);
    dst.type.push_back(type);
    dst.mk.push_back(mk);
  };
  for (size_t i = 0; i < p.size(); ++i) {
    const bool wall = p.type[i] == uint8_t(ParticleType::Fixed) && p.pos[i].x < 0 && p.pos[i].z > 0;
    if (wall) take(moved, p, i, uint8_t(ParticleType::Moving), 12);
    else take(rest, p, i, p.type[i], p.mk[i]);
  }
  ParticleArrays all;
  const size_t nfixed = std::count(rest.type.begin(), rest.type.end(), uint8_t(ParticleType::Fixed));
  for (size_t i = 0; i < nfixed; ++i) take(all, rest, i, rest.type[i], rest.mk[i]);
  for (size_t i = 0; i < moved.size(); ++i) take(all, moved, i, moved.type[i], moved.mk[i]);
  for (size_t i = nfixed; i < rest.size(); ++i) take(all, rest, i, rest.type[i], rest.mk[i]);
  for (size_t i = 0; i < all.size(); ++i) all.id[i] = uint32_t(i);
  bc.particles = all;
  CaseDescription& cd = bc.cd;
  cd.mk_blocks[0].count = nfixed;
  MkBlock mb;
  mb.mk = 12;
  mb.type = ParticleType::Moving;
  mb.local = 1;
  mb.begin = nfixed;
  mb.count = moved.size();
  mb.motion = 0;
  cd.mk_blocks.insert(cd.mk_blocks.begin() + 1, mb);
  cd.mk_blocks[2].begin = nfixed + moved.size();
  MotionSegment pis;
  pis.kind = MotionKind::Piston;
  pis.depth = 0.3;
  pis.wave_height = 0.03;
  pis.wave_period = 0.8;
  pis.ramp_time = 0;
  pis.wave_phase = 0;
  cd.motions = {Motion{1, {pis}}};

  RunOptions o = quiet_cpu_run(bc, "moving_wall", "piston");
  const RunSummary sum = run_simulation(o);
  const ParticleFile f = read_particle_file(snapshot_path(o.out_dir, sum.last_part));
  const MotionSample ref = motion_sample(MotionDriver::to_params(pis, 9.81), f.info.time);
  ASSERT_GT(std::fabs(ref.disp.x), 1e-3);
  size_t checked = 0;
  for (size_t i = 0; i < f.particles.size(); ++i) {
    if (f.particles.type[i] != uint8_t(ParticleType::Moving)) continue;
    const Vec3d x0 = all.pos[f.particles.id[i]];
    EXPECT_NEAR(f.particles.pos[i].x - x0.x, ref.disp.x, 1e-9);
    EXPECT_NEAR(f.particles.pos[i].z, x0.z, 1e-12);
    EXPECT_NEAR(f.particles.vel[i].x, ref.vel.x, 1e-6);
    ++checked;
  }
  EXPECT_EQ(checked, moved.size());
  EXPECT_EQ(sum.excluded, 0u);
}

// The Couette channel's upper plate slides along x (periodic) at U: after it has moved 1.25 dp
// its last column has crossed x = L. Every moving particle must be back inside [0, L) at
// x0 + U t wrapped (the CPU backend once left them outside, clamped into the edge cells, where
// the fluid in the interior cells no longer saw them: tests/mdbc_e2e's Couette then read 6 %).
TEST(Motion, WallSlidingAlongAPeriodStaysInIt) {
  const double dp = kCouetteGap / 25, tmax = 1.25 * dp / kCouetteU;
  const BuiltCase bc = build_couette(25, SlipMode::NoSlip, tmax, tmax);
  RunOptions o = quiet_cpu_run(bc, "sliding_wall", "couette");
  const RunSummary sum = run_simulation(o);
  const ParticleFile f = read_particle_file(snapshot_path(o.out_dir, sum.last_part));
  const double L = bc.cd.parameters.domain_max.x - bc.cd.parameters.domain_min.x, t = f.info.time;
  size_t checked = 0, crossed = 0;
  for (size_t i = 0; i < f.particles.size(); ++i) {
    if (f.particles.type[i] != uint8_t(ParticleType::Moving)) continue;
    const double x = f.particles.pos[i].x, x0 = bc.particles.pos[f.particles.id[i]].x;
    EXPECT_GE(x, 0.0);
    EXPECT_LT(x, L);
    const double unwrapped = x0 + kCouetteU * t;
    crossed += unwrapped >= L;
    EXPECT_NEAR(x, unwrapped >= L ? unwrapped - L : unwrapped, 1e-9 * L);
    ++checked;
  }
  EXPECT_EQ(checked, size_t(3 * 10));  // 3 layers of the 10 columns of the period
  EXPECT_EQ(crossed, size_t(3));       // the last column
  EXPECT_EQ(sum.excluded, 0u);
}

}  // namespace
}  // namespace sph::test

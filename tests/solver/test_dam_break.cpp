// 2D dam break on a dry bed (Martin & Moyce 1952, Phil. Trans. R. Soc. A 244: 312-324):
// a water column of width a and height 2a, 50 particles across, DBC walls. The surge front
// Z = x_front/a against T = n t sqrt(g/a), n = sqrt(2): within 15% RMS over the data with
// Z = 1..3.5, and its least-squares speed dZ/dT over T = 1.5..3.3 within 10% of the data's.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "solver/run/output.h"
#include "solver/run/simulation.h"
#include "tank_builder.h"

namespace sph::test {
namespace {

struct Point {
  double T, Z;
};
// Martin & Moyce (1952), n^2 = 2: surge front.
const Point kData[] = {{0.41, 1.11}, {0.84, 1.22}, {1.19, 1.44}, {1.43, 1.67}, {1.63, 1.89},
                       {1.83, 2.11}, {1.98, 2.33}, {2.20, 2.56}, {2.32, 2.78}, {2.51, 3.00},
                       {2.65, 3.22}, {2.83, 3.44}, {2.98, 3.67}, {3.11, 3.89}, {3.33, 4.11}};

double slope(const std::vector<double>& x, const std::vector<double>& y) {
  double mx = 0, my = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= double(x.size());
  my /= double(x.size());
  double sxy = 0, sxx = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
  }
  return sxy / sxx;
}

TEST(DamBreak, SurgeFrontFollowsMartinMoyce) {
  const double a = 0.1, g = 9.81;
  const double tscale = std::sqrt(2.0) * std::sqrt(g / a);  // T = tscale * t
  TankSpec s;
  s.dim = 2;
  s.dp = a / 50;
  s.length = 5 * a;
  s.height = 2.4 * a;
  s.fluid_length = a;
  s.fluid_height = 2 * a;
  s.domain_top = 4 * a;
  BuiltCase bc = build_tank(s, [&](CaseDescription& cd) {
    // Verlet (VerletSteps 40): one interaction per step, half the cost of Symplectic, which
    // keeps the test within a minute on CI's 2 cores.
    cd.parameters.step_algorithm = StepAlgorithm::Verlet;
    cd.parameters.verlet_steps = 40;
    cd.parameters.time_max = 3.15 / tscale;  // the last datum used is T = 3.11
    cd.parameters.time_out = 0.05 / tscale;
  });
  RunOptions o = quiet_cpu_run(bc, "dam_break", "dambreak");
  const RunSummary sum = run_simulation(o);
  std::printf("dam break: %zu particles, %llu steps, %.1f s wall, %.3g particle-steps/s, %llu excluded\n",
              bc.particles.size(), (unsigned long long)sum.steps, sum.wall_time, sum.particle_steps_per_s,
              (unsigned long long)sum.excluded);

  // Front position of every snapshot: the largest x of the fluid, plus dp/2 (a particle's
  // extent), so that Z = 1 at t = 0.
  std::vector<double> Ts, Zs;
  for (int part = 0; part <= sum.last_part; ++part) {
    const ParticleFile f = read_particle_file(snapshot_path(o.out_dir, part));
    double xmax = -1e9;
    for (size_t i = 0; i < f.particles.size(); ++i)
      if (f.particles.type[i] == uint8_t(ParticleType::Fluid)) xmax = std::max(xmax, f.particles.pos[i].x);
    Ts.push_back(f.info.time * tscale);
    Zs.push_back((xmax + 0.5 * s.dp) / a);
  }
  ASSERT_NEAR(Zs.front(), 1.0, 1e-9);
  auto z_at = [&](double T) {
    for (size_t k = 1; k < Ts.size(); ++k)
      if (Ts[k] >= T) return Zs[k - 1] + (Zs[k] - Zs[k - 1]) * (T - Ts[k - 1]) / (Ts[k] - Ts[k - 1]);
    ADD_FAILURE() << "the run ended before T = " << T;
    return 0.0;
  };
  double sum2 = 0, mean_rel = 0;
  int n = 0;
  std::vector<double> dT, dZ, sZ;
  for (const Point& p : kData) {
    if (p.T > Ts.back()) continue;  // beyond both comparison windows
    const double z = z_at(p.T);
    std::printf("  T = %.2f: Z data %.2f, SPH %.3f (%+.1f%%)\n", p.T, p.Z, z, 100 * (z / p.Z - 1));
    if (p.Z >= 1 && p.Z <= 3.5) {
      sum2 += (z / p.Z - 1) * (z / p.Z - 1);
      mean_rel += z / p.Z - 1;
      ++n;
    }
    if (p.T >= 1.5 && p.T <= 3.3) {
      dT.push_back(p.T);
      dZ.push_back(p.Z);
      sZ.push_back(z);
    }
  }
  const double rms = std::sqrt(sum2 / n);
  const double s_data = slope(dT, dZ), s_sph = slope(dT, sZ);
  std::printf("  front: RMS %.1f%% over %d points with Z in [1, 3.5] (mean %+.1f%%); dZ/dT over T = 1.5..3.3: "
              "data %.3f, SPH %.3f (%+.1f%%)\n",
              100 * rms, n, 100 * mean_rel / n, s_data, s_sph, 100 * (s_sph / s_data - 1));
  EXPECT_LT(rms, 0.15);
  EXPECT_LT(std::fabs(s_sph / s_data - 1), 0.10);
  EXPECT_EQ(sum.excluded, 0u);
}

}  // namespace
}  // namespace sph::test

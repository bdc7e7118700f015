// Periodic axes down to one kernel support (2h): the Poiseuille channel, uniform along x, gives
// the flow of a long channel (at least 6h) when its period is 2h, 3h or 10 dp (DualSPHysics users keep
// periodic channels short: the cost is in the length). A period under 4h has a particle meet
// two images of a neighbour; a wrong image sum (one image only, or a particle meeting its own
// image) changes the kernel sums by O(1) and the flow at once.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>
#include <unordered_map>

#include "backend_steps.h"
#include "channel_builder.h"

namespace sph::test {
namespace {

struct ShortPeriodCase {
  const char* name;
  int length_dp;
  double hdp;
  BoundaryMethod boundary;
};

// Mean x velocity of the fluid per lattice row (z), and the largest spread within a row.
struct RowProfile {
  std::map<long, double> mean;
  double spread = 0;
};

RowProfile row_profile(const ParticleArrays& p, double dp) {
  std::map<long, std::vector<double>> rows;
  for (size_t i = 0; i < p.size(); ++i)
    if (p.type[i] == uint8_t(ParticleType::Fluid)) rows[std::lround(p.pos[i].z / dp - 0.5)].push_back(p.vel[i].x);
  RowProfile r;
  for (auto& [k, v] : rows) {
    double s = 0, lo = v[0], hi = v[0];
    for (double x : v) s += x, lo = std::min(lo, x), hi = std::max(hi, x);
    r.mean[k] = s / double(v.size());
    r.spread = std::max(r.spread, hi - lo);
  }
  return r;
}

class ShortPeriod : public ::testing::TestWithParam<ShortPeriodCase> {};

TEST_P(ShortPeriod, SameFlowAsALongChannel) {
  const ShortPeriodCase c = GetParam();
  const int across = 16, steps = 300;
  auto build = [&](int length_dp) {
    BuiltCase bc = build_channel(across, SlipMode::NoSlip, 1.0, 1.0, {length_dp, c.hdp});
    bc.cd.parameters.boundary = c.boundary;
    return bc;
  };
  const BuiltCase longer = build(int(std::ceil(6 * c.hdp))), shorter = build(c.length_dp);
  const double dp = longer.cd.constants.dp, h = longer.cd.constants.h;
  ASSERT_LT(c.length_dp * dp, 6 * h + 1e-12) << "the case must be shorter than the old 3-support limit";
  auto a = make_cpu_backend(), b = make_cpu_backend();
  const SteppedRun ref = run_steps(*a, longer.cd, longer.particles, steps);
  const SteppedRun run = run_steps(*b, shorter.cd, shorter.particles, steps);
  const RowProfile pr = row_profile(ref.particles, dp), ps = row_profile(run.particles, dp);
  ASSERT_EQ(pr.mean.size(), size_t(across));
  ASSERT_EQ(ps.mean.size(), size_t(across));
  double vmax = 0, worst = 0;
  for (auto& [k, v] : pr.mean) {
    vmax = std::max(vmax, std::fabs(v));
    worst = std::max(worst, std::fabs(ps.mean.at(k) - v));
  }
  std::printf("%s: period %d dp = %.2f h, %d steps to t = %.3f s: centre %.4g m/s; |short - long| %.2e, "
              "row spread %.2e (short), %.2e (long), relative to the centre\n",
              c.name, c.length_dp, c.length_dp * dp / h, steps, run.time, vmax, worst / vmax, ps.spread / vmax,
              pr.spread / vmax);
  // The flow is established: the centre has reached a tenth of the steady v_max = F L^2 / (8 nu).
  EXPECT_GT(vmax, 0.1 * kChannelF * kChannelL * kChannelL / (8 * kChannelNu));
  // Both channels hold the same lattice and the same image sums; only the order of the float
  // sums differs. 1e-6 of the centre speed: 25 times the largest drift measured (4e-8 of it,
  // 300 float steps), and far below what one missing or extra image does (a kernel sum off by
  // W(r) ~ 0.1-1 of its value; dropping the repeated images of a 2h period moves the profile by
  // more than 1e-2).
  EXPECT_LT(worst, 1e-6 * vmax);
  EXPECT_LT(ps.spread, 1e-6 * vmax);
  EXPECT_NEAR(run.time, ref.time, 1e-6 * ref.time);
}

INSTANTIATE_TEST_SUITE_P(
    Periods, ShortPeriod,
    ::testing::Values(ShortPeriodCase{"2h, new mDBC", 4, 2.0, BoundaryMethod::MDBC},
                      ShortPeriodCase{"3h, new mDBC", 6, 2.0, BoundaryMethod::MDBC},
                      ShortPeriodCase{"10 dp (coefh 1.2), new mDBC", 10, 1.2 * std::sqrt(2.0), BoundaryMethod::MDBC},
                      ShortPeriodCase{"2h, DBC", 4, 2.0, BoundaryMethod::DBC}),
    [](const ::testing::TestParamInfo<ShortPeriodCase>& i) {
      return std::string(i.param.boundary == BoundaryMethod::DBC ? "Dbc" : "NewMdbc") + "Period" +
             std::to_string(i.param.length_dp) + "dp";
    });

// Periodic increments: the sheared 3D film with XPeriodicIncY = 3 dp flows as the plain periodic
// film twice as long whose second half holds the field moved by the increment (both are the same
// flow, channel_builder.h): particle by particle (matched by their starting lattice node), the
// same velocity and height after 200 steps, over which a quarter of the particles cross the seam.
class PeriodicIncrement : public ::testing::TestWithParam<bool> {};

TEST_P(PeriodicIncrement, SeamJoinsTheShiftedRows) {
  const bool new_mdbc = GetParam();
  const int steps = 200;
  const BuiltCase longer = build_film_3d(3, new_mdbc, true), shifted = build_film_3d(3, new_mdbc);
  const double dp = shifted.cd.constants.dp;
  auto a = make_cpu_backend(), b = make_cpu_backend();
  const SteppedRun ref = run_steps(*a, longer.cd, longer.particles, steps);
  const SteppedRun run = run_steps(*b, shifted.cd, shifted.particles, steps);
  // id -> starting lattice node, and the long film's final state by starting node.
  auto node = [&](const Vec3d& x) {
    return std::make_tuple(std::lround(x.x / dp - 0.5), std::lround(x.y / dp - 0.5), std::lround(x.z / dp - 0.5));
  };
  auto start_nodes = [&](const BuiltCase& c) {
    std::unordered_map<uint32_t, std::tuple<long, long, long>> m;
    for (size_t k = 0; k < c.particles.size(); ++k) m[c.particles.id[k]] = node(c.particles.pos[k]);
    return m;
  };
  const auto start_ref = start_nodes(longer), start_run = start_nodes(shifted);
  std::map<std::tuple<long, long, long>, size_t> ref_at;
  for (size_t k = 0; k < ref.particles.size(); ++k) ref_at[start_ref.at(ref.particles.id[k])] = k;
  double vtop = 0, dv = 0, dz = 0;
  size_t fluid = 0, crossed = 0;
  for (size_t k = 0; k < run.particles.size(); ++k) {
    if (run.particles.type[k] != uint8_t(ParticleType::Fluid)) continue;
    const size_t r = ref_at.at(start_run.at(run.particles.id[k]));
    ++fluid;
    vtop = std::max(vtop, double(norm(ref.particles.vel[r])));
    dv = std::max(dv, double(norm(run.particles.vel[k] - ref.particles.vel[r])));
    dz = std::max(dz, std::fabs(run.particles.pos[k].z - ref.particles.pos[r].z));
    if (ref.particles.pos[r].x >= 8 * dp) ++crossed;  // in the long film: past the short one's seam
  }
  std::printf("film (%s): %d steps to t = %.3f s, top %.4g m/s, %zu of %zu fluid particles crossed the seam; "
              "max |v_inc - v_long| %.2e of the top speed, |z_inc - z_long| %.2e dp\n",
              new_mdbc ? "new mDBC" : "DBC", steps, run.time, vtop, crossed, fluid, dv / vtop, dz / dp);
  EXPECT_GT(crossed, fluid / 4);
  // Float rounding only (the order of the sums differs), amplified by the free surface over 200
  // steps: 1e-4, 20 times the largest difference measured. Walking the seam without the
  // increment's shift gives more than 1e-2.
  EXPECT_LT(dv, 1e-4 * vtop);
  EXPECT_LT(dz, 1e-4 * dp);
}

INSTANTIATE_TEST_SUITE_P(WallModels, PeriodicIncrement, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& i) { return i.param ? "NewMdbc" : "Dbc"; });

}  // namespace
}  // namespace sph::test

// Similarity (issue 28 item 5): see README.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "similarity.h"
#include "tank_builder.h"

namespace sph::test {
namespace {

constexpr uint64_t kSteps = 300;
constexpr double kScales[] = {1.0, 0.1, 0.01};
constexpr double kEpsFloat = 0x1p-24;   // float: relative rounding to nearest (half an ulp is 2^-24)
constexpr double kEpsDouble = 0x1p-53;  // double
// gencase's positions x = s x_min + i (s dp) in double: per run s x_min and s dp as parsed, the
// product, the sum, and / s in the comparison, each a rounding of a number up to ~2 |x|max; the
// pair of runs: at most ~16 roundings of |x|max (measured: 0.1 of this).
constexpr double kGencasePosRoundings = 16;
// h (coefh sqrt(2 dp^2) or hdp dp) and c0 (given, or coefsound sqrt(|g| hswl) with hswl the
// fluid's height, a difference of positions) from scaled doubles: a few roundings each, 16 ulps.
constexpr double kConstantsUlps = 16;
// The solver's bounds: C N 2^-24 in the quantities' own scales (c0, rho0, dt), and for the
// positions in dp that integrated over the steps (README.md). C = 1/8: the clean runs need at
// most 0.031 at N = 300 (0.051 over N = 100 .. 1000), while an eta of 0.1 h + 1 um needs 0.20.
constexpr double kC = 1.0 / 8;

struct CaseSpec {
  const char* name;
  double U;  // velocity scale at s = 1 (and every s)
};
const CaseSpec kCases[] = {
    {"poiseuille", 0.1},            // v_max = F L^2 / (8 nu)
    {"couette", 0.1},               // the moving plate's U
    {"still_water", std::sqrt(9.81 * 0.5)},  // sqrt(g H), H = 0.5 m
};

// The three sizes of one case and wall model, run once per test process (ctest runs each test in
// its own process): gencase one after the other, then the three solves in parallel threads.
struct Runs {
  ScaledRun at[3];
  std::string error;
};

const Runs& runs_of(const CaseSpec& c, const WallModel& m) {
  static std::map<std::string, Runs> cache;
  const std::string key = std::string(c.name) + "_" + m.name;
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  Runs& r = cache[key];
  std::string dir[3];
  try {
    for (int k = 0; k < 3; ++k) {
      dir[k] = scratch_dir("similarity/" + key + "_" + std::to_string(k));
      r.at[k] = prepare_scaled(c.name, m, kScales[k], dir[k]);
    }
  } catch (const std::exception& e) {
    r.error = e.what();
    return r;
  }
  std::string errors[3];
  std::vector<std::thread> threads;
  for (int k = 0; k < 3; ++k)
    threads.emplace_back([&, k]() {
      try {
        solve_scaled(r.at[k], kSteps, dir[k]);
      } catch (const std::exception& e) {
        errors[k] = std::string("s = ") + std::to_string(kScales[k]) + ": " + e.what() + "\n";
      }
    });
  for (auto& t : threads) t.join();
  for (const auto& e : errors) r.error += e;
  return r;
}

class Similar : public ::testing::TestWithParam<std::tuple<int, int>> {};

TEST_P(Similar, SameDimensionlessResultAtEveryScale) {
  const CaseSpec& c = kCases[std::get<0>(GetParam())];
  const WallModel& m = wall_models()[std::get<1>(GetParam())];
  const Runs& runs = runs_of(c, m);
  ASSERT_TRUE(runs.error.empty()) << runs.error;
  const ScaledRun& ref = runs.at[0];
  EXPECT_EQ(ref.steps, kSteps);
  EXPECT_EQ(ref.excluded, 0u);
  for (int k = 1; k < 3; ++k) {
    const ScaledRun& r = runs.at[k];
    const Similarity d = compare(ref, r, c.U);
    // The solver's bounds (README.md): velocities (in c0), densities (in rho0) and the dt
    // sequence (relative) C N 2^-24; positions (in dp) that velocity bound integrated over the
    // steps, dt <= CFL h / c0: C CFL (h/dp) N^2/2 2^-24.
    const double n = double(ref.steps), cfl = ref.cd.constants.cflnumber, hdp = ref.cd.constants.h / ref.cd.constants.dp;
    const double lin = n * kEpsFloat, quad = cfl * hdp * n * n / 2 * kEpsFloat;
    std::printf("%-11s %-5s s=%-4g vmax/U %.3f | gencase: pos %.1e dp, n %.1e dp, rho %.1e | solve: pos %.2e dp, "
                "vel %.2e c0, rho %.2e rho0, dt %.2e, t %.2e | C: pos %.4f vel %.4f rho %.4f dt %.4f t %.4f\n",
                c.name, m.name, r.s, d.vmax_u, d.init_pos_dp, d.init_normal_dp, d.init_rho, d.pos_dp, d.vel_c0,
                d.rho, d.dt_rel, d.time_rel, d.pos_dp / quad, d.vel_c0 / lin, d.rho / lin, d.dt_rel / lin,
                d.time_rel / lin);
    ASSERT_TRUE(d.same_particles);
    EXPECT_EQ(r.steps, ref.steps);
    EXPECT_EQ(r.excluded, 0u);
    EXPECT_EQ(r.normals, ref.normals);
    // gencase (double, then float for the normals and densities): see README.md.
    EXPECT_LE(d.init_pos_dp, kGencasePosRoundings * kEpsDouble * d.x_max_dp);
    EXPECT_LE(d.init_normal_dp, 2 * kEpsFloat * d.n_max_dp);
    EXPECT_LE(d.init_rho, 2 * kEpsFloat);
    EXPECT_LE(d.c0_rel, kConstantsUlps * kEpsDouble);
    EXPECT_LE(d.h_rel, kConstantsUlps * kEpsDouble);
    EXPECT_LE(d.pos_dp, kC * quad);
    EXPECT_LE(d.vel_c0, kC * lin);
    EXPECT_LE(d.rho, kC * lin);
    EXPECT_LE(d.dt_rel, kC * lin);
    EXPECT_LE(d.time_rel, kC * lin);
    // Not an empty comparison: the fluid has moved.
    EXPECT_GT(d.vmax_u, 0.005);
  }
}

INSTANTIATE_TEST_SUITE_P(CasesAndWalls, Similar, ::testing::Combine(::testing::Range(0, 3), ::testing::Range(0, 3)),
                         [](const auto& info) {
                           return std::string(kCases[std::get<0>(info.param)].name) + "_" +
                                  wall_models()[std::get<1>(info.param)].name;
                         });

}  // namespace
}  // namespace sph::test

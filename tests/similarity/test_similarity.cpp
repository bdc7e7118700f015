// Similarity (issue 28 item 5): see README.md.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <string>
#include <cmath>
#include <cstdio>
#include <map>
#include <thread>

#include "similarity.h"
#include "tank_builder.h"

namespace sph::test {
namespace {

const uint64_t kSteps = std::getenv("SIM_STEPS") ? std::stoull(std::getenv("SIM_STEPS")) : 300;
constexpr double kScales[] = {1.0, 0.1, 0.01};
constexpr double kEpsFloat = 0x1p-24;   // float: relative rounding (round to nearest)
constexpr double kEpsDouble = 0x1p-53;  // double
// A particle position of gencase is s x_xml (one rounding) + i s dp (two), read back / s in the
// comparison (one more): four roundings of |x| in each run.
constexpr double kGencasePosRoundings = 8;
// The solver's bound: C N 2^-24 (README.md).
constexpr double kC = 1;

struct CaseSpec {
  const char* name;
  double U;  // velocity scale at s = 1 (and every s)
};
const CaseSpec kCases[] = {
    {"poiseuille", 0.1},            // v_max = F L^2 / (8 nu)
    {"couette", 0.1},               // the moving plate's U
    {"still_water", std::sqrt(9.81 * 0.5)},  // sqrt(g H), H = 0.5 m
};

struct AllRuns {
  std::map<std::string, ScaledRun> run;  // key: case/model/scale index
  std::string error;
};

std::string key(const std::string& c, const std::string& m, int k) { return c + "/" + m + "/" + std::to_string(k); }

const AllRuns& all_runs() {
  static const AllRuns runs = [] {
    AllRuns r;
    struct Job {
      std::string key, dir;
    };
    std::vector<Job> jobs;
    try {
      for (const CaseSpec& c : kCases)
        for (const WallModel& m : wall_models())
          for (int k = 0; k < 3; ++k) {
            const std::string kk = key(c.name, m.name, k);
            const std::string dir = scratch_dir("similarity/" + std::string(c.name) + "_" + m.name + "_" + std::to_string(k));
            r.run[kk] = prepare_scaled(c.name, m, kScales[k], dir);
            jobs.push_back({kk, dir});
          }
    } catch (const std::exception& e) {
      r.error = e.what();
      return r;
    }
    // The solve stages, two at a time (each on one thread).
    std::atomic<size_t> next{0};
    std::vector<std::string> errors(jobs.size());
    auto worker = [&]() {
      for (size_t j; (j = next++) < jobs.size();) {
        try {
          solve_scaled(r.run.at(jobs[j].key), kSteps, jobs[j].dir);
        } catch (const std::exception& e) {
          errors[j] = jobs[j].key + ": " + e.what();
        }
      }
    };
    std::thread t1(worker), t2(worker);
    t1.join();
    t2.join();
    for (const auto& e : errors)
      if (!e.empty()) r.error += e + "\n";
    return r;
  }();
  return runs;
}

class Similar : public ::testing::TestWithParam<std::tuple<int, int>> {};

TEST_P(Similar, SameDimensionlessResultAtEveryScale) {
  const AllRuns& runs = all_runs();
  ASSERT_TRUE(runs.error.empty()) << runs.error;
  const CaseSpec& c = kCases[std::get<0>(GetParam())];
  const WallModel& m = wall_models()[std::get<1>(GetParam())];
  const ScaledRun& ref = runs.run.at(key(c.name, m.name, 0));
  EXPECT_EQ(ref.steps, kSteps);
  EXPECT_EQ(ref.excluded, 0u);
  for (int k = 1; k < 3; ++k) {
    const ScaledRun& r = runs.run.at(key(c.name, m.name, k));
    const Similarity d = compare(ref, r, c.U);
    std::printf("%-11s %-5s s=%-4g steps %llu vmax/U %.3f | init pos %.2e dp, n %.2e dp, rho %.2e | pos %.2e dp, "
                "vel %.2e c0 (%.2e U), rho %.2e rho0, dt %.2e, t %.2e, c0 %.1e, h %.1e\n",
                c.name, m.name, r.s, (unsigned long long)r.steps, d.vmax_u, d.init_pos_dp, d.init_normal_dp,
                d.init_rho, d.pos_dp, d.vel_c0, d.vel_u, d.rho, d.dt_rel, d.time_rel, d.c0_rel, d.h_rel);
    ASSERT_TRUE(d.same_particles);
    EXPECT_EQ(r.steps, ref.steps);
    EXPECT_EQ(r.excluded, 0u);
    EXPECT_EQ(r.normals, ref.normals);
    // gencase (double, then float for the normals and densities): see README.md.
    EXPECT_LE(d.init_pos_dp, kGencasePosRoundings * kEpsDouble * d.x_max_dp);
    EXPECT_LE(d.init_normal_dp, 2 * kEpsFloat * d.n_max_dp);
    EXPECT_LE(d.init_rho, 2 * kEpsFloat);
    EXPECT_LE(d.c0_rel, 4 * kEpsDouble);
    EXPECT_LE(d.h_rel, 4 * kEpsDouble);
    // solve: C N 2^-24 in the quantities' own scales.
    const double bound = kC * double(ref.steps) * kEpsFloat;
    EXPECT_LE(d.pos_dp, bound);
    EXPECT_LE(d.vel_c0, bound);
    EXPECT_LE(d.rho, bound);
    EXPECT_LE(d.dt_rel, bound);
    EXPECT_LE(d.time_rel, bound);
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

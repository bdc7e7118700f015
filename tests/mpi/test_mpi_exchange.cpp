// The in-place exchange of several MPI ranks on the CPU (issue 27, docs/DESIGN.md section 7.8):
// each step moves only the migrants and the halo copies, falling back to the full exchange
// (download and upload of every owned particle) only for a step that rebalances. Checked here:
// the path taken, from solve's summary line "exchanges: N incremental, M full (R rebalancing); K
// particles migrated"; its result against the full exchange's (--mpi-full-exchange) and one rank's
// within the bound of mpi_runs.h (the two paths order the particles inside a cell differently:
// the in-place one keeps the particles that stay where they were and appends the arrivals, the
// full one concatenates what every rank sends, so each pair sum is a float sum in another order);
// and the ids over a long run with many migrations.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <string>

#include "mpi_runs.h"

namespace sph {
namespace {

using namespace mpi_test;
namespace fs = std::filesystem;

using MpiExchange = CpuRanksTest;

struct Exchanges {
  unsigned long long incremental = 0, full = 0, rebalancing = 0, migrated = 0;
  bool found = false;
};

// The summary line of OUT.log (a run without --quiet).
Exchanges exchanges_of(const std::string& out) {
  const std::string line = summary_line(out, "solve: exchanges: ");
  Exchanges e;
  e.found = std::sscanf(line.c_str(), "solve: exchanges: %llu incremental, %llu full (%llu rebalancing); %llu "
                                      "particles migrated",
                        &e.incremental, &e.full, &e.rebalancing, &e.migrated) == 4;
  if (!e.found) ADD_FAILURE() << out << ".log: cannot read '" << line << "'";
  return e;
}

// The 2D dam break on 1 rank, its reversed file on 1 rank, then on `ranks` ranks with `extra`
// both in place and with --mpi-full-exchange: both within the bound of one rank and of each
// other. Returns the exchanges of the in-place run and of the full one, and how many particles
// of the one-rank run ended on the other side of z = `cut` than they started.
struct Runs {
  Exchanges in_place, full;
  size_t crossed = 0;
  Difference paths;  // in place against full
};
Runs in_place_and_full(const std::string& name, int ranks, const std::string& extra, double cut = 0) {
  const std::string dir = work(name);
  const bench::TankCaseSpec s = tank2d(0.4);
  const std::string plain = make_case(dir, s, {}, false), reversed = make_case(dir, s, {}, true);
  EXPECT_EQ(solve(plain, dir + "/np1", 1), 0);
  EXPECT_EQ(solve(reversed, dir + "/rev", 1), 0);
  const std::string in_place = dir + "/in_place", full = dir + "/full";
  EXPECT_EQ(solve(plain, in_place, ranks, extra, kCpuRun, kSteps, false), 0) << in_place << ".log";
  EXPECT_EQ(solve(plain, full, ranks, extra + " --mpi-full-exchange", kCpuRun, kSteps, false), 0) << full << ".log";
  const ParticleFile one = last_part(dir + "/np1"), rev = last_part(dir + "/rev");
  const ParticleFile a = last_part(in_place), b = last_part(full);
  const Difference order = compare(rev.particles, one.particles);
  const Difference d_in_place = compare(a.particles, one.particles), d_full = compare(b.particles, one.particles);
  const Difference d_paths = compare(a.particles, b.particles);
  EXPECT_TRUE(d_in_place.same_ids && d_full.same_ids && d_paths.same_ids);
  std::printf("%s: %d ranks %s: max |dx| in place - 1 rank %.3g m, full - 1 rank %.3g m, in place - full %.3g m "
              "(%.2f, %.2f, %.2f of the reordering's %.3g m)\n",
              name.c_str(), ranks, extra.c_str(), d_in_place.dx, d_full.dx, d_paths.dx, d_in_place.dx / order.dx,
              d_full.dx / order.dx, d_paths.dx / order.dx, order.dx);
  expect_within_order(d_in_place, order, s.dp, "in place against 1 rank");
  expect_within_order(d_full, order, s.dp, "full exchange against 1 rank");
  expect_within_order(d_paths, order, s.dp, "in place against the full exchange");
  const ParticleFile initial = read_particle_file(plain + ".bin");
  std::map<uint32_t, double> z0;
  for (size_t i = 0; i < initial.particles.size(); ++i) z0[initial.particles.id[i]] = initial.particles.pos[i].z;
  size_t crossed = 0;
  for (size_t i = 0; i < one.particles.size(); ++i)
    crossed += (z0[one.particles.id[i]] < cut) != (one.particles.pos[i].z < cut);
  return {exchanges_of(in_place), exchanges_of(full), crossed, d_paths};
}

// Fixed cuts never rebalance (DESIGN 7.8): every step exchanges in place, or every step in full
// with --mpi-full-exchange. The slab axis is z (the column, 0.4 m x 0.5 m, is taller than long);
// the cut at z = 0.489 m, dp/20 below the column's top row, is crossed by that row as the column
// falls, so each of its particles migrates (at least once: a particle may cross back). Every
// migrant goes down to rank 0, which both paths append after the particles that stay there (the
// full path concatenates rank 0's own, then rank 1's): the same order, so the two runs must be
// bitwise equal, which also shows that the full path's fresh upload (accelerations, density
// rates and the previous state set anew) leaves no trace the in-place path lacks.
TEST_F(MpiExchange, InPlaceEqualsFullAtAFixedCut) {
  const double cut = 0.489;
  const auto [in_place, full, crossed, paths] = in_place_and_full("exchange_cut_2d", 2, "--slab-cuts 0.489", cut);
  EXPECT_EQ(paths.dx, 0.0);
  EXPECT_EQ(paths.dv, 0.0);
  EXPECT_EQ(paths.drho, 0.0);
  EXPECT_EQ(in_place.incremental, unsigned(kSteps));
  EXPECT_EQ(in_place.full, 0u);
  EXPECT_EQ(full.incremental, 0u);
  EXPECT_EQ(full.full, unsigned(kSteps));
  EXPECT_EQ(in_place.rebalancing + full.rebalancing, 0u);
  std::printf("exchange_cut_2d: %zu particles crossed z = %g m on 1 rank; migrated: %llu in place, %llu full\n",
              crossed, cut, in_place.migrated, full.migrated);
  EXPECT_GT(crossed, 0u);
  EXPECT_GE(in_place.migrated, crossed);
  EXPECT_GE(full.migrated, crossed);
}

// Balanced cuts on 4 ranks: the steps that rebalance (the column spreads) exchange in full, all
// the others in place.
TEST_F(MpiExchange, FullOnlyWhenRebalancing) {
  const auto [in_place, full, crossed, paths] = in_place_and_full("exchange_balanced_2d", 4, "");
  EXPECT_GE(in_place.rebalancing, 1u);
  EXPECT_EQ(in_place.full, in_place.rebalancing);
  EXPECT_EQ(in_place.incremental + in_place.full, unsigned(kSteps));
  EXPECT_EQ(full.full, unsigned(kSteps));
  EXPECT_GE(full.rebalancing, 1u);
  std::printf("exchange_balanced_2d: in place %llu incremental, %llu full (%llu rebalancing), %llu migrated; full "
              "path %llu rebalancing, %llu migrated\n",
              in_place.incremental, in_place.full, in_place.rebalancing, in_place.migrated, full.rebalancing,
              full.migrated);
}

// 2000 steps of the dam break on 2 balanced ranks (about 0.29 s: the surge reaches the far wall,
// particles cross the moving cut both ways, the cuts move): every snapshot holds each of the
// case's ids exactly once (nothing is excluded in this run).
TEST_F(MpiExchange, IdsConservedOverManyMigrations) {
  constexpr int kLongSteps = 2000;
  const std::string dir = work("exchange_long_2d");
  const std::string plain = make_case(dir, tank2d(0.4), {}, false);
  const std::string out = dir + "/np2";
  ASSERT_EQ(solve(plain, out, 2, "--tout 0.05", kCpuRun, kLongSteps, false), 0) << out << ".log";
  const ParticleFile initial = read_particle_file(plain + ".bin");
  const std::set<uint32_t> ids(initial.particles.id.begin(), initial.particles.id.end());
  ASSERT_EQ(ids.size(), initial.particles.size());
  int snapshots = 0;
  for (const auto& e : fs::directory_iterator(out)) {
    if (e.path().filename().string().rfind("Part_", 0) != 0) continue;
    const ParticleFile f = read_particle_file(e.path().string());
    EXPECT_EQ(f.info.excluded, 0u) << e.path();
    EXPECT_EQ(f.particles.size(), ids.size()) << e.path();
    EXPECT_EQ(std::set<uint32_t>(f.particles.id.begin(), f.particles.id.end()), ids) << e.path();
    ++snapshots;
  }
  EXPECT_GE(snapshots, 6);  // t = 0, 0.05, ..., 0.25 s and the final state
  const Exchanges ex = exchanges_of(out);
  EXPECT_EQ(ex.incremental + ex.full, unsigned(kLongSteps));
  EXPECT_EQ(ex.full, ex.rebalancing);
  EXPECT_GT(ex.migrated, 100u);  // 291 when measured
  std::printf("exchange_long_2d: %d snapshots, %llu incremental, %llu full (%llu rebalancing), %llu migrated\n",
              snapshots, ex.incremental, ex.full, ex.rebalancing, ex.migrated);
}

}  // namespace
}  // namespace sph

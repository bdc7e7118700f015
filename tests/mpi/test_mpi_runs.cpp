// Several MPI ranks against one on the CPU (issue 27, docs/DESIGN.md section 7.8): `mpirun -np N
// solve` for 200 steps of short 2D and 3D cases equals the one-rank run within float rounding, with
// the particle ids and count conserved across the migrations. The bound and its reference (the
// one-rank run of the reversed particle file): mpi_runs.h.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>

#include "mpi_runs.h"

namespace sph {
namespace {

using namespace mpi_test;
namespace fs = std::filesystem;

using MpiRanks = CpuRanksTest;

TEST_F(MpiRanks, StillWater2dDbc) { expect_ranks_match("still_water_2d_dbc", tank2d(1.0), {}, {2, 4}); }

// The third run fixes the rank boundary at z = 0.489 m, dp/20 below the column's top row (the slab
// axis is z: the column, 0.4 m x 0.5 m, is taller than long): the falling column carries that row
// across it (counted below), so its particles migrate, and every id must still arrive.
TEST_F(MpiRanks, DamBreak2dDbc) {
  const double cut = 0.489;
  const auto [initial, one] = expect_ranks_match("dam_break_2d_dbc", tank2d(0.4), {}, {2, 4, 2}, "",
                                                 {"", "", "--slab-cuts 0.489"});
  std::map<uint32_t, double> z0;
  for (size_t i = 0; i < initial.particles.size(); ++i) z0[initial.particles.id[i]] = initial.particles.pos[i].z;
  size_t crossed = 0;
  for (size_t i = 0; i < one.particles.size(); ++i)
    crossed += (z0[one.particles.id[i]] < cut) != (one.particles.pos[i].z < cut);
  std::printf("dam_break_2d_dbc: %zu particles crossed z = %g m (migrated in the third run)\n", crossed, cut);
  EXPECT_GT(crossed, 0u);
}

TEST_F(MpiRanks, DamBreak2dNewMdbc) { expect_ranks_match("dam_break_2d_mdbc", tank2d(0.4), {.mdbc = true}, {2, 4}); }

// Rank boundaries right at the walls' interfaces (x = 0 and x = 1 m) of the dam break, its column
// against the x = 0 wall: the wall particles with their normals on one side, their ghost nodes
// (x_b + 2 n_b, across the interface) and the fluid the ghost sums need on the other, so that
// fluid reaches the wall's rank only through the halo's ghost-node width (without it, 2h + h/2
// only, the 2-rank run's densities differ from the 1-rank ones by 24 times the reordering's
// difference, its positions not yet after 200 steps). Still water would not show it: its density is linear in z, which the first-order
// ghost-node fit reproduces from any subset of its neighbours.
TEST_F(MpiRanks, RankBoundaryAtMdbcWall) {
  expect_ranks_match("wall_cut_2d_mdbc", tank2d(0.4), {.mdbc = true}, {2, 4}, "", {"--slab-cuts 0", "--slab-cuts 0,0.2,1"});
}

TEST_F(MpiRanks, DamBreak3dNewMdbc) { expect_ranks_match("dam_break_3d_mdbc", tank3d(), {.mdbc = true}, {2, 4}); }

// 999.4 kg/m^3: the 1-rank run's lowest fluid density is 999.3 at step 66 and 998.6 at step 200
// (surface particles of the collapsing column; the initial lattice holds >= 1000.05).
constexpr double kExclusionRho = 999.4;

// RhopOutMin just under rho0: the collapsing column's surface particles fall below it during the
// run and are excluded on the rank that owns them, while halo copies of them sit on others; every
// rank must count the same exclusions (the snapshot's excluded count, excluded.csv's rows) and
// keep the same particles as one rank.
TEST_F(MpiRanks, ExclusionsCountedOverRanks) {
  const auto [initial, one] = expect_ranks_match("exclusions_2d", tank2d(0.4), {.rhop_out_min = kExclusionRho}, {2, 4});
  std::printf("exclusions_2d: %llu of %zu particles excluded on 1 rank\n", (unsigned long long)one.info.excluded,
              initial.particles.size());
  EXPECT_GT(one.info.excluded, 0u);
  EXPECT_EQ(one.info.excluded + one.particles.size(), initial.particles.size());
  for (const char* run : {"np2", "np4"}) {
    std::ifstream csv(std::string(SPH_MPI_WORK) + "/exclusions_2d/" + run + "/excluded.csv");
    size_t rows = 0;
    for (std::string line; std::getline(csv, line);) rows += !line.empty();
    EXPECT_EQ(rows, one.info.excluded + 1) << run << "/excluded.csv: the header and one row per exclusion";
  }
}

// Periodic along x, so the slabs cut along z (horizontal layers, halos above and below, the
// periodic wrap inside each rank), with the Verlet scheme (one interaction a step, no refresh).
TEST_F(MpiRanks, PeriodicXVerletCutAlongZ) {
  bench::TankCaseSpec s = tank2d(1.0);
  s.periodic_x = true;
  expect_ranks_match("periodic_x_verlet_2d", s, {.verlet = true}, {2, 4});
}
// A snapshot of one rank continued on two (every rank reads it and keeps its slab) equals the
// uninterrupted one-rank run within the same bound.
TEST_F(MpiRanks, RestartOnAnotherRankCount) {
  const std::string dir = work("restart_2d");
  const bench::TankCaseSpec s = tank2d(0.4);
  const std::string plain = make_case(dir, s, {}, false), reversed = make_case(dir, s, {}, true);
  ASSERT_EQ(solve(plain, dir + "/np1", 1), 0);
  ASSERT_EQ(solve(reversed, dir + "/rev", 1), 0);
  const std::string half = solve_exe() + " " + plain + " " + dir + "/half --device cpu --threads 1 "
                           "--quiet --steps " + std::to_string(kSteps / 2) + " > " + dir + "/half.log 2>&1";
  ASSERT_EQ(std::system(half.c_str()), 0);
  const ParticleFile mid = last_part(dir + "/half");
  ASSERT_EQ(mid.info.step, uint64_t(kSteps / 2));
  char snap[64];
  std::snprintf(snap, sizeof snap, "/half/Part_%04d", mid.info.part);
  const std::string cont = mpiexec() + " --oversubscribe -np 2 " + solve_exe() + " --restart " +
                           dir + snap + " " + dir + "/cont --device cpu --threads 1 --quiet --steps " +
                           std::to_string(kSteps / 2) + " > " + dir + "/cont.log 2>&1";
  ASSERT_EQ(std::system(cont.c_str()), 0) << dir << "/cont.log";
  const ParticleFile one = last_part(dir + "/np1"), rev = last_part(dir + "/rev"), two = last_part(dir + "/cont");
  EXPECT_EQ(two.info.step, uint64_t(kSteps));
  const Difference order = compare(rev.particles, one.particles), d = compare(two.particles, one.particles);
  EXPECT_TRUE(d.same_ids);
  std::printf("restart on 2 ranks at step %d: max |dx| = %.3g m (%.2f of the reordering's %.3g m)\n", kSteps / 2,
              d.dx, d.dx / order.dx, order.dx);
  EXPECT_LE(d.dx, kOrderFactor * order.dx + kFloorDp * s.dp);
}

// What is not supported on several ranks yet is refused, exit 1, the reason printed once (by rank
// 0; solver/main.cpp), before any step.
TEST_F(MpiRanks, RefusesWhatIsNotSupported) {
  const std::string dir = work("refusals");
  const std::string plain = make_case(dir, tank2d(0.4), {}, false);
  const std::string shifted = make_case(dir + "/shift", tank2d(0.4), {.shifting = 3}, false);
  bench::TankCaseSpec channel = tank2d(1.0);
  channel.periodic_x = true;
  const std::string incremented = make_case(dir + "/inc", channel, {.periodic_x_inc_z = 0.02}, false);
  const struct {
    std::string case_path, extra, message;
  } refused[] = {
      {plain, "--probe 0.5,0,0.2", "--probe: not supported on several MPI ranks yet"},
      {plain, "--slab-cuts 0.1,0.2", "--slab-cuts: expected 1 cuts for 2 ranks, got 2"},
      {shifted, "", "not supported yet: particle shifting (Shifting != 0)"},
      {incremented, "", "not supported yet: a periodic increment (XPeriodicIncZ) along the slab axis z"},
  };
  int k = 0;
  for (const auto& r : refused) {
    const std::string out = dir + "/out" + std::to_string(k++);
    EXPECT_NE(solve(r.case_path, out, 2, r.extra), 0) << r.extra;
    std::ifstream log(out + ".log");
    const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
    size_t count = 0;
    for (size_t at = text.find(r.message); at != std::string::npos; at = text.find(r.message, at + 1)) ++count;
    EXPECT_EQ(count, 1u) << out << ".log:\n" << text;
    EXPECT_FALSE(fs::exists(out + "/Part_0001.bin"));
  }
  // --slab-cuts means nothing on one rank.
  EXPECT_NE(solve(plain, dir + "/one", 1, "--slab-cuts 0.3"), 0);
}

}  // namespace
}  // namespace sph

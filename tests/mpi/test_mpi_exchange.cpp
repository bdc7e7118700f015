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
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <string>

#include "mpi_runs.h"
#include "solver/mpi/communicator.h"

namespace sph {
namespace {

using namespace mpi_test;
namespace fs = std::filesystem;

using MpiExchange = CpuRanksTest;

// Fixed cuts: the bitwise equality of the two paths (mpi_runs.h, expect_in_place_equals_full_at_cut).
TEST_F(MpiExchange, InPlaceEqualsFullAtAFixedCut) { expect_in_place_equals_full_at_cut("exchange_cut_2d", kCpuRun); }

// Balanced cuts on 4 ranks: the steps that rebalance (the column spreads) exchange in full, all
// the others in place.
TEST_F(MpiExchange, FullOnlyWhenRebalancing) {
  expect_full_only_when_rebalancing("exchange_balanced_2d", tank2d(0.4), {}, 4, kCpuRun);
}

// The halo lists kept from the upload, then an exchange once the drift calls for it: the 2D dam
// break on 2 balanced ranks for 400 steps keeps them until the collapsing column has moved its
// particles about h/2 along the cut's axis (one exchange in place at about step 200, 20 migrants
// when measured), and matches one rank within the reordering bound across it.
TEST_F(MpiExchange, KeptHaloListsThenAnExchangeMatchOneRank) {
  constexpr int kLonger = 400;
  const std::string dir = work("kept_then_exchanged_2d");
  const bench::TankCaseSpec s = tank2d(0.4);
  const std::string plain = make_case(dir, s, {}, false), reversed = make_case(dir, s, {}, true);
  ASSERT_EQ(solve(plain, dir + "/np1", 1, "", kCpuRun, kLonger, true), 0) << dir << "/np1.log";
  ASSERT_EQ(solve(reversed, dir + "/rev", 1, "", kCpuRun, kLonger, true), 0) << dir << "/rev.log";
  ASSERT_EQ(solve(plain, dir + "/np2", 2, "", kCpuRun, kLonger, false), 0) << dir << "/np2.log";
  const Exchanges ex = exchanges_of(dir + "/np2");
  EXPECT_EQ(ex.incremental + ex.full + ex.kept, unsigned(kLonger));
  EXPECT_GE(ex.incremental + ex.full, 1u);  // the drift brought an exchange (the upload's lists need none)
  EXPECT_GT(ex.kept, ex.incremental + ex.full);
  EXPECT_GT(ex.migrated, 0u);
  const ParticleFile one = last_part(dir + "/np1"), rev = last_part(dir + "/rev"), two = last_part(dir + "/np2");
  const Difference order = compare(rev.particles, one.particles), d = compare(two.particles, one.particles);
  EXPECT_TRUE(d.same_ids);
  std::printf("kept_then_exchanged_2d: %llu kept, %llu incremental, %llu full, %llu migrated; max |dx| 2 ranks - 1 "
              "rank %.3g m (%.2f of the reordering's)\n",
              ex.kept, ex.incremental, ex.full, ex.migrated, d.dx, order.dx > 0 ? d.dx / order.dx : 0.0);
  expect_within_order(d, order, s.dp, "2 ranks, the halo lists kept then exchanged");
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
  EXPECT_EQ(ex.incremental + ex.full + ex.kept, unsigned(kLongSteps));
  // The halo lists are kept over most steps, and the drift still brings exchanges (19 in place and 3
  // full, 1978 kept, when measured).
  EXPECT_GT(ex.kept, ex.incremental + ex.full);
  EXPECT_GT(ex.incremental, 0u);
  EXPECT_EQ(ex.full, ex.rebalancing);
  EXPECT_GT(ex.migrated, 100u);  // 291 when measured
  std::printf("exchange_long_2d: %d snapshots, %llu incremental, %llu full (%llu rebalancing), %llu kept, %llu "
              "migrated\n",
              snapshots, ex.incremental, ex.full, ex.rebalancing, ex.kept, ex.migrated);
}

}  // namespace
}  // namespace sph

namespace sph {
namespace {

// Counts and displacements travel as ints of elements (mpi::element_type): one beyond an int is
// refused with the exchange named, not wrapped into a negative count.
TEST(MpiCount, RefusesMoreElementsThanAnIntHolds) {
  const size_t most = size_t(std::numeric_limits<int>::max());
  EXPECT_EQ(mpi::mpi_count(most, "a gather"), std::numeric_limits<int>::max());
  try {
    mpi::mpi_count(most + 1, "a gather");
    ADD_FAILURE() << "no refusal";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("a gather of 2147483648 elements"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sph

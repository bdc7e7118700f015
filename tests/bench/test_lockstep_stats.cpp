// bench/lockstep_stats (the plain walk counted in warp lockstep, cells of 2h and of h) against the
// independent pair count of bench/neighbour_stats on the same tanks: with either cell size the
// lanes accept exactly the DBC pass's pairs, a body run serves at most 32 of them, a lockstep
// iteration at most 32 tests, and the lanes never test more candidates than the walk without
// the dry-row skip has.
#include <gtest/gtest.h>

#include "bench/lockstep_stats.h"
#include "bench/neighbour_stats.h"
#include "tests/bench/stats_tank.h"

namespace sph {
namespace {

TEST(LockstepStats, AcceptThePassPairsWithEitherCellSize) {
  test::for_each_stats_tank([](const bench::TankCase& bc, const bench::NeighbourStats& ns) {
    if (bc.cd.parameters.periodic_x || bc.cd.parameters.periodic_y) return;
    for (int m : {1, 2}) {
      SCOPED_TRACE(m);
      const bench::LockstepStats s = bench::count_lockstep(bc.cd, bc.particles, m);
      EXPECT_EQ(s.lane_pairs, ns.fluid_pairs + ns.bound_pairs);
      EXPECT_EQ(s.warps, (bc.particles.size() + 31) / 32);
      EXPECT_GE(32 * s.body_runs, s.lane_pairs);
      EXPECT_LE(s.body_runs, s.iterations);
      EXPECT_LE(s.lane_tests, 32 * s.iterations);
      if (m == 1) EXPECT_LE(s.lane_tests, ns.fluid_candidates + ns.bound_candidates);
    }
  });
}

}  // namespace
}  // namespace sph

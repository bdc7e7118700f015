// bench/cluster_stats (the DBC pass as 8 x 4 cluster pairs) against the independent pair count
// of bench/neighbour_stats on the same tank: the bounding-box list must hold every pair within
// 2h (the accepted lanes are the pass's pairs, exactly), each listed pair costs 32 tests, and a
// pair body serves at most 32 lanes.
#include <gtest/gtest.h>

#include "bench/cluster_stats.h"
#include "bench/neighbour_stats.h"
#include "tests/bench/stats_tank.h"

namespace sph {
namespace {

TEST(ClusterStats, ListEveryPairOnceAndBoundTheBodyRuns) {
  test::for_each_stats_tank([](const bench::TankCase& bc, const bench::NeighbourStats& ns) {
    const bench::ClusterStats cs = bench::count_cluster_pairs(bc.cd, bc.particles);
    EXPECT_EQ(cs.lane_pairs, ns.fluid_pairs + ns.bound_pairs);
    EXPECT_EQ(cs.tests, 32 * cs.listed_pairs);
    EXPECT_GE(32 * cs.body_runs, cs.lane_pairs);
    EXPECT_LE(cs.body_runs, cs.listed_pairs);
    EXPECT_GE(4 * cs.j_clusters, bc.particles.size());
    EXPECT_LT(cs.i_clusters, cs.j_clusters);
  });
}

}  // namespace
}  // namespace sph

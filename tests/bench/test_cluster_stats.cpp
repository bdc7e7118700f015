// bench/cluster_stats (the DBC pass as 8 x 4 cluster pairs) against the independent pair count
// of bench/neighbour_stats on the same tank: the bounding-box list must hold every pair within
// 2h (the accepted lanes are the pass's pairs, exactly), each listed pair costs 32 tests, and a
// pair body serves at most 32 lanes.
#include <gtest/gtest.h>

#include "bench/cluster_stats.h"
#include "bench/neighbour_stats.h"
#include "tests/solver/tank_builder.h"

namespace sph {
namespace {

TEST(ClusterStats, ListEveryPairOnceAndBoundTheBodyRuns) {
  for (int dim : {2, 3}) {
    test::TankSpec s;
    s.dim = dim;
    s.dp = 0.02;
    s.length = 0.6;
    s.width = dim == 3 ? 0.3 : 0.0;
    s.height = 0.4;
    s.fluid_length = 0.3;
    s.fluid_width = s.width;
    s.fluid_height = 0.25;
    const test::BuiltCase bc = test::build_tank(s);
    const bench::NeighbourStats ns = bench::count_neighbours(bc.cd, bc.particles);
    const bench::ClusterStats cs = bench::count_cluster_pairs(bc.cd, bc.particles);
    SCOPED_TRACE(dim);
    EXPECT_EQ(cs.lane_pairs, ns.fluid_pairs + ns.bound_pairs);
    EXPECT_EQ(cs.tests, 32 * cs.listed_pairs);
    EXPECT_GE(32 * cs.body_runs, cs.lane_pairs);
    EXPECT_LE(cs.body_runs, cs.listed_pairs);
    EXPECT_GE(4 * cs.j_clusters, bc.particles.size());
    EXPECT_LT(cs.i_clusters, cs.j_clusters);
  }
}

}  // namespace
}  // namespace sph

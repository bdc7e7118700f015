// bench/warp_stats (the pair-body runs per warp of the plain and tiled walks) against the
// independent pair count of bench/neighbour_stats on the same tank: the lanes' accepted pairs
// are the DBC pass's pairs (fluid i with any j, boundary i with fluid j), the plain walk's tests
// are its candidates, and a warp runs the body at least once per 32 accepted pairs, and neither
// the tiled walk nor a compacting one more often than the plain one.
#include <gtest/gtest.h>

#include "bench/neighbour_stats.h"
#include "bench/warp_stats.h"
#include "tests/bench/stats_tank.h"

namespace sph {
namespace {

TEST(WarpStats, AgreeWithTheNeighbourCountAndBoundEachOther) {
  test::for_each_stats_tank([](const bench::TankCase& bc, const bench::NeighbourStats& ns) {
    const bench::WarpStats ws = bench::count_warp_bodies(bc.cd, bc.particles);
    EXPECT_EQ(ws.lane_pairs, ns.fluid_pairs + ns.bound_pairs);
    EXPECT_EQ(ws.tests_plain, ns.fluid_candidates + ns.bound_candidates);
    EXPECT_EQ(ws.warps, (bc.particles.size() + 31) / 32);
    EXPECT_GT(ws.warps_one_row, ws.warps / 2);
    EXPECT_GE(32 * ws.body_runs_tiled, ws.lane_pairs);
    EXPECT_LE(ws.body_runs_tiled, ws.body_runs_plain);
    EXPECT_LE(ws.body_runs_tiled_flush4, ws.body_runs_tiled);
    EXPECT_GE(ws.body_runs_tiled_flush4, ws.body_runs_compacted);
    EXPECT_GE(32 * ws.body_runs_compacted, ws.lane_pairs);
    EXPECT_LE(ws.body_runs_compacted, ws.body_runs_plain);
    EXPECT_GE(ws.tests_tiled, ws.tests_plain);  // a one-row warp tests the union of its lanes' stencils
  });
}

}  // namespace
}  // namespace sph

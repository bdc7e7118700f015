#pragma once
// How often a warp runs the pair body in the DBC interaction pass, counted on the host for
// two schedules of the walk (the prediction for docs/PERFORMANCE.md's next step):
//  - plain (solver/cuda/neighbour_walk.cuh): the lanes of a warp that share a cell walk its
//    stencil in step, and the body runs for every candidate that any of them accepts; lanes in
//    different cells walk different stencils one after the other;
//  - tiled (a warp-cooperative walk): where the warp's particles share one row of cells, the
//    warp walks the union of their stencil rows in tiles of 32 candidates, and the body runs,
//    per tile, as often as the lane that accepted the most of them; elsewhere as plain (also
//    counted with each lane's accepted pairs queued over 4 tiles, then the body run);
//  - compacted (the bound of any schedule that queues each lane's pairs, v2/v5 of
//    docs/PERFORMANCE.md): as often as the warp's busiest lane has pairs.
// Warps are 32 consecutive particles of the cell-sorted order; a lane accepts j != i within 2h
// (a boundary lane fluid j only). If the body dominates the pass, the time goes as body runs.
#include <cstdint>
#include <ostream>

#include "common/case_description.h"
#include "common/particle_file.h"

namespace sph::bench {

struct WarpStats {
  uint64_t warps = 0, warps_one_row = 0;
  uint64_t lane_pairs = 0;        // accepted (lane, j) pairs
  uint64_t body_runs_plain = 0;   // body executions per warp, summed
  uint64_t body_runs_tiled = 0;
  uint64_t body_runs_tiled_flush4 = 0;  // tiled, the body run after every 4 tiles
  uint64_t body_runs_compacted = 0;
  uint64_t tests_plain = 0;       // distance tests, summed over lanes
  uint64_t tests_tiled = 0;
};

WarpStats count_warp_bodies(const CaseDescription& cd, const ParticleArrays& p);

// One "warp_<name> value" line per field.
void write_warp_stats(std::ostream& os, const WarpStats& s);

}  // namespace sph::bench

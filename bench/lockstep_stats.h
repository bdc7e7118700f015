#pragma once
// The DBC pass's plain walk counted in SIMT lockstep (host): the 32 lanes of a warp run the same
// loop nest over the stencil's rows, and within a row each lane walks its own contiguous range,
// so the warp iterates as long as its longest range and runs the body at every iteration where
// some lane accepts. Counted for cells of 2h (the stencil 3 x 3 rows of 3 cells, as now) and of
// h (5 x 5 rows of 5 cells): the prediction for smaller cells.
#include <cstdint>
#include <ostream>

#include "common/case_description.h"
#include "common/particle_file.h"

namespace sph::bench {

struct LockstepStats {
  int cells_per_support = 1;
  uint64_t warps = 0;
  uint64_t rows = 0;        // rows a warp walks (some lane's range not empty), summed over warps
  uint64_t iterations = 0;  // lockstep iterations: per row the longest lane range, summed
  uint64_t lane_tests = 0;  // distance tests, summed over lanes
  uint64_t body_runs = 0;   // iterations where some lane accepts
  uint64_t lane_pairs = 0;  // accepted (lane, j)
};

// cells_per_support: 1 (cells of 2h) or 2 (cells of h). Non-periodic cases only.
LockstepStats count_lockstep(const CaseDescription& cd, const ParticleArrays& p, int cells_per_support);

void write_lockstep_stats(std::ostream& os, const LockstepStats& s);

}  // namespace sph::bench

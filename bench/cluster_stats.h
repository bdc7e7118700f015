#pragma once
// How the DBC interaction pass would run as cluster pairs (GROMACS-style; not implemented on
// the GPU), counted on the host as the prediction for docs/PERFORMANCE.md:
//  - the particles of each cell (cell-sorted, as the GPU holds them) are ordered by a Morton
//    code of their position on a 4 x 4 (x 4) sub-grid of the cell and cut into j-clusters of 4
//    (the last of a cell may hold fewer); an i-cluster is two consecutive j-clusters of one cell;
//  - a warp takes one i-cluster against every j-cluster of the 3^dim cells around whose
//    bounding box comes within 2h of the i-cluster's box and of which one of the two holds
//    fluid: a listed cluster pair. Lane (a, b) tests i particle a against j particle b (32 tests
//    a listed pair, empty slots included), and the warp runs the pair body once where any lane
//    accepts (as in bench/warp_stats.h: j != i within 2h, a boundary i with fluid j only).
// Body runs are then directly comparable with bench/warp_stats.h's (one warp-wide pass each).
#include <cstdint>
#include <ostream>

#include "common/case_description.h"
#include "common/particle_file.h"

namespace sph::bench {

struct ClusterStats {
  uint64_t j_clusters = 0, i_clusters = 0;
  uint64_t listed_pairs = 0;  // cluster pairs whose boxes are within 2h (one side wet)
  uint64_t body_runs = 0;     // listed pairs with at least one accepted lane
  uint64_t lane_pairs = 0;    // accepted (i, j) pairs
  uint64_t tests = 0;         // 32 per listed pair
};

// Needs a case without periodic axes (the count does not wrap).
ClusterStats count_cluster_pairs(const CaseDescription& cd, const ParticleArrays& p);

// One "cluster_<name> value" line per field.
void write_cluster_stats(std::ostream& os, const ClusterStats& s);

}  // namespace sph::bench

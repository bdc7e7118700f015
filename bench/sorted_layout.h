#pragma once
// The particles of a case in the cell-sorted order the GPU interaction walks (host), for the
// schedule counts of bench/warp_stats.h and bench/cluster_stats.h.
#include <cstdint>
#include <vector>

#include "common/case_description.h"
#include "common/particle_file.h"
#include "solver/cpu/cell_list.h"

namespace sph::bench {

struct SortedLayout {
  CellGrid grid;
  CellList cells;
  std::vector<Vec3d> pos;      // sorted
  std::vector<uint8_t> fluid;  // sorted
  std::vector<int> cell;       // sorted
  double support2 = 0;
};

// Cells of 2h / reach over the case's domain (reach 1: the CPU's and the 2D GPU's; 2: the 3D
// GPU's), or of support / reach for another support (> 0: a neighbour list's 2h + skin); `who`
// names the caller in the error for a periodic axis shorter than the support.
SortedLayout sorted_layout(const CaseDescription& cd, const ParticleArrays& p, const char* who, int reach = 1,
                           double support = 0);

// The DBC pass's pairs: j != i within 2h, a boundary i with fluid j only.
inline bool dbc_pass_accepts(const SortedLayout& L, uint32_t i, uint32_t j, const Vec3d& dr) {
  return j != i && norm2(dr) < L.support2 && (L.fluid[i] || L.fluid[j]);
}

}  // namespace sph::bench

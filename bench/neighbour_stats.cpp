#include "neighbour_stats.h"

#include <limits>
#include <vector>

#include "common/error.h"
#include "solver/cpu/cell_list.h"

namespace sph::bench {

NeighbourStats count_neighbours(const CaseDescription& cd, const ParticleArrays& p) {
  const Parameters& par = cd.parameters;
  const double support = 2 * cd.constants.h, support2 = support * support;
  bool ok = true;
  const CellGrid grid =
      make_cell_grid(par.domain_min, par.domain_max, support, cd.constants.dim, par.periodic_x, par.periodic_y, ok);
  if (!ok) fail("count_neighbours: a periodic axis shorter than one kernel support");
  CellList cells;
  cells.build(grid, p.pos.data(), nullptr, p.size());
  const std::vector<uint32_t>& order = cells.order();
  const size_t n = order.size();
  std::vector<Vec3d> pos(n);
  std::vector<uint8_t> fluid(n);
  std::vector<Vec3f> normal(n);
  const bool has_normals = p.normal.size() == p.size();
  for (size_t k = 0; k < n; ++k) {
    pos[k] = p.pos[order[k]];
    fluid[k] = p.type[order[k]] == uint8_t(ParticleType::Fluid);
    if (has_normals) normal[k] = p.normal[order[k]];
  }
  // Every particle of the stencil reaches the callback (infinite support); the 2h test is ours.
  const double all = std::numeric_limits<double>::infinity();
  uint64_t fp = 0, ffp = 0, fc = 0, bp = 0, bpn = 0, bc = 0, bcn = 0, gp = 0, gc = 0, ng = 0;
  const long long nn = (long long)cells.active_count();
#pragma omp parallel for schedule(dynamic, 4096) reduction(+ : fp, ffp, fc, bp, bpn, bc, bcn, gp, gc, ng)
  for (long long q = 0; q < nn; ++q) {
    const uint32_t i = uint32_t(q);
    uint64_t cand = 0, pairs = 0, fluid_pairs = 0;
    cells.for_each_neighbour(pos[i], pos.data(), all, [&](uint32_t j, const Vec3d&, double r2) {
      ++cand;
      if (j == i || !(r2 < support2)) return;
      ++pairs;
      fluid_pairs += fluid[j];
    });
    if (fluid[i]) {
      fp += pairs;
      ffp += fluid_pairs;
      fc += cand;
      continue;
    }
    bp += fluid_pairs;
    bc += cand;
    const Vec3f& nb = normal[i];
    if (!(nb.x != 0.f || nb.y != 0.f || nb.z != 0.f)) {
      bpn += fluid_pairs;
      bcn += cand;
      continue;
    }
    ++ng;
    const Vec3d xg = pos[i] + Vec3d(nb) * 2.0;
    cells.for_each_neighbour(xg, pos.data(), all, [&](uint32_t j, const Vec3d&, double r2) {
      ++gc;
      if (r2 < support2 && fluid[j]) ++gp;
    });
  }
  NeighbourStats s;
  s.fluid_pairs = fp;
  s.fluid_fluid_pairs = ffp;
  s.fluid_candidates = fc;
  s.bound_pairs = bp;
  s.bound_pairs_no_normal = bpn;
  s.bound_candidates = bc;
  s.bound_candidates_no_normal = bcn;
  s.ghost_pairs = gp;
  s.ghost_candidates = gc;
  s.ghosts = ng;
  return s;
}

void write_stats(std::ostream& os, const NeighbourStats& s) {
  os << "fluid_pairs " << s.fluid_pairs << "\nfluid_fluid_pairs " << s.fluid_fluid_pairs << "\nfluid_candidates "
     << s.fluid_candidates << "\nbound_pairs " << s.bound_pairs << "\nbound_pairs_no_normal " << s.bound_pairs_no_normal
     << "\nbound_candidates " << s.bound_candidates << "\nbound_candidates_no_normal " << s.bound_candidates_no_normal
     << "\nghost_pairs " << s.ghost_pairs << "\nghost_candidates " << s.ghost_candidates << "\nghosts " << s.ghosts
     << "\n";
}

}  // namespace sph::bench

#include "sorted_layout.h"

#include "common/error.h"

namespace sph::bench {

SortedLayout sorted_layout(const CaseDescription& cd, const ParticleArrays& p, const char* who, int reach,
                           double support) {
  const Parameters& par = cd.parameters;
  if (!(support > 0)) support = 2 * cd.constants.h;
  bool ok = true;
  SortedLayout L;
  L.grid = make_cell_grid(par.domain_min, par.domain_max, support, cd.constants.dim, par.periodic_x, par.periodic_y, ok,
                          reach);
  if (!ok) fail(who, ": a periodic axis shorter than the support (", support, " m)");
  L.support2 = support * support;
  L.cells.build(L.grid, p.pos.data(), nullptr, p.size());
  const size_t n = L.cells.active_count();
  L.pos.resize(n);
  L.fluid.resize(n);
  L.cell.resize(n);
  for (size_t k = 0; k < n; ++k) {
    const uint32_t o = L.cells.order()[k];
    L.pos[k] = p.pos[o];
    L.fluid[k] = p.type[o] == uint8_t(ParticleType::Fluid);
    L.cell[k] = L.grid.cell_of(L.pos[k]);
  }
  return L;
}

}  // namespace sph::bench

#include "list_stats.h"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "common/error.h"
#include "solver/cpu/cell_list.h"

namespace sph::bench {

ListStats count_list_entries(const CaseDescription& cd, const ParticleArrays& p, double skin) {
  const Parameters& par = cd.parameters;
  const double support = 2 * cd.constants.h, radius = support * (1 + skin);
  bool ok = true;
  const CellGrid grid =
      make_cell_grid(par.domain_min, par.domain_max, radius, cd.constants.dim, par.periodic_x, par.periodic_y, ok);
  if (!ok) fail("count_list_entries: a periodic axis shorter than 2h + skin");
  CellList cells;
  cells.build(grid, p.pos.data(), nullptr, p.size());
  const std::vector<uint32_t>& order = cells.order();
  const size_t n = cells.active_count();
  std::vector<Vec3d> pos(order.size());
  std::vector<uint8_t> fluid(order.size());
  for (size_t k = 0; k < order.size(); ++k) {
    pos[k] = p.pos[order[k]];
    fluid[k] = p.type[order[k]] == uint8_t(ParticleType::Fluid);
  }
  uint64_t entries = 0, pairs = 0;
  uint32_t longest = 0;
  const long long nn = (long long)n;
#pragma omp parallel for schedule(dynamic, 4096) reduction(+ : entries, pairs) reduction(max : longest)
  for (long long q = 0; q < nn; ++q) {
    const uint32_t i = uint32_t(q);
    uint32_t count = 0;
    cells.for_each_neighbour(pos[i], pos.data(), radius * radius, [&](uint32_t j, const Vec3d&, double r2) {
      if (j == i || !(fluid[i] || fluid[j])) return;
      ++count;
      pairs += r2 < support * support;
    });
    entries += count;
    longest = std::max(longest, count);
  }
  ListStats s;
  s.skin = skin;
  s.particles = n;
  s.entries = entries;
  s.pairs_2h = pairs;
  s.max_entries = longest;
  return s;
}

void write_list_stats(std::ostream& os, const ListStats& s) {
  char name[32];
  std::snprintf(name, sizeof name, "list_%.2f_", s.skin);
  const double n = s.particles ? double(s.particles) : 1.0;
  os << name << "mean_entries " << double(s.entries) / n << "\n"
     << name << "max_entries " << s.max_entries << "\n"
     << name << "share_within_2h " << (s.entries ? double(s.pairs_2h) / double(s.entries) : 0.0) << "\n"
     << name << "bytes_per_particle " << 4.0 * (double(s.max_entries) + 1) << "\n";
}

}  // namespace sph::bench

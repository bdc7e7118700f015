#include "list_stats.h"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "sorted_layout.h"

namespace sph::bench {

ListStats count_list_entries(const CaseDescription& cd, const ParticleArrays& p, double skin) {
  const double support = 2 * cd.constants.h, radius = support * (1 + skin);
  const SortedLayout L = sorted_layout(cd, p, "count_list_entries", 1, radius);
  const std::vector<Vec3d>& pos = L.pos;
  const std::vector<uint8_t>& fluid = L.fluid;
  const size_t n = pos.size();
  uint64_t entries = 0, pairs = 0;
  uint32_t longest = 0;
  const long long nn = (long long)n;
#pragma omp parallel for schedule(dynamic, 4096) reduction(+ : entries, pairs) reduction(max : longest)
  for (long long q = 0; q < nn; ++q) {
    const uint32_t i = uint32_t(q);
    uint32_t count = 0;
    L.cells.for_each_neighbour(pos[i], pos.data(), radius * radius, [&](uint32_t j, const Vec3d&, double r2) {
      if (j == i || !(fluid[i] || fluid[j])) return;
      ++count;
      pairs += r2 < support * support;
    });
    entries += count;
    longest = std::max(longest, count);
  }
  return ListStats{skin, n, entries, pairs, longest};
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

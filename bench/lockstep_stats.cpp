#include "lockstep_stats.h"

#include <algorithm>
#include <utility>
#include <vector>

#include "common/error.h"
#include "sorted_layout.h"

namespace sph::bench {

LockstepStats count_lockstep(const CaseDescription& cd, const ParticleArrays& p, int m) {
  if (cd.parameters.periodic_x || cd.parameters.periodic_y) fail("count_lockstep: periodic cases are not counted");
  const SortedLayout L = sorted_layout(cd, p, "count_lockstep", m);
  const CellGrid& g = L.grid;
  const size_t n = L.pos.size();
  std::vector<uint8_t> wet(size_t(g.cell_count()), 0);
  for (size_t k = 0; k < n; ++k)
    if (L.fluid[k]) wet[size_t(L.cell[k])] = 1;
  const int R = g.reach, ylo = g.dim == 3 ? -R : 0, yhi = g.dim == 3 ? R : 0;
  const long long nw = (long long)((n + 31) / 32);
  uint64_t rows = 0, iters = 0, tests = 0, runs = 0, pairs = 0;
#pragma omp parallel for schedule(dynamic, 256) reduction(+ : rows, iters, tests, runs, pairs)
  for (long long w = 0; w < nw; ++w) {
    const uint32_t k0 = uint32_t(w * 32), k1 = uint32_t(std::min<size_t>(n, size_t(k0) + 32));
    uint32_t b[32], len[32];
    for (int oz = -R; oz <= R; ++oz)
      for (int oy = ylo; oy <= yhi; ++oy) {
        uint32_t longest = 0;
        for (uint32_t k = k0; k < k1; ++k) {
          const int cx = L.cell[k] % g.nc[0], row = L.cell[k] / g.nc[0], cy = row % g.nc[1], cz = row / g.nc[1];
          const int ny = cy + oy, nz = cz + oz;
          len[k - k0] = 0;
          if (ny < 0 || ny >= g.nc[1] || nz < 0 || nz >= g.nc[2]) continue;
          const int lo = std::max(cx - R, 0), hi = std::min(cx + R, g.nc[0] - 1);
          if (!L.fluid[k]) {  // a boundary lane skips a row without fluid
            bool any = false;
            for (int x = lo; x <= hi; ++x) any = any || wet[size_t(g.index(x, ny, nz))];
            if (!any) continue;
          }
          b[k - k0] = L.cells.begin(g.index(lo, ny, nz));
          len[k - k0] = L.cells.end(g.index(hi, ny, nz)) - b[k - k0];
          longest = std::max(longest, len[k - k0]);
        }
        if (!longest) continue;
        ++rows;
        iters += longest;
        for (uint32_t t = 0; t < longest; ++t) {
          bool any = false;
          for (uint32_t k = k0; k < k1; ++k) {
            if (t >= len[k - k0]) continue;
            ++tests;
            const uint32_t j = b[k - k0] + t;
            const bool a = dbc_pass_accepts(L, k, j, L.pos[k] - L.pos[j]);
            pairs += a;
            any = any || a;
          }
          runs += any;
        }
      }
  }
  return LockstepStats{m, uint64_t(nw), rows, iters, tests, runs, pairs};
}

void write_lockstep_stats(std::ostream& os, const LockstepStats& s) {
  const std::pair<const char*, uint64_t> fields[] = {{"warps", s.warps},           {"rows", s.rows},
                                                     {"iterations", s.iterations}, {"lane_tests", s.lane_tests},
                                                     {"body_runs", s.body_runs},   {"lane_pairs", s.lane_pairs}};
  for (const auto& [name, value] : fields) os << "lockstep" << s.cells_per_support << "_" << name << " " << value << "\n";
}

}  // namespace sph::bench

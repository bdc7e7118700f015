#include "cluster_stats.h"

#include <algorithm>
#include <vector>

#include "common/error.h"
#include "sorted_layout.h"

namespace sph::bench {

namespace {

constexpr uint32_t kJSize = 4, kISize = 2 * kJSize;

struct Cluster {
  uint32_t first = 0, count = 0;  // indices into the cluster order
  Vec3d lo, hi;                   // bounding box
  bool wet = false;               // holds a fluid particle
};

// Spreads the low 10 bits of v to every third bit (3D Morton) or every second (2D).
uint32_t spread(uint32_t v, int dim) {
  uint32_t r = 0;
  for (int b = 0; b < 10; ++b) r |= ((v >> b) & 1u) << (dim * b);
  return r;
}

double box_gap2(const Cluster& a, const Cluster& b) {
  double g2 = 0;
  for (int k = 0; k < 3; ++k) {
    const double g = std::max({0.0, b.lo[k] - a.hi[k], a.lo[k] - b.hi[k]});
    g2 += g * g;
  }
  return g2;
}

}  // namespace

ClusterStats count_cluster_pairs(const CaseDescription& cd, const ParticleArrays& p) {
  const SortedLayout L = sorted_layout(cd, p, "count_cluster_pairs");
  const CellGrid& g = L.grid;
  if (g.periodic[0] || g.periodic[1]) fail("count_cluster_pairs: periodic axes are not modelled");
  const int dim = g.dim;
  // The cluster order (sorted indices) and each cell's j-clusters [cell_first[c], cell_first[c + 1]).
  std::vector<uint32_t> order;
  order.reserve(L.pos.size());
  std::vector<Cluster> clusters;
  std::vector<uint32_t> cell_first(size_t(g.cell_count()) + 1, 0);
  std::vector<std::pair<uint32_t, uint32_t>> coded;
  for (int c = 0; c < g.cell_count(); ++c) {
    cell_first[c] = uint32_t(clusters.size());
    const uint32_t b = L.cells.begin(c), e = L.cells.end(c);
    if (b == e) continue;
    const Vec3d x0 = L.pos[b];
    const int cx = g.coord(x0.x, 0), cy = dim == 3 ? g.coord(x0.y, 1) : 0, cz = g.coord(x0.z, 2);
    const Vec3d origin{g.origin.x + cx * g.cell_size.x, g.origin.y + cy * g.cell_size.y, g.origin.z + cz * g.cell_size.z};
    coded.clear();
    for (uint32_t k = b; k < e; ++k) {
      auto sub = [&](int axis) {
        const int s = int((L.pos[k][axis] - origin[axis]) / g.cell_size[axis] * 4.0);
        return uint32_t(std::clamp(s, 0, 3));
      };
      const uint32_t code = dim == 3 ? spread(sub(0), 3) | spread(sub(1), 3) << 1 | spread(sub(2), 3) << 2
                                     : spread(sub(0), 2) | spread(sub(2), 2) << 1;
      coded.emplace_back(code, k);
    }
    std::stable_sort(coded.begin(), coded.end(), [](const auto& a, const auto& b2) { return a.first < b2.first; });
    for (size_t q = 0; q < coded.size(); q += kJSize) {
      Cluster cl;
      cl.first = uint32_t(order.size());
      cl.count = uint32_t(std::min<size_t>(kJSize, coded.size() - q));
      cl.lo = cl.hi = L.pos[coded[q].second];
      for (uint32_t t = 0; t < cl.count; ++t) {
        const uint32_t k = coded[q + t].second;
        order.push_back(k);
        cl.wet = cl.wet || L.fluid[k];
        for (int a = 0; a < 3; ++a) {
          cl.lo[a] = std::min(cl.lo[a], L.pos[k][a]);
          cl.hi[a] = std::max(cl.hi[a], L.pos[k][a]);
        }
      }
      clusters.push_back(cl);
    }
  }
  cell_first[g.cell_count()] = uint32_t(clusters.size());

  uint64_t i_clusters = 0, listed = 0, runs = 0, pairs = 0;
  const int ylo = dim == 3 ? -1 : 0, yhi = dim == 3 ? 1 : 0;
#pragma omp parallel for schedule(dynamic, 64) reduction(+ : i_clusters, listed, runs, pairs)
  for (int c = 0; c < g.cell_count(); ++c) {
    const int cx = c % g.nc[0], cy = (c / g.nc[0]) % g.nc[1], cz = c / (g.nc[0] * g.nc[1]);
    for (uint32_t a = cell_first[c]; a < cell_first[c + 1]; a += 2) {
      // The i-cluster: j-clusters a and a + 1 (if in this cell).
      Cluster I = clusters[a];
      const bool two = a + 1 < cell_first[c + 1];
      if (two) {
        const Cluster& B = clusters[a + 1];
        I.count += B.count;
        I.wet = I.wet || B.wet;
        for (int k = 0; k < 3; ++k) {
          I.lo[k] = std::min(I.lo[k], B.lo[k]);
          I.hi[k] = std::max(I.hi[k], B.hi[k]);
        }
      }
      ++i_clusters;
      for (int oz = -1; oz <= 1; ++oz)
        for (int oy = ylo; oy <= yhi; ++oy)
          for (int ox = -1; ox <= 1; ++ox) {
            const int nx = cx + ox, ny = cy + oy, nz = cz + oz;
            if (nx < 0 || ny < 0 || nz < 0 || nx >= g.nc[0] || ny >= g.nc[1] || nz >= g.nc[2]) continue;
            const int nc = g.index(nx, ny, nz);
            for (uint32_t jc = cell_first[nc]; jc < cell_first[nc + 1]; ++jc) {
              const Cluster& J = clusters[jc];
              if (!(I.wet || J.wet) || box_gap2(I, J) >= L.support2) continue;
              ++listed;
              uint64_t accepted = 0;
              for (uint32_t s = 0; s < I.count; ++s) {
                const uint32_t i = order[I.first + s];
                for (uint32_t t = 0; t < J.count; ++t) {
                  const uint32_t j = order[J.first + t];
                  accepted += dbc_pass_accepts(L, i, j, L.pos[i] - L.pos[j]);
                }
              }
              pairs += accepted;
              runs += accepted > 0;
            }
          }
    }
  }
  ClusterStats s;
  s.j_clusters = clusters.size();
  s.i_clusters = i_clusters;
  s.listed_pairs = listed;
  s.body_runs = runs;
  s.lane_pairs = pairs;
  s.tests = uint64_t(kISize * kJSize) * listed;
  return s;
}

void write_cluster_stats(std::ostream& os, const ClusterStats& s) {
  os << "cluster_j_clusters " << s.j_clusters << "\ncluster_i_clusters " << s.i_clusters << "\ncluster_listed_pairs "
     << s.listed_pairs << "\ncluster_body_runs " << s.body_runs << "\ncluster_lane_pairs " << s.lane_pairs
     << "\ncluster_tests " << s.tests << "\n";
}

}  // namespace sph::bench

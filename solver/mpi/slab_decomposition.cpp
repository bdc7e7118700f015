#include "solver/mpi/slab_decomposition.h"

#include <algorithm>
#include <cmath>

namespace sph::mpi {

SlabHistogram::SlabHistogram(double lo_, double hi, double bin_) : lo(lo_), bin(bin_) {
  const double n = std::ceil((hi - lo_) / bin_);
  counts.assign(size_t(std::max(1.0, std::isfinite(n) ? n : 1.0)) + 1, 0);
}

void SlabHistogram::add(double x) {
  const double k = std::floor((x - lo) / bin);
  const size_t last = counts.size() - 1;
  ++counts[k <= 0 ? 0 : k >= double(last) ? last : size_t(k)];
}

uint64_t SlabHistogram::total() const {
  uint64_t t = 0;
  for (uint64_t c : counts) t += c;
  return t;
}

std::vector<double> slab_cuts(const SlabHistogram& h, int ranks) {
  std::vector<double> cuts;
  const double total = double(h.total());
  size_t edge = 0;     // cuts[k] = lo + edge * bin: the bins [0, edge) lie below it
  double below = 0;    // the count in bins [0, edge)
  for (int k = 1; k < ranks; ++k) {
    const double target = total * double(k) / double(ranks);
    // Move the edge up while the next edge is at least as near the target.
    while (edge < h.counts.size() && std::fabs(below + double(h.counts[edge]) - target) <= std::fabs(below - target)) {
      below += double(h.counts[edge]);
      ++edge;
    }
    cuts.push_back(h.lo + double(edge) * h.bin);
  }
  return cuts;
}

int slab_of(const std::vector<double>& cuts, double x) {
  return int(std::upper_bound(cuts.begin(), cuts.end(), x) - cuts.begin());
}

int slab_axis(const Vec3d& lo, const Vec3d& hi, int dim, bool periodic_x, bool periodic_y) {
  int best = -1;
  double longest = -1;
  for (int a = 0; a < 3; ++a) {
    if ((a == 0 && periodic_x) || (a == 1 && (dim == 2 || periodic_y))) continue;
    const double len = axis_value(hi, a) - axis_value(lo, a);
    if (len > longest) longest = len, best = a;
  }
  return best;
}

}  // namespace sph::mpi

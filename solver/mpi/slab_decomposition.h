#pragma once
// Slabs along one axis for several ranks (docs/DESIGN.md section 7.8): rank r owns the
// coordinates [cuts[r-1], cuts[r]), the first slab from -inf, the last to +inf. No MPI here: the
// ranks sum their histograms and every rank computes the same cuts from the sum.
#include <cstdint>
#include <vector>

#include "common/vec.h"

namespace sph::mpi {

// Particle counts in bins of `bin` metres from `lo` along the slab axis.
struct SlabHistogram {
  double lo = 0, bin = 1;
  std::vector<uint64_t> counts;

  // Bins covering [lo, hi] (at least one).
  SlabHistogram(double lo, double hi, double bin);
  void add(double x);  // x below lo or past the last bin counts in the first or last bin
  uint64_t total() const;
};

// The ranks - 1 cuts at the count quantiles: cut k on the bin edge whose cumulative count is
// nearest to (k + 1) total / ranks, so each slab holds total / ranks within one bin's content.
// Cuts never decrease; empty slabs are possible only when one bin holds more than a share.
std::vector<double> slab_cuts(const SlabHistogram& h, int ranks);

// The slab (rank) of coordinate x.
int slab_of(const std::vector<double>& cuts, double x);

// The slab axis: the longest extent of [lo, hi] (the fluid's bounding box) among the axes that
// are not periodic (y only in 3D); -1 when every candidate axis is periodic.
int slab_axis(const Vec3d& lo, const Vec3d& hi, int dim, bool periodic_x, bool periodic_y);

inline double axis_value(const Vec3d& v, int axis) { return axis == 0 ? v.x : axis == 1 ? v.y : v.z; }

}  // namespace sph::mpi

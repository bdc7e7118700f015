#pragma once
// One snapshot's fluid particles made ready for SPH interpolation at arbitrary points:
// gauge pressures, a cell grid of the fluid, the case's kernel and particle mass.
#include <cstdint>
#include <memory>
#include <vector>

#include "common/case_description.h"
#include "common/kernels.h"
#include "common/particle_file.h"
#include "postproc/lib/point_grid.h"

namespace sph {

class SnapshotField {
 public:
  SnapshotField(const CaseDescription& cd, const ParticleArrays& particles);

  const ParticleArrays& particles() const { return *p_; }
  const std::vector<double>& pressure() const { return press_; }  // gauge pressure, all particles
  const std::vector<uint32_t>& fluid() const { return fluid_; }
  const PointGrid& fluid_grid() const { return *grid_; }
  const KernelCoeffs<double>& kernel() const { return k_; }
  KernelType kernel_type() const { return kind_; }
  double support() const { return 2.0 * k_.h; }
  int dim() const { return dim_; }
  double dp() const { return dp_; }
  double fluid_mass() const { return mass_; }
  // 2D cases live in the x-z plane: points are moved onto the particles' y.
  Vec3d on_plane(Vec3d x) const;

 private:
  const ParticleArrays* p_;
  std::vector<double> press_;
  std::vector<uint32_t> fluid_;
  std::unique_ptr<PointGrid> grid_;
  KernelCoeffs<double> k_;
  KernelType kind_;
  int dim_;
  double dp_, mass_, plane_y_ = 0;
};

}  // namespace sph

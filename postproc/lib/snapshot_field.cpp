#include "postproc/lib/snapshot_field.h"

#include "common/error.h"
#include "postproc/lib/pressure.h"

namespace sph {

SnapshotField::SnapshotField(const CaseDescription& cd, const ParticleArrays& particles)
    : p_(&particles), kind_(cd.parameters.kernel), dim_(cd.constants.dim), dp_(cd.constants.dp), mass_(cd.constants.mass_fluid) {
  if (!(cd.constants.h > 0)) fail("case: smoothing length h must be > 0, got ", cd.constants.h);
  if (!(mass_ > 0)) fail("case: fluid particle mass must be > 0, got ", mass_);
  k_ = make_kernel_coeffs<double>(kind_, dim_, cd.constants.h);
  press_ = gauge_pressure(particles, cd.constants);
  for (size_t i = 0; i < particles.size(); ++i)
    if (particles.type[i] == uint8_t(ParticleType::Fluid)) fluid_.push_back(uint32_t(i));
  if (!fluid_.empty()) plane_y_ = particles.pos[fluid_.front()].y;
  grid_ = std::make_unique<PointGrid>(particles.pos, fluid_, support());
}

Vec3d SnapshotField::on_plane(Vec3d x) const {
  if (dim_ == 2) x.y = plane_y_;
  return x;
}

}  // namespace sph

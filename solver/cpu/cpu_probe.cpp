// Probes on the CPU: the Shepard sums of common/point_interpolation.h over the fluid of the
// cell list, in float as on the GPU.
#include <cmath>

#include "solver/cpu/cpu_backend.h"

namespace sph {

std::vector<ProbeSample> CpuBackend::probe(const std::vector<Vec3d>& points, double dry_threshold) {
  const PhysicsParams& p = setup_.physics;
  const double support2 = walk_support2<double>(p);
  const uint8_t fluid = uint8_t(ParticleType::Fluid);
  std::vector<ProbeSample> out(points.size());
  for (size_t k = 0; k < points.size(); ++k) {
    ShepardSums<float> s;
    cells_.for_each_neighbour(grid_.wrapped(points[k]), pos_.data(), support2,
                              [&](uint32_t j, const Vec3d&, double r2) {
                                if (type_[j] != fluid) return;
                                s.add(p.kernel, p.kc, p.eos, float(std::sqrt(r2)), p.mass_fluid, rho_[j]);
                              });
    out[k] = probe_sample(s.value(float(dry_threshold)));
  }
  return out;
}

}  // namespace sph

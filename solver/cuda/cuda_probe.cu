// Probes on the device: one thread per point, the Shepard sums of common/point_interpolation.h
// over the fluid of the cell list (the walk of neighbour_walk.cuh from the point's own cell,
// as the mDBC ghost nodes do).
#include "common/point_interpolation.h"
#include "solver/cuda/device_particles.h"
#include "solver/cuda/neighbour_walk.cuh"

namespace sph {

namespace {

constexpr int kBlock = 64;

__global__ void probe_kernel(InteractionArgs a, const Vec3d* points, uint32_t count, float dry_threshold,
                             ShepardValue<float>* out) {
  const uint32_t k = blockIdx.x * blockDim.x + threadIdx.x;
  if (k >= count) return;
  const PhysicsParams& p = a.p;
  const CellGrid& grid = a.grid;
  const Vec3d x = grid.wrapped(points[k]);
  const CellCoord c = cell_coord_of(grid, x);
  const Vec3d o = cell_origin(grid, c);
  const uint8_t fluid = uint8_t(ParticleType::Fluid);
  ShepardSums<float> s;
  for_each_neighbour_since_sort(
      grid, a.cell_start, a.d.pos, c, Vec3f(x - o), walk_support2<float>(p), a.drift,
      [&](uint32_t j, const Vec3f&, float r2, const float4& q) {
        if (type_of(q) != fluid) return;
        s.add(p.kernel, p.kc, p.eos, sqrtf(r2), p.mass_fluid, a.d.velrho[j].w);
      },
      a.cell_has_fluid);
  out[k] = s.value(dry_threshold);
}

}  // namespace

void launch_probe(const InteractionArgs& a, const Vec3d* points, uint32_t count, float dry_threshold,
                  ShepardValue<float>* out, cudaStream_t s) {
  if (count == 0) return;
  probe_kernel<<<(count + kBlock - 1) / kBlock, kBlock, 0, s>>>(a, points, count, dry_threshold, out);
}

}  // namespace sph

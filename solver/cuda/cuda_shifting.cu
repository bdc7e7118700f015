// The shifting pass on the device: one thread per cell-sorted particle, the neighbour walk of
// neighbour_walk.cuh (the CPU CellList's order, so both backends sum in one order) and the
// pair term and displacement of solver/physics/shifting.h.
#include "solver/cuda/cuda_shifting.h"
#include "solver/cuda/neighbour_walk.cuh"
#include "solver/physics/shifting.h"
#include "solver/physics/walls.h"

namespace sph {

namespace {

constexpr int kBlock = 128;

template <KernelType K>
__global__ void __launch_bounds__(kBlock) shifting_kernel(ShiftingArgs a, double dt) {
  using O = KernelOnlyVariant<K>;
  const PhysicsParams& p = a.p;
  const DeviceParticles& d = a.d;
  const uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= a.cell_start[a.grid.cell_count()]) return;
  const float4 qi = d.pos[i];
  if (type_of(qi) != uint8_t(ParticleType::Fluid)) return;
  const bool has_boundmode = wall_has_boundmode(p.bound) && d.boundmode;
  const float4 vr = d.velrho[i];
  ShiftAccum acc;
  for_each_neighbour_since_sort(a.grid, a.cell_start, d.pos, cell_coord_of_index(a.grid, cell_index_of(qi)),
                                offset_of(qi), walk_support2<float>(p), a.drift, [&](uint32_t j, const Vec3f& dr, float r2, const float4& q) {
                       if (j == i) return;
                       ShiftNeighbour nj;
                       nj.type = ParticleType(type_of(q));
                       nj.rho = d.velrho[j].w;
                       if (nj.type == ParticleType::Fluid) nj.mass = p.mass_fluid;
                       // wall_neighbour_mass (physics/walls.h), written out: see there.
                       else nj.mass = has_boundmode && boundmode_is_off(d.boundmode[j]) ? 0.f : p.mass_bound;
                       shift_pair<O>(p, vr.w, nj, dr, r2, acc);
                     });
  const Vec3d shift = shift_displacement(p, acc, Vec3f(vr.x, vr.y, vr.z), dt);
  const float4 pre = d.pos_pre[i];
  d.pos_pre[i] = cell_position_same_cell(a.grid, pre, absolute_position(a.grid, pre) + shift);
  if (p.shifting.correct_density) d.velrho_pre[i].w += shift_density_change(p, acc, vr.w, shift);
}

}  // namespace

void launch_shifting(const ShiftingArgs& a, double dt, cudaStream_t s) {
  if (a.d.n == 0) return;
  const unsigned blocks = (a.d.n + kBlock - 1) / kBlock;
  if (a.p.kernel == KernelType::Wendland) shifting_kernel<KernelType::Wendland><<<blocks, kBlock, 0, s>>>(a, dt);
  else shifting_kernel<KernelType::CubicSpline><<<blocks, kBlock, 0, s>>>(a, dt);
}

}  // namespace sph

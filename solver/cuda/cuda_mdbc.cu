// The mDBC boundary correction on the device (docs/DESIGN.md section 5.10), as the CPU's
// cpu/cpu_mdbc.cpp: per boundary particle with a normal, ghost-node sums over the fluid
// around x_g = x_b + 2 n_b (from the ghost's own cell, wrapped into the period) and the
// reconstruction of solver/physics/mdbc.h, by the rules of physics/walls.h. Counts how many
// particles took each BoundMode.
#include "solver/cuda/device_memory.h"
#include "solver/cuda/device_particles.h"
#include "solver/cuda/neighbour_walk.cuh"
#include "solver/physics/boundmode.h"
#include "solver/physics/mdbc.h"
#include "solver/physics/walls.h"

namespace sph {

namespace {

constexpr int kBlock = 128;

template <int D, KernelType K>
__global__ void __launch_bounds__(kBlock) mdbc_kernel(InteractionArgs a, MotionBatch motions,
                                                      const int* motion_of_mk, int mk_count,
                                                      const uint32_t* bound_list, uint32_t bound_count,
                                                      uint32_t* counts) {
  __shared__ uint32_t hist[kBoundModeCount];
  if (threadIdx.x < kBoundModeCount) hist[threadIdx.x] = 0;
  __syncthreads();
  const PhysicsParams& p = a.p;
  const DeviceParticles& d = a.d;
  const CellGrid& grid = a.grid;
  const uint32_t t = blockIdx.x * blockDim.x + threadIdx.x;
  const uint32_t i = t < bound_count ? bound_list[t] : ~0u;
  const uint8_t fluid = uint8_t(ParticleType::Fluid);
  const bool bound = i < a.cell_start[grid.cell_count()] && d.type[i] != fluid;
  const float3 n3 = bound ? d.normal[t] : make_float3(0.f, 0.f, 0.f);  // normals are in list order
  const Vec3f nb(n3.x, n3.y, n3.z);
  const bool corrected = bound && wall_has_normal(nb);
  // The ghost node, wrapped into the period, in its own cell.
  const Vec3d xb = corrected ? absolute_position(grid, d.pos[i]) : Vec3d{};
  const Vec3d xg = grid.wrapped(mdbc_ghost_node(xb, nb));
  const CellCoord cg = cell_coord_of(grid, xg);
  const Vec3d og = cell_origin(grid, cg);
  // Float sums about rho0 (FP32 throughput; mdbc.h says why no digits are lost).
  MdbcGhostSums<D, float> s(p.rho0);
  // Rows of cells without fluid are skipped (a dry wall walks nothing): the sums are the same.
  if (corrected)
    for_each_neighbour_since_sort(
        grid, a.cell_start, d.pos, cg, Vec3f(xg - og), walk_support2<float>(p), a.drift,
        [&](uint32_t j, const Vec3f& dr, float, const float4& q) {
          if (type_of(q) != fluid) return;
          const float4 vr = d.velrho[j];
          s.template add_neighbour<K, float>(p.kc, dr, p.mass_fluid, vr.w, Vec3f(vr.x, vr.y, vr.z));
        },
        a.cell_has_fluid);
  if (bound) {
    uint8_t mode = kBoundModeDbc;  // no normal: stays DBC
    if (corrected) {
      float4 vr = d.velrho[i];
      Vec3f accel{};
      if (wall_uses_acceleration(p.bound)) {
        const uint16_t mk = d.mk[i];
        const int slot = (mk < mk_count ? motion_of_mk[mk] : -1) - motions.first;
        if (d.type[i] == uint8_t(ParticleType::Moving) && slot >= 0 && slot < motions.count)
          accel = Vec3f(motion_acceleration(motions.steps[slot], xb));
      }
      const WallCorrection<float> r = mdbc_correct(p.bound, s, nb, Vec3f(vr.x, vr.y, vr.z), accel, mdbc_new_params(p));
      vr.w = r.rho;
      mode = r.boundmode;
      // The viscous term's t_b and, beside it, the mass a fluid neighbour sees.
      if (wall_has_tangential(p.bound))
        d.vel_visc[i] = make_float4(r.tangential.x, r.tangential.y, r.tangential.z, wall_mass(mode, p.mass_bound));
      d.velrho[i] = vr;
    }
    d.boundmode[i] = mode;
    atomicAdd(&hist[mode], 1u);
  }
  __syncthreads();
  if (threadIdx.x < kBoundModeCount && hist[threadIdx.x]) atomicAdd(&counts[threadIdx.x], hist[threadIdx.x]);
}

template <int D, KernelType K>
void launch(const InteractionArgs& a, const MotionBatch& m, const int* motion_of_mk, int mk_count,
            const uint32_t* list, uint32_t count, uint32_t* counts, cudaStream_t s) {
  const unsigned blocks = (count + kBlock - 1) / kBlock;
  mdbc_kernel<D, K><<<blocks, kBlock, 0, s>>>(a, m, motion_of_mk, mk_count, list, count, counts);
}

}  // namespace

void launch_mdbc(const InteractionArgs& a, const MotionBatch& motions, const int* motion_of_mk, int mk_count,
                 const uint32_t* bound_list, uint32_t bound_count, uint32_t* counts, cudaStream_t s) {
  if (bound_count == 0) return;
  const bool wendland = a.p.kernel == KernelType::Wendland;
  if (a.p.dim == 2) {
    if (wendland) launch<2, KernelType::Wendland>(a, motions, motion_of_mk, mk_count, bound_list, bound_count, counts, s);
    else launch<2, KernelType::CubicSpline>(a, motions, motion_of_mk, mk_count, bound_list, bound_count, counts, s);
  } else {
    if (wendland) launch<3, KernelType::Wendland>(a, motions, motion_of_mk, mk_count, bound_list, bound_count, counts, s);
    else launch<3, KernelType::CubicSpline>(a, motions, motion_of_mk, mk_count, bound_list, bound_count, counts, s);
  }
}

}  // namespace sph

// The fused interaction pass on the device: one thread per (cell-sorted) particle gathers its
// neighbours' pair terms (solver/physics/pair_terms.h) -- continuity, momentum and the dt
// reductions in one kernel; the neighbours from the cell walk, or from the particles' neighbour
// lists (neighbour_list.cuh) where the backend keeps them. Instantiated for the fixed variants of solver/physics/variants.h
// and the generic path (plus the SPS gradient pass where SPS can occur).
#include "common/eos.h"
#include "solver/cuda/device_memory.h"
#include "solver/cuda/device_particles.h"
#include "solver/cuda/neighbour_data.cuh"
#include "solver/cuda/neighbour_list.cuh"
#include "solver/cuda/neighbour_walk.cuh"
#include "solver/cuda/warp_walk.cuh"
#include "solver/physics/walls.h"

namespace sph {

namespace {

constexpr int kBlock = 128;

// Whether a variant can run laminar+SPS (so the SPS pass is compiled only where it may run).
template <class O>
struct MaySps {
  static constexpr bool value = true;  // GenericVariant
};
template <int Dim, KernelType K, ViscoTreatment V, DensityDiffusion D, BoundModel B, PairScheme S>
struct MaySps<FixedVariant<Dim, K, V, D, B, S>> {
  static constexpr bool value = Dim == 3 && V == ViscoTreatment::LaminarSPS;
};

__device__ __forceinline__ uint32_t warp_max(uint32_t v) { return __reduce_max_sync(0xffffffffu, v); }

// Block-wide max of each value, then one atomicMax per block and value.
template <int N>
__device__ __forceinline__ void reduce_max(uint32_t (&v)[N], uint32_t* const (&out)[N]) {
  __shared__ uint32_t s[N][kBlock / 32];
  const int lane = threadIdx.x & 31, warp = threadIdx.x >> 5;
#pragma unroll
  for (int k = 0; k < N; ++k) {
    v[k] = warp_max(v[k]);
    if (lane == 0) s[k][warp] = v[k];
  }
  __syncthreads();
  if (warp == 0) {
    constexpr int kWarps = kBlock / 32;
#pragma unroll
    for (int k = 0; k < N; ++k) {
      v[k] = warp_max(lane < kWarps ? s[k][lane] : 0u);
      if (lane == 0 && v[k]) atomicMax(out[k], v[k]);
    }
  }
}

// A non-negative float as orderable bits; NaN counts as 0 (the CPU's fmax ignores NaN too).
__device__ __forceinline__ uint32_t max_bits(float v) { return v > 0.f ? __float_as_uint(v) : 0u; }

// Per-variant tuning of the interaction kernel; variants without a specialisation keep the
// defaults. The measurements behind each value are in docs/PERFORMANCE.md (v6, v7, v10).
// - min_blocks: how many blocks of kBlock threads a multiprocessor must hold at once, which caps
//   the registers at 65536 / (min_blocks x kBlock). 8 (64 registers) for the 3D DBC and new-mDBC
//   variants: the occupancy it buys is worth more than the few bytes it spills.
// - walk_tiles: candidate tiles per body flush of the warp walk (warp_walk.cuh), 0 for the plain
//   walk. 4 for the 3D new mDBC, whose heavier pair body (the wall's t_b and mass, one more
//   16-byte load) repays the walk's tile tests; DBC's lighter body does not, so it walks plainly.
template <class O>
struct InteractionTuning {
  static constexpr int min_blocks = 1, walk_tiles = 0;
};
template <KernelType K, ViscoTreatment V, DensityDiffusion D, PairScheme S>
struct InteractionTuning<FixedVariant<3, K, V, D, BoundModel::DBC, S>> {
  static constexpr int min_blocks = 8, walk_tiles = 0;
};
template <KernelType K, ViscoTreatment V, DensityDiffusion D, PairScheme S>
struct InteractionTuning<FixedVariant<3, K, V, D, BoundModel::MdbcNew, S>> {
  static constexpr int min_blocks = 8, walk_tiles = 4;
};

// List: the neighbours come from the particle's list (neighbour_list.cuh), else from the walk.
// A particle flagged for exclusion since the lists' sort stays in them as a neighbour, as the
// corrector keeps it (backend.h), but gathers nothing and leaves the reductions; so does a halo
// copy (several MPI ranks: its owner's rank computes it).
template <class O, bool List>
__global__ void __launch_bounds__(kBlock, InteractionTuning<O>::min_blocks) interaction_kernel(InteractionArgs a) {
  const PhysicsParams& p = a.p;
  const DeviceParticles& d = a.d;
  const uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  const uint32_t active = a.cell_start[a.grid.cell_count()];
  const bool interior_part = a.band_axis >= 0 && a.band_inside;
  if (i == 0) a.out->active = active;
  if (i >= active && i < d.n && is_halo(d, i) && !interior_part) atomicAdd(&a.out->halo_flagged, 1u);
  const float support2 = walk_support2<float>(p);
  const uint8_t fluid_type = uint8_t(ParticleType::Fluid);
  bool in = i < active && (!List || d.excl[i] == kExclNone) && !is_halo(d, i);
  const float4 qi = in ? d.pos[i] : make_float4(0.f, 0.f, 0.f, 0.f);
  if (a.band_axis >= 0 && in) {  // one part of a split pass (several MPI ranks)
    const Vec3d x = absolute_position(a.grid, qi);
    const double c = a.band_axis == 0 ? x.x : a.band_axis == 1 ? x.y : x.z;
    in = (c > a.band_lo && c < a.band_hi) == a.band_inside;
  }
  if (interior_part) {  // one atomic per warp
    const unsigned computed = __ballot_sync(0xffffffffu, in);
    if ((threadIdx.x & 31u) == 0 && computed) atomicAdd(&a.out->interior, uint32_t(__popc(computed)));
  }
  const float4 vr = in ? d.velrho[i] : make_float4(0.f, 0.f, 0.f, 0.f);
  const Vec3f vel(vr.x, vr.y, vr.z);
  const bool fluid = in && type_of(qi) == fluid_type;
  // A boundary particle gathers continuity where it integrates its density (physics/walls.h): a
  // variant whose model keeps no corrected densities settles it at compile time.
  const bool bound = in && !fluid &&
                     (!wall_keeps_corrected_density(O::bound(p)) || wall_integrates_density(p.bound, d.boundmode, i));
  SelfData si;
  si.vel = vel;
  si.rho = vr.w;
  if (fluid) si = fluid_self_data<O>(p, d, i, vr);
  FluidAccum acc;
  BoundAccum bacc;
  // A boundary particle takes fluid neighbours only, so it skips the rows of dry cells (where it
  // walks alone).
  const auto body = [&](uint32_t j, const Vec3f& dr, float r2, const float4& q) {
    const bool fluid_j = type_of(q) == fluid_type;
    if (fluid) fluid_pair<O>(p, si, neighbour_data<O>(p, d, j, fluid_j, p.sps), dr, r2, acc);
    else bound_pair<O>(p, vel, vr.w, neighbour_data<O>(p, d, j, fluid_j, false), dr, r2, bacc);
  };
  const Vec3f oi = offset_of(qi);
  const CellCoord ci = cell_coord_of_index(a.grid, cell_index_of(qi));
  const uint8_t* fluid_cells = fluid ? nullptr : a.cell_has_fluid;
  if constexpr (List) {
    if (fluid || bound) {
      const float csx = float(a.grid.cell_size.x), csy = float(a.grid.cell_size.y), csz = float(a.grid.cell_size.z);
      const uint32_t* entries = a.list + i;
      const size_t stride = a.list_stride;
      const uint32_t count = a.list_count[i];
      for (uint32_t k = 0; k < count; ++k) {
        const uint32_t e = entries[size_t(k) * stride];
        const uint32_t j = list_index(e);
        const float4 q = d.pos[j];
        const Vec3f dr = list_dr(oi, e, csx, csy, csz, q);
        const float r2 = norm2(dr);
        if (r2 < support2) body(j, dr, r2, q);
      }
    }
  } else if constexpr (InteractionTuning<O>::walk_tiles == 0) {
    if (fluid || bound)
      for_each_neighbour(
          a.grid, a.cell_start, d.pos, ci, oi, support2,
          [&](uint32_t j, const Vec3f& dr, float r2, const float4& q) {
            if (j != i && (fluid || type_of(q) == fluid_type)) body(j, dr, r2, q);
          },
          fluid_cells);
  } else {
    constexpr int kTiles = InteractionTuning<O>::walk_tiles;
    __shared__ float4 tiles[kBlock * kTiles];
    for_each_neighbour_warp<kTiles>(
        a.grid, a.cell_start, d.pos, ci, oi, support2, fluid || bound, tiles + (threadIdx.x & ~31u) * kTiles,
        fluid_cells, [&](uint32_t j, const float4& q) { return j != i && (fluid || type_of(q) == fluid_type); },
        body);
  }
  float ace2 = 0, vel2 = 0, visc = 0;
  const float speed2_all = in ? norm2(vel) : 0.f;
  if (fluid) {
    d.acedrho[i] = make_float4(acc.acc.x, acc.acc.y, acc.acc.z, fluid_drho<O>(p, acc));
    ace2 = norm2(acc.acc);
    vel2 = norm2(vel);
    visc = acc.visc_dt;
  } else if (in) {
    if (a.dt_all_particles) vel2 = norm2(vel);
    d.acedrho[i] = make_float4(0.f, 0.f, 0.f, bound ? bacc.drho : 0.f);
  }
  uint32_t v[4] = {max_bits(ace2), max_bits(vel2), max_bits(visc), max_bits(speed2_all)};
  uint32_t* const out[4] = {&a.out->max_ace2, &a.out->max_vel2, &a.out->max_visc, &a.out->max_speed2_all};
  reduce_max(v, out);
}

// SPS: tau of each fluid particle from its velocity gradient (before the interaction).
template <class O>
__global__ void __launch_bounds__(kBlock) sps_kernel(InteractionArgs a) {
  const PhysicsParams& p = a.p;
  const DeviceParticles& d = a.d;
  const uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= a.cell_start[a.grid.cell_count()]) return;
  const float4 qi = d.pos[i];
  if (type_of(qi) != uint8_t(ParticleType::Fluid)) {
    d.tau[i] = Sym3f{};
    return;
  }
  const float4 vr = d.velrho[i];
  const Vec3f vi(vr.x, vr.y, vr.z);
  VelGrad g;
  for_each_neighbour_since_sort(a.grid, a.cell_start, d.pos, cell_coord_of_index(a.grid, cell_index_of(qi)),
                                offset_of(qi), walk_support2<float>(p), a.drift, [&](uint32_t j, const Vec3f& dr, float r2, const float4& q) {
                       if (j == i) return;
                       sps_gradient_pair<O>(p, vi, neighbour_data<O>(p, d, j, type_of(q) == uint8_t(ParticleType::Fluid), false),
                                            dr, r2, g);
                     });
  d.tau[i] = sps_tau(p, g, vr.w);
}

template <class O>
void run_interaction(const InteractionArgs& a, cudaStream_t s) {
  const unsigned blocks = (a.d.n + kBlock - 1) / kBlock;
  if (a.d.n == 0) return;
  if constexpr (MaySps<O>::value) {
    if (a.p.sps) sps_kernel<O><<<blocks, kBlock, 0, s>>>(a);
  }
  if (a.list) interaction_kernel<O, true><<<blocks, kBlock, 0, s>>>(a);
  else interaction_kernel<O, false><<<blocks, kBlock, 0, s>>>(a);
}

}  // namespace

void launch_interaction(int variant, const InteractionArgs& a, cudaStream_t s) {
  switch (variant) {
#define SPH_CUDA_VARIANT_CASE(i, D, K, V, DD, B, S) \
  case i: run_interaction<FixedVariant<D, K, V, DD, B, S>>(a, s); break;
    SPH_FIXED_VARIANTS(SPH_CUDA_VARIANT_CASE)
#undef SPH_CUDA_VARIANT_CASE
    default: run_interaction<GenericVariant>(a, s); break;
  }
}

}  // namespace sph

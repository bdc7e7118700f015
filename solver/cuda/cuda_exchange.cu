// The in-place exchange of several MPI ranks on the GPU (solver/halo_backend.h, docs/DESIGN.md
// section 7.8): the owned particles near the slab's faces and their slab-axis coordinates (a stable
// selection, cub::DeviceSelect), the travellers' gather, the stable
// partition's keys that put the halo copies and the migrants last, and the arrivals' set-up. One
// thread per entry; the host side is cuda_backend_exchange.cu.
#include <cub/device/device_select.cuh>
#include <thrust/iterator/counting_iterator.h>

#include "solver/cuda/device_particles.h"

namespace sph {

namespace {

constexpr int kBlock = 256;

unsigned blocks_for(uint32_t n) { return (n + kBlock - 1) / kBlock; }

__device__ __forceinline__ double axis_coordinate(const CellGrid& g, const DeviceParticles& d, uint32_t i, int axis) {
  const Vec3d x = absolute_position(g, d.pos[i]);
  return axis == 0 ? x.x : axis == 1 ? x.y : x.z;
}

// The owned particles whose coordinate does not lie strictly inside (lo, hi).
struct NearFace {
  CellGrid g;
  DeviceParticles d;
  int axis;
  double lo, hi;
  __device__ bool operator()(uint32_t i) const {
    if (is_halo(d, i)) return false;
    const double c = axis_coordinate(g, d, i, axis);
    return !(lo < c && c < hi);
  }
};

// out[k] = the coordinate of particle index[k], k < *count (the selection's count, on the device).
__global__ void axis_coordinates_kernel(CellGrid g, DeviceParticles d, int axis, const uint32_t* index,
                                        const uint32_t* count, double* out) {
  const uint32_t k = blockIdx.x * blockDim.x + threadIdx.x;
  if (k < *count) out[k] = axis_coordinate(g, d, index[k], axis);
}

__global__ void bound_slots_kernel(const uint32_t* bound_list, uint32_t count, uint32_t* slot_of) {
  const uint32_t t = blockIdx.x * blockDim.x + threadIdx.x;
  if (t < count) slot_of[bound_list[t]] = t;
}

__global__ void travel_gather_kernel(CellGrid g, DeviceParticles d, const uint32_t* slot_of, bool verlet,
                                     const uint32_t* index, uint32_t count, mpi::ParticleRecord* out) {
  const uint32_t k = blockIdx.x * blockDim.x + threadIdx.x;
  if (k >= count) return;
  const uint32_t i = index[k];
  const float4 vr = d.velrho[i], pre = verlet ? d.velrho_pre[i] : vr;
  mpi::ParticleRecord t;
  t.pos = g.wrapped(absolute_position(g, d.pos[i]));
  t.vel = Vec3f(vr.x, vr.y, vr.z);
  t.rho = vr.w;
  t.vel_prev = Vec3f(pre.x, pre.y, pre.z);
  t.rho_prev = pre.w;
  t.id = d.id[i];
  t.mk = d.mk[i];
  t.type = d.type[i];
  if (d.boundmode) t.boundmode = d.boundmode[i];
  if (slot_of && slot_of[i] != ~0u) {
    const float3 n = d.normal[slot_of[i]];
    t.normal = Vec3f(n.x, n.y, n.z);
  }
  out[k] = t;
}

__global__ void halo_keys_kernel(DeviceParticles d, uint32_t* keys) {
  const uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < d.n) keys[i] = is_halo(d, i) ? 1u : 0u;
}

__global__ void removed_keys_kernel(DeviceParticles d, const uint32_t* remove, uint32_t count, uint32_t* keys,
                                    uint32_t* boundary_removed) {
  const uint32_t k = blockIdx.x * blockDim.x + threadIdx.x;
  if (k >= count) return;
  const uint32_t i = remove[k];
  keys[i] = 1u;
  if (d.type[i] != uint8_t(ParticleType::Fluid)) atomicAdd(boundary_removed, 1u);
}

__global__ void travel_append_kernel(IntegrationArgs a, uint32_t first, const mpi::ParticleRecord* in, uint32_t count,
                                     uint32_t owned) {
  const uint32_t k = blockIdx.x * blockDim.x + threadIdx.x;
  if (k >= count) return;
  const DeviceParticles& d = a.d;
  const uint32_t i = first + k;
  const mpi::ParticleRecord t = in[k];
  const float4 q = cell_position(a.grid, t.pos, t.type);
  d.id[i] = t.id;
  d.mk[i] = t.mk;
  d.type[i] = t.type;
  d.pos[i] = q;
  d.pos_pre[i] = q;
  d.velrho[i] = make_float4(t.vel.x, t.vel.y, t.vel.z, t.rho);
  d.velrho_pre[i] = make_float4(t.vel_prev.x, t.vel_prev.y, t.vel_prev.z, t.rho_prev);
  d.acedrho[i] = make_float4(0.f, 0.f, 0.f, 0.f);
  if (d.tau) d.tau[i] = Sym3f{};
  if (d.boundmode) d.boundmode[i] = t.boundmode;
  if (d.vel_visc)  // t_b = v_b until the next correction, and the mass beside it (as upload() sets it)
    d.vel_visc[i] = make_float4(t.vel.x, t.vel.y, t.vel.z, wall_mass(t.boundmode, a.p.mass_bound));
  d.halo[i] = k >= owned ? 1 : 0;
  d.excl[i] = t.type == uint8_t(ParticleType::Fluid) ? exclusion_code(a.limits, t.pos, t.vel, t.rho) : kExclNone;
}

}  // namespace

void launch_near_faces(const CellGrid& grid, const DeviceParticles& d, int axis, double lo, double hi, uint32_t* index,
                       double* coords, uint32_t* count, DeviceBlock& temp, cudaStream_t s) {
  const NearFace near{grid, d, axis, lo, hi};
  const thrust::counting_iterator<uint32_t> all(0);
  size_t bytes = 0;
  cuda_check(cub::DeviceSelect::If(nullptr, bytes, all, index, count, int(d.n), near, s),
             "cub::DeviceSelect::If (size query)");
  if (temp.bytes() < bytes) temp.allocate(bytes);
  cuda_check(cub::DeviceSelect::If(temp.data(), bytes, all, index, count, int(d.n), near, s), "cub::DeviceSelect::If");
  if (d.n) axis_coordinates_kernel<<<blocks_for(d.n), kBlock, 0, s>>>(grid, d, axis, index, count, coords);
}

void launch_bound_slots(const uint32_t* bound_list, uint32_t count, uint32_t* slot_of, cudaStream_t s) {
  if (count) bound_slots_kernel<<<blocks_for(count), kBlock, 0, s>>>(bound_list, count, slot_of);
}

void launch_travel_gather(const CellGrid& grid, const DeviceParticles& d, const uint32_t* slot_of, bool verlet,
                          const uint32_t* index, uint32_t count, mpi::ParticleRecord* out, cudaStream_t s) {
  if (count) travel_gather_kernel<<<blocks_for(count), kBlock, 0, s>>>(grid, d, slot_of, verlet, index, count, out);
}

void launch_exchange_keys(const DeviceParticles& d, const uint32_t* remove, uint32_t count, uint32_t* keys,
                          uint32_t* boundary_removed, cudaStream_t s) {
  if (d.n) halo_keys_kernel<<<blocks_for(d.n), kBlock, 0, s>>>(d, keys);
  if (count) removed_keys_kernel<<<blocks_for(count), kBlock, 0, s>>>(d, remove, count, keys, boundary_removed);
}

void launch_travel_append(const IntegrationArgs& a, uint32_t first, const mpi::ParticleRecord* in, uint32_t count,
                          uint32_t owned, cudaStream_t s) {
  if (count) travel_append_kernel<<<blocks_for(count), kBlock, 0, s>>>(a, first, in, count, owned);
}

}  // namespace sph

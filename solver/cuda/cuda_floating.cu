#include "solver/cuda/cuda_floating.h"

#include <algorithm>

#include "common/error.h"
#include "solver/cuda/neighbour_data.cuh"
#include "solver/cuda/neighbour_walk.cuh"
#include "solver/physics/floating_particle_load.h"

namespace sph {

namespace {

constexpr int kParticleBlock = 128, kBodyBlock = 256;

struct BodyTables {
  const int* body_of_mk = nullptr;  // mk -> body, -1: none
  int mk_count = 0;
  const double* particle_mass = nullptr;  // body -> mass of each of its particles
};

__device__ __forceinline__ int body_of(const BodyTables& b, uint16_t mk) {
  return mk < b.mk_count ? b.body_of_mk[mk] : -1;
}

// The loads on list slot t's particle: the fluid's force and the contact's, and their torques about
// the body's centre. The walk takes every cell (walls and other bodies lie in dry cells too).
__global__ void particle_loads_kernel(InteractionArgs a, const uint32_t* list, uint32_t count,
                                      const uint32_t* slices, int bodies, BodyTables tables,
                                      const Vec3d* centres, FloatingLoad* out) {
  const uint32_t t = blockIdx.x * blockDim.x + threadIdx.x;
  if (t >= count) return;
  using O = GenericVariant;
  const PhysicsParams& p = a.p;
  const DeviceParticles& d = a.d;
  const uint32_t k = list[t];
  int body = 0;  // the slice holding t
  while (body + 1 < bodies && t >= slices[body + 1]) ++body;
  const float4 qk = d.pos[k];
  const NeighbourData nk = neighbour_data<O>(p, d, k, false, false);
  const uint8_t fluid = uint8_t(ParticleType::Fluid), moving = uint8_t(ParticleType::Moving);
  const ContactParams contact = floating_contact_params(p);
  const Vec3d vk(nk.vel);
  ParticleLoadGather g;
  for_each_neighbour_since_sort(
      a.grid, a.cell_start, d.pos, cell_coord_of_index(a.grid, cell_index_of(qk)), offset_of(qk),
      walk_support2<float>(p), a.drift, [&](uint32_t j, const Vec3f& dr, float r2, const float4& q) {
        const uint8_t type_j = type_of(q);
        if (type_j == fluid) {
          g.fluid_neighbour<O>(p, fluid_self_data<O>(p, d, j, d.velrho[j]), nk, dr, r2);
          return;
        }
        const float4 vj = d.velrho[j];
        g.boundary_neighbour(contact, tables.particle_mass, body, type_j == moving ? body_of(tables, d.mk[j]) : -1,
                             Vec3d(dr), norm2(Vec3d(dr)), vk - Vec3d(Vec3f(vj.x, vj.y, vj.z)));
      });
  const FloatingLoad l = g.load(p, absolute_position(a.grid, qk) - centres[body]);
  out[t] = l;
}

// A FloatingLoad as kLoadValues doubles (force, torque, contact force, contact torque).
constexpr int kLoadValues = 12;
__device__ __forceinline__ Vec3d& load_part(FloatingLoad& l, int part) {
  return part == 0 ? l.force : part == 1 ? l.torque : part == 2 ? l.contact_force : l.contact_torque;
}

// Block b: body b's sums over its slice, in a fixed order (strided by thread, then a tree).
__global__ void body_loads_kernel(const FloatingLoad* particle, const uint32_t* slices, FloatingLoad* out) {
  __shared__ double s[kLoadValues][kBodyBlock];
  const int b = blockIdx.x, tid = threadIdx.x;
  double v[kLoadValues] = {};
  for (uint32_t t = slices[b] + tid; t < slices[b + 1]; t += kBodyBlock) {
    FloatingLoad l = particle[t];
    for (int c = 0; c < kLoadValues; ++c) v[c] += load_part(l, c / 3)[c % 3];
  }
  for (int c = 0; c < kLoadValues; ++c) s[c][tid] = v[c];
  __syncthreads();
  for (int half = kBodyBlock / 2; half > 0; half /= 2) {
    if (tid < half)
      for (int c = 0; c < kLoadValues; ++c) s[c][tid] += s[c][tid + half];
    __syncthreads();
  }
  if (tid == 0) {
    FloatingLoad l;
    for (int c = 0; c < kLoadValues; ++c) load_part(l, c / 3)[c % 3] = s[c][0];
    out[b] = l;
  }
}

template <class T>
void upload_to(DeviceBlock& block, const std::vector<T>& v) {
  block.allocate(v.size() * sizeof(T));
  if (!v.empty())
    cuda_check(cudaMemcpy(block.as<void>(), v.data(), v.size() * sizeof(T), cudaMemcpyHostToDevice), "cudaMemcpy");
}

}  // namespace

void DeviceFloatingBodies::setup(const std::vector<int>& floating_of_mk, const std::vector<double>& particle_mass) {
  body_of_mk_ = floating_of_mk;
  bodies_ = 0;
  for (int b : floating_of_mk) bodies_ = std::max(bodies_, b + 1);
  if (!any()) return;
  if (particle_mass.size() < size_t(bodies_))
    fail("floating bodies: BackendSetup::floating_particle_mass holds ", particle_mass.size(), " bodies, expected ",
         bodies_);
  upload_to(body_of_mk_dev_, body_of_mk_);
  upload_to(particle_mass_, std::vector<double>(particle_mass.begin(), particle_mass.begin() + bodies_));
}

size_t DeviceFloatingBodies::upload_bytes(const ParticleArrays& p) const {
  if (!any()) return 0;
  size_t m = 0;
  for (size_t i = 0; i < p.size(); ++i)
    m += p.mk[i] < body_of_mk_.size() && body_of_mk_[p.mk[i]] >= 0 && p.type[i] != uint8_t(ParticleType::Fluid);
  return m * (sizeof(uint32_t) + sizeof(FloatingLoad)) +
         size_t(bodies_) * (sizeof(uint32_t) + 2 * sizeof(FloatingLoad) + sizeof(Vec3d)) + sizeof(uint32_t);
}

void DeviceFloatingBodies::upload(const ParticleArrays& p) {
  if (!any()) return;
  std::vector<std::vector<uint32_t>> of_body(static_cast<size_t>(bodies_));
  for (size_t i = 0; i < p.size(); ++i) {
    const int b = p.mk[i] < body_of_mk_.size() ? body_of_mk_[p.mk[i]] : -1;
    if (b >= 0 && p.type[i] != uint8_t(ParticleType::Fluid)) of_body[size_t(b)].push_back(uint32_t(i));
  }
  std::vector<uint32_t> list;
  slice_start_.assign(1, 0);
  for (const std::vector<uint32_t>& l : of_body) {
    list.insert(list.end(), l.begin(), l.end());
    slice_start_.push_back(uint32_t(list.size()));
  }
  count_ = uint32_t(list.size());
  upload_to(list_, list);
  upload_to(slices_, slice_start_);
  particle_loads_.allocate(std::max<size_t>(count_, 1) * sizeof(FloatingLoad));
  body_loads_.allocate(size_t(bodies_) * sizeof(FloatingLoad));
  centres_.allocate(size_t(bodies_) * sizeof(Vec3d));
  host_.allocate(size_t(bodies_) * (sizeof(Vec3d) + sizeof(FloatingLoad)));
}

void DeviceFloatingBodies::renumber(const uint32_t* inverse, cudaStream_t s) {
  if (any()) launch_renumber(list_.as<uint32_t>(), count_, inverse, s);
}

void DeviceFloatingBodies::loads(const InteractionArgs& a, const Vec3d* centres, int count, FloatingLoad* out,
                                 cudaStream_t s) {
  if (count != bodies_) fail("floating_loads: ", count, " bodies asked for, the GPU backend was set up with ", bodies_);
  Vec3d* host_centres = host_.as<Vec3d>();
  FloatingLoad* host_loads = reinterpret_cast<FloatingLoad*>(host_centres + bodies_);
  std::copy(centres, centres + count, host_centres);
  cuda_check(cudaMemcpyAsync(centres_.as<void>(), host_centres, size_t(count) * sizeof(Vec3d), cudaMemcpyHostToDevice, s),
             "cudaMemcpyAsync");
  if (count_ > 0)
    particle_loads_kernel<<<(count_ + kParticleBlock - 1) / kParticleBlock, kParticleBlock, 0, s>>>(
        a, list_.as<uint32_t>(), count_, slices_.as<uint32_t>(), bodies_,
        BodyTables{body_of_mk_dev_.as<int>(), int(body_of_mk_.size()), particle_mass_.as<double>()},
        centres_.as<Vec3d>(), particle_loads_.as<FloatingLoad>());
  body_loads_kernel<<<bodies_, kBodyBlock, 0, s>>>(particle_loads_.as<FloatingLoad>(), slices_.as<uint32_t>(),
                                                   body_loads_.as<FloatingLoad>());
  cuda_check(cudaMemcpyAsync(host_loads, body_loads_.as<void>(), size_t(count) * sizeof(FloatingLoad),
                             cudaMemcpyDeviceToHost, s),
             "cudaMemcpyAsync");
  cuda_check(cudaStreamSynchronize(s), "floating loads");
  cuda_check(cudaGetLastError(), "floating loads kernels");
  std::copy(host_loads, host_loads + count, out);
}

size_t DeviceFloatingBodies::device_bytes() const {
  return list_.bytes() + slices_.bytes() + particle_loads_.bytes() + body_loads_.bytes() + centres_.bytes() +
         body_of_mk_dev_.bytes() + particle_mass_.bytes();
}

}  // namespace sph

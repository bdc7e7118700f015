// The CUDA backend's host side: device memory, the sort (CUB radix sort, temporary storage
// allocated once), the launches of each pass and the one device->host copy per interaction.
#include "solver/cuda/cuda_backend.h"

#include <cub/device/device_radix_sort.cuh>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

#include "common/eos.h"
#include "common/error.h"
#include "solver/cuda/cuda_shifting.h"
#include "solver/cuda/neighbour_list.cuh"
#include "solver/physics/walls.h"

namespace sph {

void cuda_check(cudaError_t e, const char* what) {
  if (e != cudaSuccess) fail("CUDA error in ", what, ": ", cudaGetErrorString(e));
}

bool cuda_backend_device_present() {
  int count = 0;
  if (cudaGetDeviceCount(&count) != cudaSuccess) {
    cudaGetLastError();  // clear the error: no driver or no device is an answer, not a failure
    return false;
  }
  return count > 0;
}

std::unique_ptr<HaloBackend> make_cuda_backend() { return std::make_unique<CudaBackend>(); }

std::string select_cuda_device(int local_rank) {
  int count = 0;
  cuda_check(cudaGetDeviceCount(&count), "cudaGetDeviceCount");
  if (count < 1) fail("--device gpu: no CUDA device found (use --device cpu)");
  const int device = local_rank % count;
  cuda_check(cudaSetDevice(device), "cudaSetDevice");
  cudaDeviceProp prop;
  cuda_check(cudaGetDeviceProperties(&prop, device), "cudaGetDeviceProperties");
  return "GPU " + std::to_string(device) + " of " + std::to_string(count) + " (" + prop.name + ")";
}

namespace {

constexpr int kEventPool = 16;

template <class T>
void upload_vector(DeviceBlock& b, const std::vector<T>& v) {
  b.allocate(v.size() * sizeof(T));
  if (!v.empty()) cuda_check(cudaMemcpy(b.as<void>(), v.data(), v.size() * sizeof(T), cudaMemcpyHostToDevice), "upload");
}

template <class T>
std::vector<T> download_range(const DeviceBlock& b, size_t first, size_t count, cudaStream_t s) {
  std::vector<T> v(count);
  if (count)
    cuda_check(cudaMemcpyAsync(v.data(), b.as<T>() + first, count * sizeof(T), cudaMemcpyDeviceToHost, s),
               "download");
  return v;
}

// What upload() allocates on the device for n particles, in bytes (the list follows its
// allocations; keep them together): per particle id 4, mk 2, type 1, excl 1, pos, velrho,
// pos_pre, velrho_pre, acedrho 16 each, order 4; boundmode 1 and vel_visc 16 where the wall
// model has them, tau where SPS runs, the neighbour lists' counts 4 where they are on (the lists
// themselves are sized at their first build), the halo flag 1 on several MPI ranks; per boundary
// particle with a normal its normal and its bound_list slot; and CUB's sort storage (`sort_bytes`,
// queried before).
size_t upload_bytes(size_t n, size_t with_normals, bool boundmode, bool vel_visc, bool sps, bool list_counts,
                    bool halo, size_t sort_bytes) {
  size_t per = 4 + 2 + 1 + 1 + 5 * sizeof(float4) + 4;
  if (list_counts) per += 4;
  if (halo) per += 1;
  if (boundmode) per += 1;
  if (vel_visc) per += sizeof(float4);
  if (sps) per += sizeof(Sym3f);
  return n * per + with_normals * (sizeof(float3) + sizeof(uint32_t)) + sort_bytes;
}

// Refuses, before anything is allocated, a need beyond the device's free memory plus what
// `reusable` (blocks the allocations replace) holds.
void require_device_memory(size_t need, size_t reusable, const char* what) {
  size_t free_bytes = 0, total = 0;
  cuda_check(cudaMemGetInfo(&free_bytes, &total), "cudaMemGetInfo");
  const double gib = 1024.0 * 1024.0 * 1024.0;
  if (need > free_bytes + reusable)
    fail("the case needs ", double(need) / gib, " GiB of GPU memory (", what, "), the card has ",
         double(free_bytes + reusable) / gib, " GiB free of ", double(total) / gib,
         " GiB: use a coarser dp, a smaller domain or --device cpu");
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The host's double position of a device position, wrapped into the period on periodic axes
// (the device wraps only when it sorts).
Vec3d wrapped_position(const CellGrid& g, const float4& p) {
  return g.wrapped(absolute_position(g, p));
}

// The boundary particles' indices ordered by the cell of their ghost node x_b + 2 n_b (those
// without a normal last), so that the threads of a warp walk the same cells: the correction's
// loads are then shared by the warp instead of issued lane by lane. Halo copies (from owned_count
// on) take their owners' correction: they are not in the list.
std::vector<uint32_t> boundary_list_by_ghost_cell(const CellGrid& g, const ParticleArrays& p, size_t owned_count) {
  std::vector<std::pair<uint32_t, uint32_t>> keyed;
  for (size_t i = 0; i < owned_count; ++i) {
    if (p.type[i] == uint8_t(ParticleType::Fluid)) continue;
    const Vec3f n = p.normal[i];
    const uint32_t cell =
        wall_has_normal(n) ? uint32_t(g.cell_of(g.wrapped(mdbc_ghost_node(p.pos[i], n)))) : uint32_t(g.cell_count());
    keyed.emplace_back(cell, uint32_t(i));
  }
  std::stable_sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<uint32_t> list(keyed.size());
  for (size_t k = 0; k < keyed.size(); ++k) list[k] = keyed[k].second;
  return list;
}

// Where each downloaded array lies in the pinned staging (16-byte aligned offsets).
struct StagingLayout {
  size_t id = 0, mk = 0, type = 0, excl = 0, pos = 0, vr = 0, vr_pre = 0, boundmode = 0, normal = 0, list = 0, halo = 0;
  size_t total = 0;
};

StagingLayout staging_layout(size_t n, size_t slots, bool verlet, bool boundmode, bool normals, bool halo) {
  StagingLayout l;
  size_t at = 0;
  auto take = [&](size_t& off, size_t bytes) {
    off = at;
    at += (bytes + 15) / 16 * 16;
  };
  take(l.id, 4 * n);
  take(l.mk, 2 * n);
  take(l.type, n);
  take(l.excl, n);
  take(l.pos, 16 * n);
  take(l.vr, 16 * n);
  take(l.vr_pre, verlet ? 16 * n : 0);
  take(l.boundmode, boundmode ? n : 0);
  take(l.normal, normals ? 12 * slots : 0);
  take(l.list, normals ? 4 * slots : 0);
  take(l.halo, halo ? n : 0);
  l.total = at;
  return l;
}

// A download copied into the staging: what the unpacking needs, by value (it may run on
// another thread while the backend steps on).
struct StagedParticles {
  const char* base = nullptr;
  StagingLayout at;
  size_t n = 0, slots = 0;
  bool verlet = false, boundmode = false, normals = false, halo = false;
  CellGrid grid;
  EosCoeffs<float> eos;
};

template <class T>
const T* staged(const StagedParticles& s, size_t offset) {
  return reinterpret_cast<const T*>(s.base + offset);
}

void unpack(const StagedParticles& s, ParticleArrays& p) {
  const size_t n = s.n;
  const auto* id = staged<uint32_t>(s, s.at.id);
  const auto* mk = staged<uint16_t>(s, s.at.mk);
  const auto* type = staged<uint8_t>(s, s.at.type);
  const auto* excl = staged<uint8_t>(s, s.at.excl);
  const auto* pos = staged<float4>(s, s.at.pos);
  const auto* vr = staged<float4>(s, s.at.vr);
  const auto* vr_pre = staged<float4>(s, s.at.vr_pre);
  const auto* boundmode = staged<uint8_t>(s, s.at.boundmode);
  const auto* halo = staged<uint8_t>(s, s.at.halo);
  const auto kept = [&](size_t i) { return excl[i] == kExclNone && !(s.halo && halo[i]); };
  std::vector<Vec3f> normal;
  if (s.normals) {
    const auto* by_slot = staged<Vec3f>(s, s.at.normal);
    const auto* list = staged<uint32_t>(s, s.at.list);
    normal.assign(n, Vec3f{});  // fluid particles: none
    for (size_t t = 0; t < s.slots; ++t)
      if (list[t] < n) normal[list[t]] = by_slot[t];
  }
  size_t count = 0;
  for (size_t i = 0; i < n; ++i) count += kept(i);
  p = ParticleArrays{};
  p.resize(count, s.normals);
  p.press.resize(count);
  if (s.boundmode) p.boundmode.resize(count);
  if (s.verlet) {
    p.vel_prev.resize(count);
    p.rho_prev.resize(count);
  }
  size_t k = 0;
  for (size_t i = 0; i < n; ++i) {
    if (!kept(i)) continue;
    p.id[k] = id[i];
    p.pos[k] = wrapped_position(s.grid, pos[i]);
    p.vel[k] = Vec3f{vr[i].x, vr[i].y, vr[i].z};
    p.rho[k] = vr[i].w;
    p.type[k] = type[i];
    p.mk[k] = mk[i];
    p.press[k] = tait_pressure(s.eos, vr[i].w);
    if (s.normals) p.normal[k] = normal[i];
    if (s.boundmode) p.boundmode[k] = boundmode[i];
    if (s.verlet) {
      p.vel_prev[k] = Vec3f{vr_pre[i].x, vr_pre[i].y, vr_pre[i].z};
      p.rho_prev[k] = vr_pre[i].w;
    }
    ++k;
  }
}

}  // namespace

CudaBackend::CudaBackend() {
  // A blocking stream: it orders itself after the legacy default stream (cudaMemcpy/cudaMemset).
  cuda_check(cudaStreamCreate(&stream_), "cudaStreamCreate");
  cuda_check(cudaMallocHost(&host_scalars_, sizeof(DeviceScalars)), "cudaMallocHost");
  cuda_check(cudaMallocHost(&host_health_, sizeof(HealthSums)), "cudaMallocHost");
  cuda_check(cudaMallocHost(&host_counts_, kBoundModeCount * sizeof(uint32_t)), "cudaMallocHost");
  cuda_check(cudaMallocHost(&host_list_totals_, sizeof(ListTotals)), "cudaMallocHost");
  std::fill(host_counts_, host_counts_ + kBoundModeCount, 0u);
  cuda_check(cudaEventCreateWithFlags(&counts_ready_, cudaEventDisableTiming), "cudaEventCreate");
  cuda_check(cudaEventCreateWithFlags(&download_done_, cudaEventDisableTiming), "cudaEventCreate");
  cuda_check(cudaEventCreateWithFlags(&halo_staged_, cudaEventDisableTiming), "cudaEventCreate");
  cuda_check(cudaMallocHost(&host_displacement_, sizeof(unsigned long long)), "cudaMallocHost");
  cuda_check(cudaEventCreateWithFlags(&interior_done_, cudaEventDisableTiming), "cudaEventCreate");
  cuda_check(cudaMallocHost(&host_interior_, sizeof(uint32_t)), "cudaMallocHost");
  for (int k = 0; k < kEventPool; ++k) {
    cudaEvent_t e;
    cuda_check(cudaEventCreate(&e), "cudaEventCreate");
    free_events_.push_back(e);
  }
  pending_.reserve(kEventPool / 2);
  scalars_.allocate(sizeof(DeviceScalars));
  health_.allocate(sizeof(HealthSums));
  list_totals_.allocate(sizeof(ListTotals));
  displacement_.allocate(sizeof(unsigned long long));
}

CudaBackend::~CudaBackend() {
  if (stream_) cudaStreamSynchronize(stream_);
  for (const PendingTiming& t : pending_) {
    cudaEventDestroy(t.begin);
    cudaEventDestroy(t.end);
  }
  for (cudaEvent_t e : free_events_) cudaEventDestroy(e);
  if (host_scalars_) cudaFreeHost(host_scalars_);
  if (host_health_) cudaFreeHost(host_health_);
  if (host_counts_) cudaFreeHost(host_counts_);
  if (host_list_totals_) cudaFreeHost(host_list_totals_);
  if (counts_ready_) cudaEventDestroy(counts_ready_);
  if (download_done_) cudaEventDestroy(download_done_);
  if (halo_staged_) cudaEventDestroy(halo_staged_);
  if (host_displacement_) cudaFreeHost(host_displacement_);
  if (interior_done_) cudaEventDestroy(interior_done_);
  if (host_interior_) cudaFreeHost(host_interior_);
  if (stream_) cudaStreamDestroy(stream_);
}

void CudaBackend::setup(const BackendSetup& s) {
  setup_ = s;
  floating_.setup(s.floating_of_mk, s.floating_particle_mass);
  const PhysicsParams& p = s.physics;
  int motion_slots = 0;
  for (int slot : s.motion_of_mk) motion_slots = std::max(motion_slots, slot + 1);
  if (wall_uses_acceleration(p.bound) && motion_slots > kMotionsPerLaunch)
    fail("the GPU backend's new mDBC takes at most ", kMotionsPerLaunch, " moving bodies, the case has ",
         motion_slots, " (use --device cpu)");
  reset_fluid_body_forces(p);
  grid_ = backend_cell_grid(p, gpu_cell_reach(p.dim));
  list_allowed_ = list_on_ = list_valid_ = false;
  if (s.neighbour_list != NeighbourListMode::Off) {
    if (!(s.list_skin > 0)) fail("the neighbour lists' skin must be a positive fraction of 2h, got ", s.list_skin);
    const double support = 2.0 * double(p.h);
    skin_ = s.list_skin * support;
    list_grid_ = list_build_grid(grid_);
    list_support2_ = float((support + skin_) * (support + skin_));
    list_allowed_ = true;
    if (const char* why = list_grid_refusal(grid_, support, skin_)) refuse_lists(why);
  }
  const uint64_t nc = uint64_t(grid_.nc[0]) * grid_.nc[1] * grid_.nc[2];
  if (nc >= (uint64_t(1) << kCellIndexBits))
    fail("the simulation domain has ", nc, " cells of ", 2.0 / grid_.reach, "h; the GPU backend takes at most 2^",
         kCellIndexBits, " - 1");
  check_backend_setup(s);
  variant_ = select_variant(p);
  cell_bits_ = 1;
  while ((uint64_t(1) << cell_bits_) <= nc) ++cell_bits_;  // keys 0..nc (nc: flagged)
  require_device_memory((nc + 2) * sizeof(uint32_t) + nc, cell_start_.bytes() + cell_has_fluid_.bytes(),
                        "the cell list: 5 bytes per cell of the simulation domain");
  cell_start_.allocate((nc + 2) * sizeof(uint32_t));
  cell_has_fluid_.allocate(nc);
  upload_vector(motion_of_mk_, s.motion_of_mk);
  mk_count_ = int(s.motion_of_mk.size());
  mdbc_counts_.allocate(kBoundModeCount * sizeof(uint32_t));
  cuda_check(cudaMemset(mdbc_counts_.as<void>(), 0, kBoundModeCount * sizeof(uint32_t)), "cudaMemset");
}

DeviceParticles CudaBackend::view() const {
  DeviceParticles d;
  d.id = id_.as<uint32_t>();
  d.mk = mk_.as<uint16_t>();
  d.type = type_.as<uint8_t>();
  d.excl = excl_.as<uint8_t>();
  d.pos = pos_.as<float4>();
  d.velrho = velrho_.as<float4>();
  d.pos_pre = pos_pre_.as<float4>();
  d.velrho_pre = velrho_pre_.as<float4>();
  d.acedrho = acedrho_.as<float4>();
  d.normal = normal_.as<float3>();
  d.tau = tau_.as<Sym3f>();
  d.boundmode = boundmode_.as<uint8_t>();
  d.vel_visc = vel_visc_.as<float4>();
  d.halo = halo_.as<uint8_t>();
  d.n = n_;
  return d;
}

InteractionArgs CudaBackend::walk_args() const {
  InteractionArgs a;
  a.p = setup_.physics;
  a.grid = grid_;
  a.d = view();
  a.cell_start = cell_start_.as<uint32_t>();
  a.cell_has_fluid = cell_has_fluid_.as<uint8_t>();
  a.drift = list_on_ && list_valid_ ? float(drift_bound_) : 0.f;
  return a;
}

IntegrationArgs CudaBackend::integration_args() const {
  IntegrationArgs a;
  a.p = setup_.physics;
  a.body = body_forces_;
  a.grid = grid_;
  a.limits = setup_.exclusion;
  a.d = view();
  a.scalars = scalars_.as<DeviceScalars>();
  return a;
}

// CUB's temporary storage for the sort of n keys of `bits` bits (a size query: nothing is read).
static size_t sort_storage_bytes(uint32_t n, int bits, cudaStream_t s) {
  size_t bytes = 0;
  cub::DoubleBuffer<uint32_t> keys(nullptr, nullptr), values(nullptr, nullptr);
  cuda_check(cub::DeviceRadixSort::SortPairs(nullptr, bytes, keys, values, int(n), 0, bits, s),
             "cub::DeviceRadixSort::SortPairs (size query)");
  return bytes;
}

size_t CudaBackend::sort_scratch_bytes(size_t n) const {
  return std::max(sort_storage_bytes(uint32_t(n), cell_bits_, stream_), sort_storage_bytes(uint32_t(n), 1, stream_));
}

void CudaBackend::check_upload_memory(const ParticleArrays& p, bool halo) const {
  const size_t n = p.size();
  size_t bound = 0;
  if (p.normal.size() == n)
    for (size_t i = 0; i < n; ++i) bound += p.type[i] != uint8_t(ParticleType::Fluid);
  const BoundModel model = setup_.physics.bound;
  const size_t sort = sort_scratch_bytes(n);
  const size_t need = upload_bytes(n, bound, wall_has_boundmode(model), wall_has_tangential(model),
                                   setup_.physics.sps, list_on_, halo, sort) +
                      floating_.upload_bytes(p);
  size_t held = floating_.device_bytes();
  for (const DeviceBlock* d : {&id_, &mk_, &type_, &excl_, &pos_, &velrho_, &pos_pre_, &velrho_pre_, &acedrho_,
                               &normal_, &tau_, &order_, &sort_temp_, &boundmode_, &vel_visc_, &bound_list_, &list_,
                               &list_count_, &halo_})
    held += d->bytes();
  char what[160];
  std::snprintf(what, sizeof what, "%zu particles at %.0f bytes each, with the sort's storage", n,
                n ? double(need) / double(n) : 0.0);
  require_device_memory(need, held, what);
}

void CudaBackend::upload(const ParticleArrays& p) { upload_particles(p, p.size()); }

void CudaBackend::upload_with_halo(const ParticleArrays& p, size_t owned_count) {
  if (owned_count > p.size()) fail("upload_with_halo: ", owned_count, " owned particles of ", p.size());
  upload_particles(p, owned_count);
}

void CudaBackend::upload_particles(const ParticleArrays& p, size_t owned_count) {
  flagged_at_tail_ = false;
  const size_t n = p.size();
  if (n >= (size_t(1) << kCellIndexBits))  // indices travel with 2 bits of type (neighbour_walk.cuh)
    fail("the GPU backend holds at most 2^", kCellIndexBits, " - 1 particles, the case has ", n);
  n_ = capacity_ = uint32_t(n);
  corrector_stage_next_ = false;
  list_on_ = list_allowed_;
  list_valid_ = rebuild_due_ = false;
  drift_bound_ = last_increment_ = speed_all_ = max_ace_ = 0;
  if (list_on_ && n >= kListMaxParticles) {
    refuse_lists("the case has " + std::to_string(n) + " particles, the lists index at most 2^" +
                 std::to_string(kListIndexBits) + " - 1");
    list_on_ = false;
  }
  if (!list_on_) {
    list_.release();
    list_count_.release();
  }
  check_upload_memory(p, owned_count < n);
  std::vector<float4> pos(n), vr(n), vr_pre(n);
  const bool has_prev = p.vel_prev.size() == n && p.rho_prev.size() == n;
  for (size_t i = 0; i < n; ++i) {
    pos[i] = cell_position(grid_, p.pos[i], p.type[i]);
    vr[i] = make_float4(p.vel[i].x, p.vel[i].y, p.vel[i].z, p.rho[i]);
    vr_pre[i] = has_prev ? make_float4(p.vel_prev[i].x, p.vel_prev[i].y, p.vel_prev[i].z, p.rho_prev[i]) : vr[i];
  }
  upload_vector(id_, p.id);
  upload_vector(mk_, p.mk);
  upload_vector(type_, p.type);
  upload_vector(pos_, pos);
  upload_vector(velrho_, vr);
  upload_vector(pos_pre_, pos);
  upload_vector(velrho_pre_, vr_pre);
  // Normals never change on the device, and only boundary particles have them: they are kept in
  // the order of bound_list_ (slot t: particle bound_list_[t], renumbered after every sort),
  // which the correction walks, so they are never permuted.
  has_normals_ = p.normal.size() == n;
  const BoundModel bound = setup_.physics.bound;
  require_wall_normals(bound, has_normals_);
  if (has_normals_) {
    const std::vector<uint32_t> list = boundary_list_by_ghost_cell(grid_, p, owned_count);
    std::vector<Vec3f> normals(list.size());
    for (size_t t = 0; t < list.size(); ++t) normals[t] = p.normal[list[t]];
    upload_vector(bound_list_, list);
    upload_vector(normal_, normals);
    bound_count_ = uint32_t(list.size());
  } else {
    bound_list_.release();
    normal_.release();
    bound_count_ = 0;
  }
  if (wall_has_boundmode(bound))
    upload_vector(boundmode_, p.boundmode.size() == n ? p.boundmode : std::vector<uint8_t>(n, kBoundModeDbc));
  else
    boundmode_.release();
  if (wall_has_tangential(bound)) {  // t_b = v_b until the first correction, and the mass beside it
    std::vector<float4> vv(n);
    for (size_t i = 0; i < n; ++i) {
      const uint8_t mode = p.boundmode.size() == n ? p.boundmode[i] : kBoundModeDbc;
      vv[i] = make_float4(p.vel[i].x, p.vel[i].y, p.vel[i].z, wall_mass(mode, setup_.physics.mass_bound));
    }
    upload_vector(vel_visc_, vv);
  } else {
    vel_visc_.release();
  }
  excl_.allocate(n);
  acedrho_.allocate(n * sizeof(float4));
  cuda_check(cudaMemset(excl_.as<void>(), 0, n), "cudaMemset");
  cuda_check(cudaMemset(acedrho_.as<void>(), 0, n * sizeof(float4)), "cudaMemset");
  if (setup_.physics.sps) {
    tau_.allocate(n * sizeof(Sym3f));
    cuda_check(cudaMemset(tau_.as<void>(), 0, n * sizeof(Sym3f)), "cudaMemset");
  } else {
    tau_.release();
  }
  order_.allocate(n * 4);
  if (list_on_) list_count_.allocate(n * 4);
  halo_count_ = uint32_t(n - owned_count);
  if (halo_count_ > 0) {
    halo_.allocate(n);
    cuda_check(cudaMemset(halo_.as<void>(), 0, owned_count), "cudaMemset");
    cuda_check(cudaMemset(halo_.as<char>() + owned_count, 1, halo_count_), "cudaMemset");
  } else {
    halo_.release();
  }
  cuda_check(cudaMemset(scalars_.as<void>(), 0, sizeof(DeviceScalars)), "cudaMemset");
  sort_temp_.allocate(std::max<size_t>(sort_scratch_bytes(n), 1));

  staging_.allocate(staging_layout(n, has_normals_ ? bound_count_ : 0, setup_.algorithm == StepAlgorithm::Verlet,
                                   !boundmode_.empty(), has_normals_, !halo_.empty())
                        .total);

  floating_.upload(p);
  launch_flag_fluid(integration_args(), stream_);
  cuda_check(cudaStreamSynchronize(stream_), "upload");
  cuda_check(cudaGetLastError(), "upload kernels");
}

void CudaBackend::reserve_particles(size_t count) {
  if (count <= capacity_) return;
  if (count >= (size_t(1) << kCellIndexBits))
    fail("the GPU backend holds at most 2^", kCellIndexBits, " - 1 particles, the rank needs ", count);
  // Headroom, so that the arrivals of the next steps fit without another reallocation.
  const size_t cap = std::min(count + count / 8 + 1024, (size_t(1) << kCellIndexBits) - 1);
  const auto grow = [&](DeviceBlock& b, size_t elem, bool keep) {
    if (b.empty()) return;
    DeviceBlock bigger;
    bigger.allocate(cap * elem);
    if (keep && n_)
      cuda_check(cudaMemcpyAsync(bigger.as<void>(), b.as<void>(), size_t(n_) * elem, cudaMemcpyDeviceToDevice, stream_),
                 "cudaMemcpyAsync");
    b.swap(bigger);  // the old block's cudaFree waits for the copy
  };
  grow(id_, 4, true);
  grow(mk_, 2, true);
  grow(type_, 1, true);
  grow(excl_, 1, true);
  grow(pos_, 16, true);
  grow(velrho_, 16, true);
  grow(pos_pre_, 16, true);
  grow(velrho_pre_, 16, true);
  grow(boundmode_, 1, true);
  grow(vel_visc_, 16, true);
  grow(tau_, sizeof(Sym3f), true);
  grow(halo_, 1, true);
  grow(acedrho_, 16, false);  // dead between an interaction's readers and the next one (see sort_and_permute)
  grow(order_, 4, false);
  if (list_on_) grow(list_count_, 4, false);
  const size_t sort = sort_scratch_bytes(cap);
  if (sort > sort_temp_.bytes()) sort_temp_.allocate(sort);
  capacity_ = uint32_t(cap);
}

Backend::PendingDownload CudaBackend::begin_download() {
  const auto t0 = std::chrono::steady_clock::now();
  StagedParticles s;
  s.n = n_;
  s.slots = has_normals_ ? bound_count_ : 0;
  s.verlet = setup_.algorithm == StepAlgorithm::Verlet;
  s.boundmode = !boundmode_.empty();
  s.normals = has_normals_;
  s.halo = !halo_.empty();
  s.at = staging_layout(s.n, s.slots, s.verlet, s.boundmode, s.normals, s.halo);
  s.grid = grid_;
  s.eos = setup_.physics.eos;
  if (s.at.total > staging_.bytes()) staging_.allocate(s.at.total);  // upload() sized it: n only shrinks
  s.base = staging_.data();
  char* h = staging_.data();
  auto copy = [&](const DeviceBlock& b, size_t offset, size_t bytes) {
    if (bytes)
      cuda_check(cudaMemcpyAsync(h + offset, b.as<void>(), bytes, cudaMemcpyDeviceToHost, stream_), "cudaMemcpyAsync");
  };
  copy(id_, s.at.id, 4 * s.n);
  copy(mk_, s.at.mk, 2 * s.n);
  copy(type_, s.at.type, s.n);
  copy(excl_, s.at.excl, s.n);
  copy(pos_, s.at.pos, 16 * s.n);
  copy(velrho_, s.at.vr, 16 * s.n);
  if (s.verlet) copy(velrho_pre_, s.at.vr_pre, 16 * s.n);
  if (s.boundmode) copy(boundmode_, s.at.boundmode, s.n);
  if (s.normals) {
    copy(normal_, s.at.normal, 12 * s.slots);
    copy(bound_list_, s.at.list, 4 * s.slots);
  }
  if (s.halo) copy(halo_, s.at.halo, s.n);
  cuda_check(cudaEventRecord(download_done_, stream_), "cudaEventRecord");
  timings_.transfer += seconds_since(t0);
  const cudaEvent_t done = download_done_;
  return [s, done](ParticleArrays& p) {
    cuda_check(cudaEventSynchronize(done), "download");
    unpack(s, p);
  };
}

void CudaBackend::download(ParticleArrays& p) {
  PendingDownload finish = begin_download();
  const auto t0 = std::chrono::steady_clock::now();
  finish(p);
  timings_.transfer += seconds_since(t0);
}

void CudaBackend::sort_and_permute(int end_bit, bool with_cell_starts) {
  flagged_at_tail_ = false;
  list_valid_ = false;  // the entries' indices are of the old order
  uint32_t* k = sort_keys();
  launch_iota(k + 2 * size_t(n_), n_, stream_);
  cub::DoubleBuffer<uint32_t> keys(k, k + n_), values(k + 2 * size_t(n_), k + 3 * size_t(n_));
  size_t bytes = sort_temp_.bytes();
  cuda_check(cub::DeviceRadixSort::SortPairs(sort_temp_.as<void>(), bytes, keys, values, int(n_), 0, end_bit, stream_),
             "cub::DeviceRadixSort::SortPairs");
  cuda_check(cudaMemcpyAsync(order_.as<void>(), values.Current(), size_t(n_) * 4, cudaMemcpyDeviceToDevice, stream_),
             "cudaMemcpyAsync");
  if (with_cell_starts)
    launch_cell_starts(keys.Current(), n_, uint32_t(grid_.cell_count() + 1), cell_start_.as<uint32_t>(), stream_);
  // From here on the keys and values are dead: acedrho_'s block is the scratch of the reorder.
  permute_via_scratch(id_, 4);
  permute_via_scratch(mk_, 2);
  permute_via_scratch(type_, 1);
  permute_via_scratch(excl_, 1);
  permute_via_scratch(pos_, 16);
  permute_via_scratch(velrho_, 16);
  permute_via_scratch(pos_pre_, 16);
  permute_via_scratch(velrho_pre_, 16);
  permute_via_scratch(boundmode_, 1);
  permute_via_scratch(vel_visc_, 16);
  permute_via_scratch(halo_, 1);
  // acedrho and tau are recomputed by the next interaction before anything reads them.
  if (bound_count_ > 0 || floating_.any()) {
    uint32_t* inverse = acedrho_.as<uint32_t>();
    launch_invert_order(order_.as<uint32_t>(), n_, inverse, stream_);
    launch_renumber(bound_list_.as<uint32_t>(), bound_count_, inverse, stream_);
    floating_.renumber(inverse, stream_);
  }
}

void CudaBackend::permute_via_scratch(DeviceBlock& a, size_t elem) {
  if (a.empty()) return;
  launch_gather(a.as<void>(), acedrho_.as<void>(), elem, order_.as<uint32_t>(), n_, stream_);
  if (elem == 16 && a.bytes() == acedrho_.bytes()) {
    a.swap(acedrho_);
  } else {
    cuda_check(cudaMemcpyAsync(a.as<void>(), acedrho_.as<void>(), size_t(n_) * elem, cudaMemcpyDeviceToDevice, stream_),
               "cudaMemcpyAsync");
  }
}

void CudaBackend::build_neighbours() {
  if (list_on_) ++list_stats_.steps;
  if (lists_current()) return;  // no sort: the particles keep their indices and their cells
  time_begin(Pass::Neighbours);
  launch_cell_keys(grid_, view(), sort_keys(), stream_);
  sort_and_permute(cell_bits_, true);
  cuda_check(cudaMemsetAsync(cell_has_fluid_.as<void>(), 0, cell_has_fluid_.bytes(), stream_), "cudaMemsetAsync");
  launch_cell_fluid_flags(view(), cell_start_.as<uint32_t>(), uint32_t(grid_.cell_count()),
                          cell_has_fluid_.as<uint8_t>(), stream_);
  if (list_on_) build_lists();
  time_end();
}

// Two particles approach each other by at most twice the bound; the look-ahead of half the last
// step covers the Symplectic corrector's interaction, half a step on.
bool CudaBackend::lists_current() const {
  return list_on_ && list_valid_ && !rebuild_due_ && 2.0 * (drift_bound_ + 0.5 * last_increment_) <= skin_;
}

void CudaBackend::refuse_lists(const std::string& why) {
  if (setup_.neighbour_list == NeighbourListMode::On) fail("--neighbour-list on: not available here: ", why);
  std::fprintf(stderr, "solve: neighbour lists off (%s): the interaction walks the cells\n", why.c_str());
  list_on_ = list_allowed_ = false;
}

void CudaBackend::build_lists() {
  ListBuildArgs b;
  b.build = list_grid_;
  b.cell_start = cell_start_.as<uint32_t>();
  b.cell_has_fluid = cell_has_fluid_.as<uint8_t>();
  b.pos = pos_.as<float4>();
  b.n = n_;
  b.support2 = list_support2_;
  b.count = list_count_.as<uint32_t>();
  b.totals = list_totals_.as<ListTotals>();
  const size_t stride = std::max<size_t>((size_t(n_) + 31) / 32 * 32, 32);
  b.stride = uint32_t(stride);
  for (int pass = 0; pass < 2; ++pass) {
    b.list = list_.as<uint32_t>();
    b.rows = uint32_t(std::min<size_t>(list_.bytes() / (stride * sizeof(uint32_t)), UINT32_MAX));
    cuda_check(cudaMemsetAsync(b.totals, 0, sizeof(ListTotals), stream_), "cudaMemsetAsync");
    launch_list_build(b, stream_);
    cuda_check(cudaMemcpyAsync(host_list_totals_, b.totals, sizeof(ListTotals), cudaMemcpyDeviceToHost, stream_),
               "cudaMemcpyAsync");
    cuda_check(cudaStreamSynchronize(stream_), "neighbour list build");  // the one sync of a rebuild
    const ListTotals t = *host_list_totals_;
    if (t.max_count <= b.rows) {
      list_stride_ = b.stride;
      list_valid_ = true;
      rebuild_due_ = false;
      drift_bound_ = last_increment_ = 0;
      ++list_stats_.rebuilds;
      list_entry_means_ += n_ ? double(t.entries) / double(n_) : 0.0;
      list_stats_.max_entries = std::max(list_stats_.max_entries, t.max_count);
      return;
    }
    // A list outgrew the rows: room for a fifth more entries than now (so that a slowly growing
    // maximum does not reallocate at every rebuild), or where that does not fit, what it needs.
    const size_t need = size_t(t.max_count) * stride * sizeof(uint32_t), want = need + need / 5;
    size_t free_bytes = 0, total = 0;
    cuda_check(cudaMemGetInfo(&free_bytes, &total), "cudaMemGetInfo");
    const size_t room = free_bytes + list_.bytes();
    list_.release();
    if (need > room || pass == 1) {
      char why[200];
      std::snprintf(why, sizeof why, "the lists need %.0f MB (%u entries a particle), the card has %.0f MB free",
                    double(need) / 1e6, t.max_count, double(room) / 1e6);
      list_count_.release();
      refuse_lists(why);
      return;
    }
    list_.allocate(want <= room ? want : need);
  }
}

void CudaBackend::add_drift(double dt) {
  if (!list_on_) return;
  // The fluid's largest acceleration with the body forces (gravity, accinputs) added back.
  double body = norm(Vec3d(body_forces_.gravity));
  for (int k = 0; k < body_forces_.count; ++k) body = std::max(body, norm(Vec3d(body_forces_.accel[k])));
  double inc = (speed_all_ + (max_ace_ + body) * dt) * dt;
  if (setup_.physics.shifting.mode != ShiftMode::None) inc += double(setup_.physics.shifting.max_dist);
  drift_bound_ += inc;
  last_increment_ = inc;
}

NeighbourListStats CudaBackend::neighbour_list_stats() const {
  NeighbourListStats s = list_stats_;
  s.used = list_stats_.rebuilds > 0;
  s.mean_entries = s.rebuilds ? list_entry_means_ / double(s.rebuilds) : 0.0;
  s.bytes = list_.bytes() + list_count_.bytes();
  s.particles = n_;
  return s;
}

// Positions stay relative to their sorted cell through the integration (cuda_integrate.cu), so the
// predictor's list serves the corrector (backend.h says what that costs in accuracy).
// Measured on an H200 (docs/PERFORMANCE.md, v14): examples/06 at dp 0.0125 9 % and the 2D still
// water at dp 0.005 29 % shorter than with a second build.
void CudaBackend::refresh_neighbours() {}

void CudaBackend::boundary_correction(Stage stage, const MotionStep* motions, int motion_count) {
  // The original mDBC corrects before the predictor only (docs/DESIGN.md section 5.10).
  if (!wall_corrects(setup_.physics.bound, stage)) return;
  time_begin(Pass::BoundaryCorrection);
  MotionBatch m;  // setup() checked that every slot fits one batch (new mDBC)
  m.count = std::min(motion_count, kMotionsPerLaunch);
  for (int k = 0; k < m.count; ++k) m.steps[k] = motions[k];
  InteractionArgs a = walk_args();
  cuda_check(cudaMemsetAsync(mdbc_counts_.as<void>(), 0, kBoundModeCount * sizeof(uint32_t), stream_),
             "cudaMemsetAsync");
  launch_mdbc(a, m, motion_of_mk_.as<int>(), mk_count_, bound_list_.as<uint32_t>(), bound_count_,
              mdbc_counts_.as<uint32_t>(), stream_);
  time_end();
  // The counts go to pinned memory behind the correction, so that boundmode_counts() waits for
  // the correction only, not for the stage's interaction queued after it.
  cuda_check(cudaMemcpyAsync(host_counts_, mdbc_counts_.as<void>(), kBoundModeCount * sizeof(uint32_t),
                             cudaMemcpyDeviceToHost, stream_),
             "cudaMemcpyAsync");
  cuda_check(cudaEventRecord(counts_ready_, stream_), "cudaEventRecord");
}

bool CudaBackend::boundmode_counts(uint64_t (&counts)[kBoundModeCount]) const {
  if (!wall_has_boundmode(setup_.physics.bound)) return false;
  cuda_check(cudaEventSynchronize(counts_ready_), "boundmode_counts");
  for (int k = 0; k < kBoundModeCount; ++k) counts[k] = host_counts_[k];
  return true;
}

InteractionResult CudaBackend::interact() {
  launch_interaction_part(nullptr, false, true);
  return finish_interaction();
}

void CudaBackend::launch_interaction_part(const SlabInterior* band, bool inside, bool clear) {
  time_begin(Pass::Interaction);
  DeviceScalars* dev = scalars_.as<DeviceScalars>();
  if (clear) cuda_check(cudaMemsetAsync(dev, 0, kStageScalarBytes, stream_), "cudaMemsetAsync");
  InteractionArgs a = walk_args();
  a.dt_all_particles = setup_.dt_all_particles;
  a.out = dev;
  if (list_on_ && list_valid_) {
    a.list = list_.as<uint32_t>();
    a.list_count = list_count_.as<uint32_t>();
    a.list_stride = list_stride_;
  }
  if (band) {
    a.band_axis = band->axis;
    a.band_inside = inside;
    a.band_lo = band->lo;
    a.band_hi = band->hi;
  }
  launch_interaction(variant_, a, stream_);
  time_end();
}

size_t CudaBackend::interact_interior(const SlabInterior& band, const std::function<void()>& progress) {
  if (setup_.physics.sps) fail("interact_interior: the SPS turbulence model cannot split the interaction");
  if (interior_band_) fail("interact_interior: called twice without interact_rest()");
  interior_band_ = band;
  launch_interaction_part(&*interior_band_, true, true);
  DeviceScalars* dev = scalars_.as<DeviceScalars>();
  cuda_check(cudaMemcpyAsync(host_interior_, &dev->interior, sizeof(uint32_t), cudaMemcpyDeviceToHost, stream_),
             "cudaMemcpyAsync");
  cuda_check(cudaEventRecord(interior_done_, stream_), "cudaEventRecord");
  // The halo's messages move on while the device computes the interior (MPI progresses only in its calls).
  cudaError_t e;
  while ((e = cudaEventQuery(interior_done_)) == cudaErrorNotReady) progress();
  cuda_check(e, "interior interaction");
  return *host_interior_;
}

InteractionResult CudaBackend::interact_rest() {
  if (!interior_band_) fail("interact_rest: without interact_interior() first");
  launch_interaction_part(&*interior_band_, false, false);  // the maxima and counts add to the interior's
  interior_band_.reset();
  return finish_interaction();
}

InteractionResult CudaBackend::finish_interaction() {
  DeviceScalars* dev = scalars_.as<DeviceScalars>();
  if (corrector_stage_next_) {
    // The corrector's interaction: its reductions choose no dt, and particles the predictor
    // flagged are skipped by the corrector until a sort puts them in the flagged bucket and
    // the interaction after it reports them. So no sync here: one device->host sync per step.
    corrector_stage_next_ = false;
    return InteractionResult{};
  }
  // The one device->host sync of the step: dt reductions and the flagged count.
  cuda_check(cudaMemcpyAsync(host_scalars_, dev, sizeof(DeviceScalars), cudaMemcpyDeviceToHost, stream_),
             "cudaMemcpyAsync");
  cuda_check(cudaStreamSynchronize(stream_), "interaction");
  cuda_check(cudaGetLastError(), "interaction kernels");
  drain_timings();
  const DeviceScalars s = *host_scalars_;
  InteractionResult r;
  r.reductions.max_ace = std::sqrt(double(float_of(s.max_ace2)));
  r.reductions.max_vel = std::sqrt(double(float_of(s.max_vel2)));
  r.reductions.max_visc = double(float_of(s.max_visc));
  r.flagged = n_ > 0 ? n_ - s.active - s.halo_flagged : 0;
  active_ = n_ > 0 ? s.active : 0;
  flagged_at_tail_ = true;
  // The lists' inputs; particles flagged since the last sort are dropped by the next build.
  speed_all_ = std::sqrt(double(float_of(s.max_speed2_all)));
  max_ace_ = r.reductions.max_ace;
  if (s.newly_flagged) rebuild_due_ = true;  // the lists serve on until then
  cuda_check(cudaMemsetAsync(reinterpret_cast<char*>(dev) + kStageScalarBytes, 0,
                             sizeof(DeviceScalars) - kStageScalarBytes, stream_),
             "cudaMemsetAsync");
  return r;
}

std::vector<ProbeSample> CudaBackend::probe(const std::vector<Vec3d>& points, double dry_threshold) {
  const size_t count = points.size();
  if (count == 0) return {};
  if (points != probe_uploaded_) {  // the same points every call of a run: one upload
    if (probe_points_.bytes() < count * sizeof(Vec3d)) {
      probe_points_.allocate(count * sizeof(Vec3d));
      probe_out_.allocate(count * sizeof(ShepardValue<float>));
      probe_host_.allocate(count * sizeof(ShepardValue<float>));
    }
    cuda_check(cudaMemcpyAsync(probe_points_.as<void>(), points.data(), count * sizeof(Vec3d), cudaMemcpyHostToDevice,
                               stream_),
               "cudaMemcpyAsync");
    cuda_check(cudaStreamSynchronize(stream_), "probe upload");  // `points` is pageable host memory
    probe_uploaded_ = points;
  }
  InteractionArgs a = walk_args();
  auto* host = probe_host_.as<ShepardValue<float>>();
  launch_probe(a, probe_points_.as<Vec3d>(), uint32_t(count), float(dry_threshold),
               probe_out_.as<ShepardValue<float>>(), stream_);
  cuda_check(cudaMemcpyAsync(host, probe_out_.as<void>(), count * sizeof(ShepardValue<float>),
                             cudaMemcpyDeviceToHost, stream_),
             "cudaMemcpyAsync");
  cuda_check(cudaStreamSynchronize(stream_), "probe");
  cuda_check(cudaGetLastError(), "probe kernel");
  std::vector<ProbeSample> out(count);
  for (size_t k = 0; k < count; ++k) out[k] = probe_sample(host[k]);
  return out;
}

void CudaBackend::move_boundaries(const MotionStep* motions, int motion_count) {
  for (int first = 0; first < motion_count; first += kMotionsPerLaunch) {
    MotionBatch b;
    b.first = first;
    b.count = std::min(kMotionsPerLaunch, motion_count - first);
    for (int k = 0; k < b.count; ++k) b.steps[k] = motions[first + k];
    launch_move_boundaries(grid_, view(), motion_of_mk_.as<int>(), mk_count_, b, stream_);
  }
}

void CudaBackend::symplectic_predictor(double dt, const MotionStep* motions, int motion_count) {
  flagged_at_tail_ = false;
  time_begin(Pass::Integration);
  add_drift(dt);
  launch_symplectic_predictor(integration_args(), dt, stream_);
  move_boundaries(motions, motion_count);
  time_end();
  corrector_stage_next_ = true;
}

void CudaBackend::symplectic_corrector(double dt, const MotionStep* motions, int motion_count) {
  flagged_at_tail_ = false;
  if (setup_.physics.shifting.mode != ShiftMode::None) {  // cuda_shifting.cu: adds the shift to x^n
    time_begin(Pass::Shifting);
    launch_shifting(ShiftingArgs{setup_.physics, grid_, view(), cell_start_.as<uint32_t>(), walk_args().drift}, dt,
                    stream_);
    time_end();
  }
  time_begin(Pass::Integration);
  launch_symplectic_corrector(integration_args(), dt, stream_);
  move_boundaries(motions, motion_count);
  time_end();
}

void CudaBackend::verlet_update(double dt, bool euler, const MotionStep* motions, int motion_count) {
  flagged_at_tail_ = false;
  time_begin(Pass::Integration);
  add_drift(dt);
  launch_verlet(integration_args(), dt, euler, stream_);
  move_boundaries(motions, motion_count);
  time_end();
}

uint64_t CudaBackend::collect_excluded(std::vector<ExcludedParticle>& out) {
  const auto t0 = std::chrono::steady_clock::now();
  uint32_t f = 0;
  if (flagged_at_tail_) {
    // Right after an interaction: the flagged particles are the sort's flagged bucket, already
    // last and in order, and acedrho is live (the integrator reads it): nothing moves.
    f = n_ - active_;
  } else {
    // Anywhere else acedrho is dead, so its block may hold the partition's keys.
    DeviceScalars* dev = scalars_.as<DeviceScalars>();
    cuda_check(cudaMemsetAsync(dev, 0, kStageScalarBytes, stream_), "cudaMemsetAsync");
    launch_exclusion_keys(view(), sort_keys(), dev, stream_);
    cuda_check(cudaMemcpyAsync(host_scalars_, dev, sizeof(DeviceScalars), cudaMemcpyDeviceToHost, stream_),
               "cudaMemcpyAsync");
    cuda_check(cudaStreamSynchronize(stream_), "collect_excluded");
    drain_timings();
    f = host_scalars_->flagged;
    // Stable partition (1-bit radix sort): kept particles first in their order, flagged last.
    if (f > 0) sort_and_permute(1, false);
  }
  if (f == 0) {
    timings_.transfer += seconds_since(t0);
    return 0;
  }
  const size_t first = n_ - f;
  const auto id = download_range<uint32_t>(id_, first, f, stream_);
  const auto mk = download_range<uint16_t>(mk_, first, f, stream_);
  const auto excl = download_range<uint8_t>(excl_, first, f, stream_);
  const auto pos = download_range<float4>(pos_, first, f, stream_);
  const auto vr = download_range<float4>(velrho_, first, f, stream_);
  const auto halo = halo_.empty() ? std::vector<uint8_t>(f, 0) : download_range<uint8_t>(halo_, first, f, stream_);
  cuda_check(cudaStreamSynchronize(stream_), "collect_excluded");
  uint32_t owned = 0;
  for (uint32_t k = 0; k < f; ++k) {
    if (halo[k]) continue;  // its owner's rank reports it
    ++owned;
    ExcludedParticle e;
    e.id = id[k];
    e.mk = mk[k];
    e.reason = excl[k];
    e.pos = wrapped_position(grid_, pos[k]);
    e.vel = Vec3f{vr[k].x, vr[k].y, vr[k].z};
    e.rho = vr[k].w;
    out.push_back(e);
  }
  n_ -= f;
  halo_count_ -= f - owned;
  active_ = n_;
  timings_.transfer += seconds_since(t0);
  return owned;
}

const std::vector<uint32_t>& CudaBackend::current_ids() {
  host_ids_.resize(n_);
  if (n_)
    cuda_check(cudaMemcpyAsync(host_ids_.data(), id_.as<void>(), size_t(n_) * 4, cudaMemcpyDeviceToHost, stream_),
               "cudaMemcpyAsync");
  cuda_check(cudaStreamSynchronize(stream_), "current_ids");
  return host_ids_;
}

IndexedStaging<HaloState>::View CudaBackend::reserve_halo_staging(size_t count) {
  cuda_check(cudaEventSynchronize(halo_staged_), "halo staging");  // the last copies out of it are done
  return halo_staging_.reserve(count);
}

void CudaBackend::halo_states(const std::vector<uint32_t>& index, std::vector<HaloState>& out) {
  const size_t count = index.size();
  out.resize(count);
  if (count == 0) return;
  const auto t0 = std::chrono::steady_clock::now();
  const auto st = reserve_halo_staging(count);
  std::memcpy(st.host_index, index.data(), count * sizeof(uint32_t));
  cuda_check(cudaMemcpyAsync(st.dev_index, st.host_index, count * sizeof(uint32_t), cudaMemcpyHostToDevice, stream_),
             "cudaMemcpyAsync");
  launch_halo_gather(grid_, view(), st.dev_index, uint32_t(count), st.dev_items, stream_);
  cuda_check(cudaMemcpyAsync(st.host_items, st.dev_items, count * sizeof(HaloState), cudaMemcpyDeviceToHost, stream_),
             "cudaMemcpyAsync");
  cuda_check(cudaStreamSynchronize(stream_), "halo_states");
  cuda_check(cudaGetLastError(), "halo gather kernel");
  std::memcpy(out.data(), st.host_items, count * sizeof(HaloState));
  timings_.transfer += seconds_since(t0);
}

void CudaBackend::set_halo_states(const std::vector<uint32_t>& index, const std::vector<HaloState>& states) {
  const size_t count = index.size();
  if (count == 0) return;
  if (states.size() != count) fail("set_halo_states: ", count, " indices, ", states.size(), " states");
  flagged_at_tail_ = false;  // a copy may take its owner's exclusion flag
  const auto t0 = std::chrono::steady_clock::now();
  const auto st = reserve_halo_staging(count);
  std::memcpy(st.host_index, index.data(), count * sizeof(uint32_t));
  std::memcpy(st.host_items, states.data(), count * sizeof(HaloState));
  cuda_check(cudaMemcpyAsync(st.dev_index, st.host_index, count * sizeof(uint32_t), cudaMemcpyHostToDevice, stream_),
             "cudaMemcpyAsync");
  cuda_check(cudaMemcpyAsync(st.dev_items, st.host_items, count * sizeof(HaloState), cudaMemcpyHostToDevice, stream_),
             "cudaMemcpyAsync");
  // The staging may be written again once these copies are done; the passes queued after them
  // need no sync.
  cuda_check(cudaEventRecord(halo_staged_, stream_), "cudaEventRecord");
  launch_halo_scatter(grid_, view(), setup_.physics.mass_bound, st.dev_index, st.dev_items, uint32_t(count), stream_);
  timings_.transfer += seconds_since(t0);
}

double CudaBackend::max_owned_displacement(int axis) {
  launch_owned_displacement(grid_, view(), axis, displacement_.as<unsigned long long>(), stream_);
  cuda_check(cudaMemcpyAsync(host_displacement_, displacement_.as<void>(), sizeof(unsigned long long),
                             cudaMemcpyDeviceToHost, stream_),
             "cudaMemcpyAsync");
  cuda_check(cudaStreamSynchronize(stream_), "max_owned_displacement");
  double d = 0;
  std::memcpy(&d, host_displacement_, sizeof d);
  return d;
}

void CudaBackend::time_begin(Pass pass) {
  if (free_events_.size() < 2) {
    cuda_check(cudaStreamSynchronize(stream_), "timing");
    drain_timings();
  }
  PendingTiming t{pass, free_events_.back(), free_events_[free_events_.size() - 2]};
  free_events_.resize(free_events_.size() - 2);
  cudaEventRecord(t.begin, stream_);
  pending_.push_back(t);
}

void CudaBackend::time_end() { cudaEventRecord(pending_.back().end, stream_); }

void CudaBackend::drain_timings() {
  for (const PendingTiming& t : pending_) {
    float ms = 0;
    if (cudaEventElapsedTime(&ms, t.begin, t.end) == cudaSuccess) {
      const double s = 1e-3 * ms;
      switch (t.pass) {
        case Pass::Neighbours: timings_.neighbours += s; break;
        case Pass::Interaction: timings_.interaction += s; break;
        case Pass::Integration: timings_.integration += s; break;
        case Pass::BoundaryCorrection: timings_.boundary_correction += s; break;
        case Pass::Shifting: timings_.shifting += s; break;
      }
    }
    free_events_.push_back(t.begin);
    free_events_.push_back(t.end);
  }
  pending_.clear();
}

BackendTimings CudaBackend::timings() const { return timings_; }

void CudaBackend::floating_loads(const Vec3d* centres, int count, FloatingLoad* out) {
  time_begin(Pass::Interaction);
  floating_.loads(walk_args(), centres, count, out, stream_);
  time_end();
}

HealthSums CudaBackend::health_sums() {
  launch_health_sums(view(), health_.as<HealthSums>(), stream_);
  cuda_check(cudaMemcpyAsync(host_health_, health_.as<void>(), sizeof(HealthSums), cudaMemcpyDeviceToHost, stream_),
             "health download");
  cuda_check(cudaStreamSynchronize(stream_), "health sums");
  return *host_health_;
}

std::vector<float4> CudaBackend::download_acedrho() const {
  std::vector<float4> v = download_range<float4>(acedrho_, 0, n_, stream_);
  cuda_check(cudaStreamSynchronize(stream_), "download_acedrho");
  return v;
}

size_t CudaBackend::device_bytes() const {
  size_t b = 0;
  for (const DeviceBlock* d : {&id_, &mk_, &type_, &excl_, &pos_, &velrho_, &pos_pre_, &velrho_pre_, &acedrho_,
                               &normal_, &tau_, &order_, &sort_temp_, &cell_start_, &cell_has_fluid_, &motion_of_mk_, &scalars_, &health_,
                               &boundmode_, &vel_visc_, &mdbc_counts_, &bound_list_, &list_, &list_count_, &list_totals_, &halo_, &displacement_, &boundary_removed_})
    b += d->bytes();
  return b + halo_staging_.device_bytes() + travel_staging_.device_bytes() + floating_.device_bytes();
}

}  // namespace sph

// The CUDA backend's side of the in-place exchange of several MPI ranks (solver/halo_backend.h,
// docs/DESIGN.md section 7.8): the slab-axis coordinates of the owned particles, the travellers
// gathered by index, and the partition and set-up that drop the halo copies and the migrants and
// append the arrivals, so that the particles that stay never leave the device. The kernels are in
// cuda_exchange.cu.
#include <cstring>

#include "common/error.h"
#include "solver/cuda/cuda_backend.h"

namespace sph {

void CudaBackend::owned_near_faces(int axis, double lo, double hi, std::vector<uint32_t>& index,
                                   std::vector<double>& x) {
  index.clear();
  x.clear();
  if (n_ == 0) return;
  // acedrho_'s block (16 bytes a particle) is dead here, the exchange preceding the step's sort:
  // the coordinates (8 bytes a particle) first, then the indices (4).
  double* coords = acedrho_.as<double>();
  uint32_t* selected = reinterpret_cast<uint32_t*>(coords + n_);
  if (selected_count_.empty()) {
    selected_count_.allocate(sizeof(uint32_t));
    host_selected_count_.allocate(sizeof(uint32_t));
  }
  launch_near_faces(grid_, view(), axis, lo, hi, selected, coords, selected_count_.as<uint32_t>(), select_temp_,
                    stream_);
  cuda_check(cudaMemcpyAsync(host_selected_count_.data(), selected_count_.data(), sizeof(uint32_t),
                             cudaMemcpyDeviceToHost, stream_),
             "cudaMemcpyAsync");
  cuda_check(cudaStreamSynchronize(stream_), "owned_near_faces");
  const uint32_t count = *host_selected_count_.as<uint32_t>();
  index.resize(count);
  x.resize(count);
  if (count == 0) return;
  cuda_check(cudaMemcpyAsync(index.data(), selected, count * sizeof(uint32_t), cudaMemcpyDeviceToHost, stream_),
             "cudaMemcpyAsync");
  cuda_check(cudaMemcpyAsync(x.data(), coords, count * sizeof(double), cudaMemcpyDeviceToHost, stream_),
             "cudaMemcpyAsync");
  cuda_check(cudaStreamSynchronize(stream_), "owned_near_faces");
}

void CudaBackend::copy_records(const std::vector<uint32_t>& index, std::vector<mpi::ParticleRecord>& out) {
  const size_t count = index.size();
  out.resize(count);
  if (count == 0) return;
  for (uint32_t i : index)
    if (i >= n_) fail("copy_records: index ", i, " of ", n_, " particles");
  const auto st = travel_staging_.reserve(count);
  std::memcpy(st.host_index, index.data(), count * sizeof(uint32_t));
  cuda_check(cudaMemcpyAsync(st.dev_index, st.host_index, count * sizeof(uint32_t), cudaMemcpyHostToDevice, stream_),
             "cudaMemcpyAsync");
  // The normals lie by bound-list slot: order_'s block (dead between sorts) maps particle -> slot.
  uint32_t* slot_of = nullptr;
  if (has_normals_) {
    slot_of = order_.as<uint32_t>();
    cuda_check(cudaMemsetAsync(slot_of, 0xff, size_t(n_) * sizeof(uint32_t), stream_), "cudaMemsetAsync");
    launch_bound_slots(bound_list_.as<uint32_t>(), bound_count_, slot_of, stream_);
  }
  launch_travel_gather(grid_, view(), slot_of, setup_.algorithm == StepAlgorithm::Verlet, st.dev_index,
                       uint32_t(count), st.dev_items, stream_);
  cuda_check(cudaMemcpyAsync(st.host_items, st.dev_items, count * sizeof(mpi::ParticleRecord), cudaMemcpyDeviceToHost,
                             stream_),
             "cudaMemcpyAsync");
  cuda_check(cudaStreamSynchronize(stream_), "copy_records");
  cuda_check(cudaGetLastError(), "travel gather kernel");
  std::memcpy(out.data(), st.host_items, count * sizeof(mpi::ParticleRecord));
}

void CudaBackend::remove_and_append(const std::vector<uint32_t>& remove,
                                    const std::vector<mpi::ParticleRecord>& owned,
                                    const std::vector<mpi::ParticleRecord>& halo) {
  // The boundary particles keep their bound-list slots (and normals) only while they stay: fixed
  // walls never travel between rebalancings, which take the full exchange (upload_with_halo).
  const auto refuse_boundary = [](const char* what) {
    fail("remove_and_append: ", what, " (a boundary particle with a normal changed ranks between rebalancings; "
         "run with --mpi-full-exchange)");
  };
  if (has_normals_)
    for (const mpi::ParticleRecord& r : owned)
      if (r.type != uint8_t(ParticleType::Fluid)) refuse_boundary("a boundary particle arrived");
  for (uint32_t i : remove)
    if (i >= n_) fail("remove_and_append: index ", i, " of ", n_, " particles");
  if (remove.size() > n_ - halo_count_)
    fail("remove_and_append: ", remove.size(), " to remove of ", n_ - halo_count_, " owned particles");
  flagged_at_tail_ = false;
  corrector_stage_next_ = false;

  // The stable partition (a 1-bit radix sort): the particles that stay first, in their order.
  const size_t arrivals = owned.size() + halo.size();
  const auto st = travel_staging_.reserve(std::max(remove.size(), arrivals));
  if (boundary_removed_.empty()) boundary_removed_.allocate(sizeof(uint32_t));
  cuda_check(cudaMemsetAsync(boundary_removed_.as<void>(), 0, sizeof(uint32_t), stream_), "cudaMemsetAsync");
  if (!remove.empty()) {
    std::memcpy(st.host_index, remove.data(), remove.size() * sizeof(uint32_t));
    cuda_check(cudaMemcpyAsync(st.dev_index, st.host_index, remove.size() * sizeof(uint32_t), cudaMemcpyHostToDevice,
                               stream_),
               "cudaMemcpyAsync");
  }
  launch_exchange_keys(view(), st.dev_index, uint32_t(remove.size()), sort_keys(), boundary_removed_.as<uint32_t>(),
                       stream_);
  if (halo_count_ > 0 || !remove.empty()) sort_and_permute(1, false);
  if (has_normals_) {  // the only reason to wait for the partition here
    uint32_t boundary_removed = 0;
    cuda_check(cudaMemcpyAsync(&boundary_removed, boundary_removed_.as<void>(), sizeof(uint32_t),
                               cudaMemcpyDeviceToHost, stream_),
               "cudaMemcpyAsync");
    cuda_check(cudaStreamSynchronize(stream_), "remove_and_append");
    if (boundary_removed > 0) refuse_boundary("a boundary particle left");
  }

  // The arrivals behind them: owned first, then the halo copies.
  n_ -= halo_count_ + uint32_t(remove.size());
  const uint32_t kept = n_;
  reserve_particles(size_t(kept) + arrivals);
  if (halo_.empty()) {  // upload() held no halo copy: every flag is 0 so far
    halo_.allocate(capacity_);
    cuda_check(cudaMemsetAsync(halo_.as<void>(), 0, capacity_, stream_), "cudaMemsetAsync");
  }
  if (!owned.empty()) std::memcpy(st.host_items, owned.data(), owned.size() * sizeof(mpi::ParticleRecord));
  if (!halo.empty()) std::memcpy(st.host_items + owned.size(), halo.data(), halo.size() * sizeof(mpi::ParticleRecord));
  if (arrivals)
    cuda_check(cudaMemcpyAsync(st.dev_items, st.host_items, arrivals * sizeof(mpi::ParticleRecord),
                               cudaMemcpyHostToDevice, stream_),
               "cudaMemcpyAsync");
  n_ = kept + uint32_t(arrivals);
  halo_count_ = uint32_t(halo.size());
  active_ = n_;
  launch_travel_append(integration_args(), kept, st.dev_items, uint32_t(arrivals), uint32_t(owned.size()), stream_);
  // The staging is written again by the next call, after this copy: wait for it here.
  cuda_check(cudaStreamSynchronize(stream_), "remove_and_append");
  cuda_check(cudaGetLastError(), "travel append kernel");
}

}  // namespace sph

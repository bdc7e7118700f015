// The neighbour lists' build on the device (neighbour_list.cuh): a count pass with the max and
// sum of the counts (the host reads them once per rebuild to size the list), then a fill pass
// that walks the same stencil again and writes the entries.
#include "solver/cuda/device_memory.h"
#include "solver/cuda/device_particles.h"
#include "solver/cuda/neighbour_list.cuh"

namespace sph {

namespace {

constexpr int kBlock = 128;

unsigned blocks_for(uint32_t n) { return (n + kBlock - 1) / kBlock; }

__device__ __forceinline__ uint32_t active_of(const ListBuildArgs& a) {
  return a.cell_start[a.build.cell_count()];
}

__global__ void __launch_bounds__(kBlock) list_count_kernel(ListBuildArgs a) {
  const uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  uint32_t count = 0;
  if (i < active_of(a)) {
    for_each_list_entry(a.build, a.cell_start, a.pos, i, a.support2, a.cell_has_fluid, [&](uint32_t) { ++count; });
    a.count[i] = count;
  }
  const uint32_t max_count = __reduce_max_sync(0xffffffffu, count);
  const uint32_t sum = __reduce_add_sync(0xffffffffu, count);
  if ((threadIdx.x & 31) == 0 && sum > 0) {
    atomicMax(&a.totals->max_count, max_count);
    atomicAdd(&a.totals->entries, (unsigned long long)sum);
  }
}

__global__ void __launch_bounds__(kBlock) list_fill_kernel(ListBuildArgs a) {
  const uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= active_of(a)) return;
  uint32_t* out = a.list + i;
  const size_t stride = a.stride;
  uint32_t k = 0;
  for_each_list_entry(a.build, a.cell_start, a.pos, i, a.support2, a.cell_has_fluid,
                      [&](uint32_t e) { out[size_t(k++) * stride] = e; });
}

}  // namespace

void launch_list_count(const ListBuildArgs& a, cudaStream_t s) {
  if (a.n) list_count_kernel<<<blocks_for(a.n), kBlock, 0, s>>>(a);
}

void launch_list_fill(const ListBuildArgs& a, cudaStream_t s) {
  if (a.n) list_fill_kernel<<<blocks_for(a.n), kBlock, 0, s>>>(a);
}

}  // namespace sph

// The neighbour lists' build on the device (neighbour_list.cuh): one pass writes the entries that
// fit the rows allocated and counts them all, with the counts' max and sum (read by the host once
// per rebuild); where a list outgrew the rows, the host grows them and the pass runs again.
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

// Writes the first a.rows entries of each active particle's list, counts them all (count[i])
// and reduces the counts' max and sum into a.totals.
__global__ void __launch_bounds__(kBlock) list_build_kernel(ListBuildArgs a) {
  const uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  uint32_t k = 0;
  if (i < active_of(a)) {
    uint32_t* out = a.list + i;
    const size_t stride = a.stride;
    const uint32_t rows = a.rows;
    for_each_list_entry(a.build, a.cell_start, a.pos, i, a.support2, a.cell_has_fluid, [&](uint32_t e) {
      if (k < rows) out[size_t(k) * stride] = e;
      ++k;
    });
    a.count[i] = k;
  }
  const uint32_t max_count = __reduce_max_sync(0xffffffffu, k);
  const uint32_t sum = __reduce_add_sync(0xffffffffu, k);
  if ((threadIdx.x & 31) == 0 && sum > 0) {
    atomicMax(&a.totals->max_count, max_count);
    atomicAdd(&a.totals->entries, (unsigned long long)sum);
  }
}

}  // namespace

void launch_list_build(const ListBuildArgs& a, cudaStream_t s) {
  if (a.n) list_build_kernel<<<blocks_for(a.n), kBlock, 0, s>>>(a);
}

}  // namespace sph

// The interaction's warp-cooperative walk (solver/cuda/warp_walk.cuh) on the device against the
// plain walk (neighbour_walk.cuh) on the same particles: each particle accepts the same
// neighbours in the same order (count and an order-sensitive hash of the indices), with r^2 the
// same within float rounding. Boundary particles (types 0 and 1) accept fluid only, as in the
// interaction. The layouts cover both paths: warps in one row of cells (tiles) and warps across
// rows or periodic in x (each lane alone).
#include <gtest/gtest.h>
#include <cuda_runtime.h>

#include <cmath>
#include <vector>

#include "solver/cuda/warp_walk.cuh"
#include "walk_setup.h"

namespace sph {
namespace {

constexpr int kBlock = 128;
constexpr uint8_t kFluid = 2;

struct WalkResult {
  uint32_t count = 0, hash = 0;
  float r2_sum = 0;
};

__device__ void record(WalkResult& r, uint32_t j, float r2) {
  ++r.count;
  r.hash = r.hash * 1000003u + j;
  r.r2_sum += r2;
}

template <int Tiles>
__global__ void walks_kernel(CellGrid g, const uint32_t* start, const float4* pos, uint32_t active_count,
                             float support2, const uint8_t* fluid_cells, WalkResult* plain, WalkResult* warp) {
  __shared__ float4 tiles[kBlock * Tiles];  // 32 Tiles per warp
  const uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  const bool active = i < active_count;
  const float4 qi = pos[active ? i : 0];
  const bool fluid = type_of(qi) == kFluid;
  const CellCoord c = cell_coord_of_index(g, cell_index_of(qi));
  auto accept = [&](uint32_t j, const float4& q) { return j != i && (fluid || type_of(q) == kFluid); };
  WalkResult a, b;
  if (active)
    for_each_neighbour(g, start, pos, c, offset_of(qi), support2, [&](uint32_t j, const Vec3f&, float r2, const float4& q) {
      if (accept(j, q)) record(a, j, r2);
    });
  for_each_neighbour_warp<Tiles>(g, start, pos, c, offset_of(qi), support2, active, tiles + (threadIdx.x & ~31u) * Tiles,
                          fluid ? nullptr : fluid_cells, accept,
                          [&](uint32_t j, const Vec3f&, float r2, const float4&) { record(b, j, r2); });
  if (active) {
    plain[i] = a;
    warp[i] = b;
  }
}

template <class T>
T* to_device(const std::vector<T>& v) {
  T* d = nullptr;
  EXPECT_EQ(cudaMalloc(&d, v.size() * sizeof(T)), cudaSuccess);
  EXPECT_EQ(cudaMemcpy(d, v.data(), v.size() * sizeof(T), cudaMemcpyHostToDevice), cudaSuccess);
  return d;
}

class GpuWarpWalk : public ::testing::TestWithParam<WalkCase> {};

TEST_P(GpuWarpWalk, SameNeighboursInSameOrderAsThePlainWalk) {
  int devices = 0;
  if (cudaGetDeviceCount(&devices) != cudaSuccess || devices == 0) GTEST_SKIP() << "no CUDA device";
  WalkSetup w;
  make_walk_setup(GetParam(), w);
  if (HasFatalFailure()) return;
  const uint32_t n = uint32_t(w.cells.active_count());
  std::vector<uint8_t> wet(size_t(w.grid.cell_count()), 0);
  for (uint32_t k = 0; k < n; ++k)
    if (type_of(w.rel[k]) == kFluid) wet[cell_index_of(w.rel[k])] = 1;
  // Warps whose particles share one row of cells take the tiled path (unless x is periodic).
  size_t tiled_warps = 0;
  for (uint32_t w0 = 0; w0 < n; w0 += 32) {
    bool one_row = true;
    for (uint32_t k = w0; k < std::min(n, w0 + 32); ++k)
      one_row = one_row && cell_index_of(w.rel[k]) / w.grid.nc[0] == cell_index_of(w.rel[w0]) / w.grid.nc[0];
    tiled_warps += one_row && !w.grid.periodic[0];
  }
  uint32_t* start = to_device(w.start);
  float4* pos = to_device(w.rel);
  uint8_t* flags = to_device(wet);
  const float support2 = float(w.support * w.support);
  size_t pairs = 0;
  for (int tiles : {1, 2, 4}) {
    SCOPED_TRACE(tiles);
    WalkResult *plain = nullptr, *warp = nullptr;
    ASSERT_EQ(cudaMalloc(&plain, n * sizeof(WalkResult)), cudaSuccess);
    ASSERT_EQ(cudaMalloc(&warp, n * sizeof(WalkResult)), cudaSuccess);
    const unsigned blocks = (n + kBlock - 1) / kBlock;
    if (tiles == 1) walks_kernel<1><<<blocks, kBlock>>>(w.grid, start, pos, n, support2, flags, plain, warp);
    if (tiles == 2) walks_kernel<2><<<blocks, kBlock>>>(w.grid, start, pos, n, support2, flags, plain, warp);
    if (tiles == 4) walks_kernel<4><<<blocks, kBlock>>>(w.grid, start, pos, n, support2, flags, plain, warp);
    ASSERT_EQ(cudaDeviceSynchronize(), cudaSuccess);
    std::vector<WalkResult> a(n), b(n);
    ASSERT_EQ(cudaMemcpy(a.data(), plain, n * sizeof(WalkResult), cudaMemcpyDeviceToHost), cudaSuccess);
    ASSERT_EQ(cudaMemcpy(b.data(), warp, n * sizeof(WalkResult), cudaMemcpyDeviceToHost), cudaSuccess);
    cudaFree(plain);
    cudaFree(warp);
    size_t differing = 0;
    pairs = 0;
    for (uint32_t k = 0; k < n; ++k) {
      pairs += a[k].count;
      const bool same = a[k].count == b[k].count && a[k].hash == b[k].hash &&
                        std::fabs(a[k].r2_sum - b[k].r2_sum) <= 1e-5f * (a[k].r2_sum + 1e-12f);
      differing += !same;
    }
    // A pair within float rounding of the cut-off may be taken by one walk only (the two
    // compute r^2 in different instructions); anything systematic shows in many particles.
    EXPECT_LE(differing, pairs / 100000) << differing << " of " << n << " particles differ, " << pairs << " pairs";
  }
  for (void* p : {static_cast<void*>(start), static_cast<void*>(pos), static_cast<void*>(flags)}) cudaFree(p);
  EXPECT_GT(pairs, size_t(5) * n);  // neighbours were found at all
  if (!w.grid.periodic[0]) EXPECT_GT(tiled_warps, size_t(n / 32 / 4)) << "the tiled path ran in too few warps";
}

INSTANTIATE_TEST_SUITE_P(Grids, GpuWarpWalk, ::testing::ValuesIn(kWalkCases));

}  // namespace
}  // namespace sph

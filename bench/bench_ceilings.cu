// bench_ceilings: the measured ceilings of the card for issue 7's floors.
//   copy   device-to-device cudaMemcpy of 1 GiB (bytes read + bytes written per second)
//   stream a float4 copy kernel over the same buffers (what a coalesced pass can reach)
//   fp32   FMA throughput (8 independent chains per thread, 2 flops per FMA)
//   fp64   the same in double
// Each is timed with CUDA events, median of 11 runs after a warm-up. Prints "name value".
#include <cuda_runtime.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

void check(cudaError_t e, const char* what) {
  if (e != cudaSuccess) {
    std::fprintf(stderr, "bench_ceilings: CUDA error in %s: %s\n", what, cudaGetErrorString(e));
    std::exit(1);
  }
}

__global__ void fill_kernel(float4* a, size_t n) {
  for (size_t i = blockIdx.x * size_t(blockDim.x) + threadIdx.x; i < n; i += size_t(gridDim.x) * blockDim.x)
    a[i] = make_float4(float(i & 1023), 1.f, 2.f, 3.f);
}

__global__ void copy_kernel(const float4* __restrict__ a, float4* __restrict__ b, size_t n) {
  for (size_t i = blockIdx.x * size_t(blockDim.x) + threadIdx.x; i < n; i += size_t(gridDim.x) * blockDim.x)
    b[i] = a[i];
}

constexpr int kChains = 8, kIters = 4096;

template <class T>
__global__ void fma_kernel(T* out, T a, T b) {
  T x[kChains];
#pragma unroll
  for (int c = 0; c < kChains; ++c) x[c] = T(threadIdx.x + c);
  for (int k = 0; k < kIters; ++k) {
#pragma unroll
    for (int c = 0; c < kChains; ++c) x[c] = fma(x[c], a, b);
  }
  T s = 0;
#pragma unroll
  for (int c = 0; c < kChains; ++c) s += x[c];
  out[blockIdx.x * blockDim.x + threadIdx.x] = s;
}

template <class Launch>
double median_ms(Launch launch) {
  cudaEvent_t b, e;
  check(cudaEventCreate(&b), "cudaEventCreate");
  check(cudaEventCreate(&e), "cudaEventCreate");
  launch();  // warm-up
  check(cudaDeviceSynchronize(), "warm-up");
  std::vector<float> t;
  for (int r = 0; r < 11; ++r) {
    check(cudaEventRecord(b), "cudaEventRecord");
    launch();
    check(cudaEventRecord(e), "cudaEventRecord");
    check(cudaEventSynchronize(e), "cudaEventSynchronize");
    float ms = 0;
    check(cudaEventElapsedTime(&ms, b, e), "cudaEventElapsedTime");
    t.push_back(ms);
  }
  check(cudaGetLastError(), "kernels");
  cudaEventDestroy(b);
  cudaEventDestroy(e);
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

template <class T>
double fma_flops(int sms) {
  const int threads = 256, blocks = sms * 16;
  T* out = nullptr;
  check(cudaMalloc(&out, sizeof(T) * threads * blocks), "cudaMalloc");
  const double ms = median_ms([&] { fma_kernel<T><<<blocks, threads>>>(out, T(0.999), T(0.001)); });
  check(cudaFree(out), "cudaFree");
  return 2.0 * kChains * kIters * double(threads) * blocks / (ms * 1e-3);
}

}  // namespace

int main() {
  cudaDeviceProp prop;
  check(cudaGetDeviceProperties(&prop, 0), "cudaGetDeviceProperties");
  std::printf("device %s\nsms %d\nl2_bytes %d\n", prop.name, prop.multiProcessorCount, prop.l2CacheSize);
  const size_t bytes = size_t(1) << 30, n = bytes / sizeof(float4);
  float4 *a = nullptr, *b = nullptr;
  check(cudaMalloc(&a, bytes), "cudaMalloc");
  check(cudaMalloc(&b, bytes), "cudaMalloc");
  fill_kernel<<<prop.multiProcessorCount * 8, 256>>>(a, n);
  check(cudaGetLastError(), "fill");
  const double copy_ms = median_ms([&] { check(cudaMemcpyAsync(b, a, bytes, cudaMemcpyDeviceToDevice), "copy"); });
  const double stream_ms = median_ms([&] { copy_kernel<<<prop.multiProcessorCount * 8, 256>>>(a, b, n); });
  std::printf("copy_bytes_per_s %.4g\nstream_bytes_per_s %.4g\n", 2.0 * bytes / (copy_ms * 1e-3),
              2.0 * bytes / (stream_ms * 1e-3));
  check(cudaFree(a), "cudaFree");
  check(cudaFree(b), "cudaFree");
  std::printf("fp32_flops_per_s %.4g\n", fma_flops<float>(prop.multiProcessorCount));
  std::printf("fp64_flops_per_s %.4g\n", fma_flops<double>(prop.multiProcessorCount));
  return 0;
}

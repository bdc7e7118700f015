#pragma once
// Device memory for the CUDA backend: an owning block of bytes (allocated once, outside the
// time loop), its page-locked host counterpart, and the error check that turns a CUDA failure
// into an sph::Error.
#include <cuda_runtime.h>

#include <cstddef>
#include <utility>

namespace sph {

// Throws sph::Error "CUDA error in <what>: <cudaGetErrorString>" unless e == cudaSuccess.
void cuda_check(cudaError_t e, const char* what);

// The two allocators a block can come from: device memory, and page-locked host memory (so that
// device-to-host copies into it run asynchronously on a stream).
struct DeviceAllocator {
  static constexpr const char* name = "cudaMalloc";
  static cudaError_t allocate(void** p, size_t bytes) { return cudaMalloc(p, bytes); }
  static void release(void* p) { cudaFree(p); }
};
struct PinnedAllocator {
  static constexpr const char* name = "cudaMallocHost";
  static cudaError_t allocate(void** p, size_t bytes) { return cudaMallocHost(p, bytes); }
  static void release(void* p) { cudaFreeHost(p); }
};

template <class Allocator>
class MemoryBlock {
 public:
  MemoryBlock() = default;
  MemoryBlock(const MemoryBlock&) = delete;
  MemoryBlock& operator=(const MemoryBlock&) = delete;
  MemoryBlock(MemoryBlock&& o) noexcept { swap(o); }
  MemoryBlock& operator=(MemoryBlock&& o) noexcept {
    swap(o);
    return *this;
  }
  ~MemoryBlock() { release(); }

  void allocate(size_t bytes) {
    release();
    if (bytes) cuda_check(Allocator::allocate(&ptr_, bytes), Allocator::name);
    bytes_ = bytes;
  }
  void release() {
    if (ptr_) Allocator::release(ptr_);
    ptr_ = nullptr;
    bytes_ = 0;
  }
  void swap(MemoryBlock& o) noexcept {
    std::swap(ptr_, o.ptr_);
    std::swap(bytes_, o.bytes_);
  }
  template <class T>
  T* as() const {
    return static_cast<T*>(ptr_);
  }
  char* data() const { return static_cast<char*>(ptr_); }
  size_t bytes() const { return bytes_; }
  bool empty() const { return ptr_ == nullptr; }

 private:
  void* ptr_ = nullptr;
  size_t bytes_ = 0;
};

using DeviceBlock = MemoryBlock<DeviceAllocator>;
using PinnedBlock = MemoryBlock<PinnedAllocator>;

}  // namespace sph

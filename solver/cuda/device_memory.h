#pragma once
// Device memory for the CUDA backend: an owning block of bytes (allocated once, outside the
// time loop), its page-locked host counterpart, and the error check that turns a CUDA failure
// into an sph::Error.
#include <cuda_runtime.h>

#include <cstddef>
#include <cstdint>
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

// Room for `count` indices followed by `count` items of T, in page-locked and in device memory (the
// same layout in both), kept over the steps and grown with a quarter of headroom when a larger
// count comes: what a gather or scatter by index stages through.
template <class T>
class IndexedStaging {
 public:
  struct View {
    uint32_t* host_index;
    T* host_items;
    uint32_t* dev_index;
    T* dev_items;
  };
  View reserve(size_t count) {
    if (count > capacity_) {
      const size_t want = (count + count / 4 + 3) / 4 * 4;  // a multiple of 4 indices: the items 16-byte aligned
      const size_t bytes = want * (sizeof(uint32_t) + sizeof(T));
      host_.allocate(bytes);
      dev_.allocate(bytes);
      capacity_ = want;
    }
    const size_t items_at = capacity_ * sizeof(uint32_t);
    return {host_.template as<uint32_t>(), reinterpret_cast<T*>(host_.data() + items_at), dev_.template as<uint32_t>(),
            reinterpret_cast<T*>(dev_.data() + items_at)};
  }
  size_t device_bytes() const { return dev_.bytes(); }

 private:
  PinnedBlock host_;
  DeviceBlock dev_;
  size_t capacity_ = 0;
};

}  // namespace sph

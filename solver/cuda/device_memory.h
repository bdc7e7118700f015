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

class DeviceBlock {
 public:
  DeviceBlock() = default;
  DeviceBlock(const DeviceBlock&) = delete;
  DeviceBlock& operator=(const DeviceBlock&) = delete;
  DeviceBlock(DeviceBlock&& o) noexcept { swap(o); }
  DeviceBlock& operator=(DeviceBlock&& o) noexcept {
    swap(o);
    return *this;
  }
  ~DeviceBlock() { release(); }

  void allocate(size_t bytes) {
    release();
    if (bytes) cuda_check(cudaMalloc(&ptr_, bytes), "cudaMalloc");
    bytes_ = bytes;
  }
  void release() {
    if (ptr_) cudaFree(ptr_);
    ptr_ = nullptr;
    bytes_ = 0;
  }
  void swap(DeviceBlock& o) noexcept {
    std::swap(ptr_, o.ptr_);
    std::swap(bytes_, o.bytes_);
  }
  template <class T>
  T* as() const {
    return static_cast<T*>(ptr_);
  }
  size_t bytes() const { return bytes_; }
  bool empty() const { return ptr_ == nullptr; }

 private:
  void* ptr_ = nullptr;
  size_t bytes_ = 0;
};

// Page-locked host memory (cudaMallocHost), so that device-to-host copies into it run
// asynchronously on a stream.
class PinnedBlock {
 public:
  PinnedBlock() = default;
  PinnedBlock(const PinnedBlock&) = delete;
  PinnedBlock& operator=(const PinnedBlock&) = delete;
  ~PinnedBlock() { release(); }

  void allocate(size_t bytes) {
    release();
    if (bytes) cuda_check(cudaMallocHost(&ptr_, bytes), "cudaMallocHost");
    bytes_ = bytes;
  }
  void release() {
    if (ptr_) cudaFreeHost(ptr_);
    ptr_ = nullptr;
    bytes_ = 0;
  }
  char* data() const { return static_cast<char*>(ptr_); }
  size_t bytes() const { return bytes_; }

 private:
  void* ptr_ = nullptr;
  size_t bytes_ = 0;
};

}  // namespace sph

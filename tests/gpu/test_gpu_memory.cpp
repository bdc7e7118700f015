// The CUDA backend's memory check (solver/cuda/cuda_backend.cu): a case that does not fit the
// card's free memory is refused before anything is allocated, with the need and the card's
// free memory in the message; and the estimate it refuses on follows what upload() really
// allocates (measured here with cudaMemGetInfo): a case given its measured allocation plus a slack
// is accepted, one given that allocation minus the slack is refused. The slack is 1 % plus the
// runtime's rounding of each of upload()'s 18 blocks (17 and the neighbour lists' counts) to 2 MiB pages; one float4 array missed by
// the estimate (16 bytes a particle) is twice the slack. Skips without a GPU.
#include <gtest/gtest.h>
#include <cuda_runtime.h>

#include <string>

#include "backend_steps.h"
#include "comparison_cases.h"
#include "common/error.h"
#include "solver/backend.h"

namespace sph::test {
namespace {

size_t free_device_bytes() {
  size_t free_bytes = 0, total = 0;
  EXPECT_EQ(cudaMemGetInfo(&free_bytes, &total), cudaSuccess);
  return free_bytes;
}

// Holds all of the device's free memory but `leave` bytes while it lives.
class MemoryHog {
 public:
  explicit MemoryHog(size_t leave) {
    const size_t free_bytes = free_device_bytes();
    if (free_bytes > leave && cudaMalloc(&block_, free_bytes - leave) != cudaSuccess) block_ = nullptr;
  }
  ~MemoryHog() {
    if (block_) cudaFree(block_);
  }
  bool holding() const { return block_ != nullptr; }

 private:
  void* block_ = nullptr;
};

// A 3D still-water tank of about 7.5 million particles (some 750 MB on the device).
BuiltCase large_tank() {
  TankSpec s;
  s.dim = 3;
  s.dp = 0.004;
  s.length = 1.0;
  s.width = 0.5;
  s.height = 1.0;
  s.fluid_length = 1.0;
  s.fluid_width = 0.5;
  s.fluid_height = 0.9;
  return build_tank(s);
}

// What upload() of `bc` takes from the device's free memory, the backend already set up.
size_t measured_upload_bytes(const BuiltCase& bc) {
  auto gpu = make_gpu_backend();
  gpu->setup(backend_setup_for(bc.cd));
  const size_t before = free_device_bytes();
  gpu->upload(bc.particles);
  return before - free_device_bytes();
}

bool upload_is_refused(const BuiltCase& bc, size_t leave, std::string& message) {
  auto gpu = make_gpu_backend();
  gpu->setup(backend_setup_for(bc.cd));
  MemoryHog hog(leave);
  EXPECT_TRUE(hog.holding());
  const size_t before = free_device_bytes();
  try {
    gpu->upload(bc.particles);
  } catch (const Error& e) {
    message = e.what();
    // The runtime may load a module's kernels lazily on the first CUB call (2 MiB seen on an
    // H200), but none of the case's arrays, the smallest of which holds a byte a particle.
    EXPECT_LT(before - free_device_bytes(), bc.particles.size()) << "a refused upload allocated device memory";
    return true;
  }
  return false;
}

TEST(GpuMemory, TheRefusalFollowsTheMeasuredAllocation) {
  if (!gpu_backend_available()) GTEST_SKIP() << "no CUDA device (or no CUDA backend in this build)";
  const BuiltCase bc = large_tank();
  const size_t used = measured_upload_bytes(bc);
  ASSERT_GT(used, bc.particles.size() * 80) << "upload() allocates at least its five float4 arrays";

  const size_t slack = used / 100 + 18 * (size_t(2) << 20);
  ASSERT_LT(2 * slack, bc.particles.size() * 16);
  std::string message;
  EXPECT_TRUE(upload_is_refused(bc, used - slack, message)) << "short of the measured " << used << " bytes";
  EXPECT_NE(message.find("GiB of GPU memory"), std::string::npos) << message;
  EXPECT_NE(message.find(std::to_string(bc.particles.size()) + " particles"), std::string::npos) << message;
  EXPECT_NE(message.find("GiB free of"), std::string::npos) << message;

  EXPECT_FALSE(upload_is_refused(bc, used + slack, message)) << "over the measured " << used
                                                                  << " bytes: " << message;
}

TEST(GpuMemory, ACaseFarBeyondTheFreeMemoryIsRefusedWithNothingAllocated) {
  if (!gpu_backend_available()) GTEST_SKIP() << "no CUDA device (or no CUDA backend in this build)";
  std::string message;
  EXPECT_TRUE(upload_is_refused(large_tank(), size_t(8) << 20, message));  // 8 MiB left
  EXPECT_NE(message.find("use a coarser dp"), std::string::npos) << message;
}

}  // namespace
}  // namespace sph::test

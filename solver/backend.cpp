#include "solver/backend.h"

#include "common/error.h"
#include "solver/cpu/cpu_backend.h"
#include "solver/halo_backend.h"
#include "solver/physics/cell_grid.h"

namespace sph {

#if defined(SPH_HAVE_CUDA_BACKEND)
// Implemented in solver/cuda/.
bool cuda_backend_device_present();
std::unique_ptr<HaloBackend> make_cuda_backend();
std::string select_cuda_device(int local_rank);
#endif

bool gpu_backend_available() {
#if defined(SPH_HAVE_CUDA_BACKEND)
  return cuda_backend_device_present();
#else
  return false;
#endif
}

CellGrid backend_cell_grid(const PhysicsParams& p, int reach) {
  bool ok = true;
  const CellGrid g = make_cell_grid(p.domain_min, p.domain_max, 2.0 * double(p.h), p.dim, p.periodic_x, p.periodic_y,
                                    ok, reach, p.periodic_incs);
  if (!ok) {
    const double support = 2.0 * double(p.h), lx = p.domain_max.x - p.domain_min.x;
    const bool short_x = p.periodic_x && !(lx >= support * (1 - 1e-6));
    fail("the periodic ", short_x ? "x" : "y", " axis of the simulation domain is ",
         short_x ? lx : p.domain_max.y - p.domain_min.y, " m long; it must be at least one kernel support (2h = ",
         support, " m)");
  }
  return g;
}

namespace {

// The CUDA backend's device check, with the refusal where there is none: throws sph::Error.
void require_gpu() {
#if defined(SPH_HAVE_CUDA_BACKEND)
  if (!cuda_backend_device_present()) fail("--device gpu: no CUDA device found (use --device cpu)");
#else
  fail("--device gpu: this build has no CUDA backend (configure with CUDA, or use --device cpu)");
#endif
}

std::unique_ptr<HaloBackend> make_gpu_halo_backend() {
  require_gpu();
#if defined(SPH_HAVE_CUDA_BACKEND)
  return make_cuda_backend();
#else
  return nullptr;  // not reached: require_gpu() threw
#endif
}

}  // namespace

std::unique_ptr<Backend> make_cpu_backend() { return std::make_unique<CpuBackend>(); }

std::unique_ptr<Backend> make_gpu_backend() { return make_gpu_halo_backend(); }

std::unique_ptr<Backend> make_backend(DeviceKind kind) {
  return kind == DeviceKind::Gpu ? make_gpu_backend() : make_cpu_backend();
}

std::unique_ptr<HaloBackend> make_halo_backend(DeviceKind kind) {
  if (kind == DeviceKind::Gpu) return make_gpu_halo_backend();
  return std::make_unique<CpuBackend>();
}

namespace {

[[noreturn]] void refuse_in_place(const HaloBackend& b, const char* call) {
  fail("HaloBackend::", call, ": the ", b.name(), " backend exchanges by download and upload (exchanges_in_place() is "
       "false)");
}

}  // namespace

void HaloBackend::owned_near_faces(int, double, double, std::vector<uint32_t>&, std::vector<double>&) {
  refuse_in_place(*this, "owned_near_faces");
}

void HaloBackend::copy_records(const std::vector<uint32_t>&, std::vector<mpi::ParticleRecord>&) {
  refuse_in_place(*this, "copy_records");
}

void HaloBackend::remove_and_append(const std::vector<uint32_t>&, const std::vector<mpi::ParticleRecord>&,
                                    const std::vector<mpi::ParticleRecord>&) {
  refuse_in_place(*this, "remove_and_append");
}

std::string use_gpu_of_local_rank(int local_rank) {
  require_gpu();
#if defined(SPH_HAVE_CUDA_BACKEND)
  return select_cuda_device(local_rank);
#else
  (void)local_rank;
  return {};  // not reached: require_gpu() threw
#endif
}

}  // namespace sph

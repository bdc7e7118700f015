#pragma once
// What a rank's backend offers the wrapper of several MPI ranks (solver/mpi/distributed_backend.h,
// docs/DESIGN.md section 7.8) beyond the Backend interface: particles uploaded with halo copies
// of other ranks' particles, the ids in the backend's current order, and the halo refresh in
// bulk (one transfer each way on the GPU). The CPU (cpu/) and CUDA (cuda/) backends implement it.
//
// Halo copies are neighbours of the owned particles and nothing else: not integrated, not
// corrected by mDBC, not in the reductions (dt, flagged count, health sums, BoundMode counts),
// not downloaded, counted by size() or reported as excluded. Their state is their owners',
// written by set_halo_states() before any pass reads it.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "solver/backend.h"
#include "solver/halo_state.h"
#include "solver/mpi/particle_record.h"

namespace sph {

// The owned particles whose coordinate along `axis` lies strictly between lo and hi: no halo copy
// can be within their kernel support during an interaction (docs/DESIGN.md section 7.8).
struct SlabInterior {
  int axis = 0;
  double lo = 0, hi = 0;
};

class HaloBackend : public Backend {
 public:
  // Particles [owned_count, p.size()) are halo copies.
  virtual void upload_with_halo(const ParticleArrays& p, size_t owned_count) = 0;
  // The ids of every particle held (halo copies too), in the backend's current order: the
  // indices the other calls take. Valid until the next sort or upload.
  virtual const std::vector<uint32_t>& current_ids() = 0;
  // out[k] = the state of particle index[k].
  virtual void halo_states(const std::vector<uint32_t>& index, std::vector<HaloState>& out) = 0;
  // Particle index[k] takes states[k].
  virtual void set_halo_states(const std::vector<uint32_t>& index, const std::vector<HaloState>& states) = 0;
  // The largest |x_axis - x^n_axis| of the owned particles (x^n: the Symplectic predictor's start).
  virtual double max_owned_displacement(int axis) = 0;

  // Whether refresh_neighbours() sorts the particles again (the CPU backend, the default) or keeps
  // every particle's index and cell (the GPU). A sort reads the halo copies' positions, so the
  // refresh before it finishes first, and moves every index, so the wrapper's id -> index map is
  // rebuilt after it; without a sort that refresh may stay in flight until interact() (the
  // overlap below, docs/DESIGN.md section 7.8) and the map stays valid.
  virtual bool refresh_neighbours_sorts() const { return true; }
  // interact() in two parts around a halo refresh in flight: interact_interior(band) computes the
  // owned particles of `band` (their pair sums, and the per-particle values every owned particle's
  // neighbours read), reading nothing of a halo copy nor anything a refresh writes, and returns how
  // many particles' sums it computed; once the refresh has finished, interact_rest() computes every
  // other particle and returns what interact() returns for the whole pass, bitwise (the same pair
  // sums in the same order, the reductions over both parts, the flagged count). The first part
  // calls `progress` now and then from the calling thread (between blocks of particles), for the
  // refresh to move on meanwhile. The default computes nothing in the first part and calls
  // interact() in the second.
  virtual size_t interact_interior(const SlabInterior& band, const std::function<void()>& progress) {
    (void)band, (void)progress;
    return 0;
  }
  virtual InteractionResult interact_rest() { return interact(); }

  // The in-place exchange (docs/DESIGN.md section 7.8). A backend that returns true keeps its
  // particles from step to step and the exchanges change only those that travel, through the
  // three calls below; otherwise (the default) each step's exchange downloads the owned particles
  // and uploads owned + halo anew (upload_with_halo), and the three calls refuse (sph::Error).
  virtual bool exchanges_in_place() const { return false; }
  // index: the owned particles whose coordinate along `axis` does not lie strictly between lo and
  // hi (those that may leave the slab or be a halo copy elsewhere), in the current order; x[k]:
  // that coordinate of index[k]. lo = hi: every owned particle.
  virtual void owned_near_faces(int axis, double lo, double hi, std::vector<uint32_t>& index, std::vector<double>& x);
  // out[k]: particle index[k] as the ranks exchange it (what download() gives of it, but the
  // pressure: 0, the receiving backend computes it from the density).
  virtual void copy_records(const std::vector<uint32_t>& index, std::vector<mpi::ParticleRecord>& out);
  // Drops every halo copy and the owned particles `remove` (indices in the current order), keeping
  // the order of the others, then appends `owned` as owned particles and `halo` as halo copies,
  // each set up as upload() sets up a particle. The indices change: read current_ids() anew.
  virtual void remove_and_append(const std::vector<uint32_t>& remove, const std::vector<mpi::ParticleRecord>& owned,
                                 const std::vector<mpi::ParticleRecord>& halo);
};

std::unique_ptr<HaloBackend> make_halo_backend(DeviceKind kind);  // backend.cpp

// Several ranks on the GPU: makes device local_rank % (the node's device count) current for
// this process and returns a line saying which ("GPU 1 of 2 (NVIDIA H100 ...)"). Throws
// sph::Error where the build has no CUDA backend or the node no device.
std::string use_gpu_of_local_rank(int local_rank);  // backend.cpp

}  // namespace sph

#pragma once
// The CUDA backend: the particle arrays live on the device, cell-sorted, from upload() to
// download(); the host sends the stage's motions and reads back one small struct per step
// (the dt reductions and the flagged count, at the first interaction of the step). Device
// memory is allocated in setup()/upload() only, never inside the time loop, except where the
// arrivals of several MPI ranks' in-place exchange need more room (reserve_particles, rare).
//
// Unlike the CPU backend, the Symplectic corrector's interact() returns at once with empty
// reductions and flagged = 0: particles flagged by the predictor stay in the flagged bucket
// (in no cell, skipped by the corrector) and are reported by the next step's first
// interaction, or collected by the next snapshot, half a step later than on the CPU.
//
// Neighbour lists (neighbour_list.cuh, docs/DESIGN.md section 4.6): where they are on,
// build_neighbours() sorts and rebuilds them only when the displacement bound, a flag or a
// partition asks for it; in between the particles keep their order and cells, the interaction
// reads the lists, the other walks widen by the bound (for_each_neighbour_since_sort), and a
// particle flagged since the sort stays in its cell, not integrated, until the rebuild that the
// next synced interaction schedules puts it in the flagged bucket (a step later than without).
#include <cuda_runtime.h>

#include <optional>
#include <string>
#include <vector>

#include "solver/backend.h"
#include "solver/halo_backend.h"
#include "solver/cuda/cuda_floating.h"
#include "solver/cuda/device_memory.h"
#include "solver/cuda/device_particles.h"
#include "solver/physics/boundmode.h"

namespace sph {

bool cuda_backend_device_present();
std::unique_ptr<HaloBackend> make_cuda_backend();
// Makes device local_rank % (the devices present) current; returns "GPU d of N (name)".
std::string select_cuda_device(int local_rank);

class CudaBackend final : public HaloBackend {
 public:
  CudaBackend();
  ~CudaBackend() override;

  std::string name() const override { return "gpu"; }
  void setup(const BackendSetup& s) override;
  void upload(const ParticleArrays& p) override;
  void download(ParticleArrays& p) override;
  // The copies go to page-locked staging on the stream; the returned function waits for them
  // and unpacks (the conversion to ParticleArrays runs on the caller's thread of choice).
  PendingDownload begin_download() override;
  size_t size() const override { return n_ - halo_count_; }

  void build_neighbours() override;
  void refresh_neighbours() override;
  void boundary_correction(Stage stage, const MotionStep* motions, int motion_count) override;
  InteractionResult interact() override;
  // Several MPI ranks: the interaction in two parts around a halo refresh in flight (halo_backend.h):
  // the interior part's kernel, the host calling progress() until it is done, then the rest's, its
  // reductions added to the interior's on the device.
  size_t interact_interior(const SlabInterior& band, const std::function<void()>& progress) override;
  InteractionResult interact_rest() override;
  std::vector<ProbeSample> probe(const std::vector<Vec3d>& points, double dry_threshold) override;

  void symplectic_predictor(double dt, const MotionStep* motions, int motion_count) override;
  void symplectic_corrector(double dt, const MotionStep* motions, int motion_count) override;
  void verlet_update(double dt, bool euler, const MotionStep* motions, int motion_count) override;

  uint64_t collect_excluded(std::vector<ExcludedParticle>& out) override;
  BackendTimings timings() const override;
  // One reduction kernel, one copy of 16 bytes back and a sync.
  HealthSums health_sums() override;
  // Floating bodies: a pass over their particles after the interaction and one small copy back
  // (cuda_floating.h).
  void floating_loads(const Vec3d* centres, int count, FloatingLoad* out) override;
  // mDBC: counted by the correction pass on the device; reading them costs one small sync.
  bool boundmode_counts(uint64_t (&counts)[kBoundModeCount]) const override;

  NeighbourListStats neighbour_list_stats() const override;

  // Several MPI ranks (solver/halo_backend.h): a per-particle halo flag on the device follows the
  // sorts; the states travel by index in one kernel and one copy each way, staged through
  // page-locked buffers kept over the steps. The neighbour lists are off there (the wrapper's
  // setup), since every step's exchange uploads anew.
  void upload_with_halo(const ParticleArrays& p, size_t owned_count) override;
  const std::vector<uint32_t>& current_ids() override;
  void halo_states(const std::vector<uint32_t>& index, std::vector<HaloState>& out) override;
  void set_halo_states(const std::vector<uint32_t>& index, const std::vector<HaloState>& states) override;
  double max_owned_displacement(int axis) override;
  // The in-place exchange (cuda_backend_exchange.cu): the particles that stay keep their place on
  // the device (a stable partition puts the halo copies and the migrants last), the arrivals are
  // set up behind them, and only the travellers cross the bus. The arrays grow with headroom when
  // the arrivals need more room than they have.
  bool exchanges_in_place() const override { return true; }
  bool refresh_neighbours_sorts() const override { return false; }  // it keeps the predictor's cells
  void owned_near_faces(int axis, double lo, double hi, std::vector<uint32_t>& index, std::vector<double>& x) override;
  void copy_records(const std::vector<uint32_t>& index, std::vector<mpi::ParticleRecord>& out) override;
  void remove_and_append(const std::vector<uint32_t>& remove, const std::vector<mpi::ParticleRecord>& owned,
                         const std::vector<mpi::ParticleRecord>& halo) override;

  // Tests: the last interaction's dv/dt (xyz) and drho/dt (w) of the n particles, in the
  // backend's current order (valid until the next sort: build_neighbours, collect_excluded).
  std::vector<float4> download_acedrho() const;

  // Device memory held, in bytes (for the benchmark's bytes per particle).
  size_t device_bytes() const;

 private:
  // Passes timed with CUDA events; read back (no extra sync) at the next interaction sync.
  enum class Pass { Neighbours, BoundaryCorrection, Interaction, Integration, Shifting };
  struct PendingTiming {
    Pass pass;
    cudaEvent_t begin, end;
  };
  void time_begin(Pass pass);
  void time_end();
  void drain_timings();

  // Refuses, before upload() allocates, a case whose arrays exceed the card's free memory.
  void check_upload_memory(const ParticleArrays& p, bool halo) const;
  // upload(): owned_count = p.size(); the particles after it are halo copies.
  void upload_particles(const ParticleArrays& p, size_t owned_count);
  // The halo refresh's staging: room for `count` indices and states, once the copies out of it are done.
  IndexedStaging<HaloState>::View reserve_halo_staging(size_t count);
  // Room for `count` particles in every per-particle array, the first n_ kept.
  void reserve_particles(size_t count);
  DeviceParticles view() const;
  // What every walk over the cell list needs: the physics, the grid, the arrays and the cells.
  InteractionArgs walk_args() const;
  IntegrationArgs integration_args() const;
  // interact()'s two halves: the kernel (over `band`'s inside or outside where given; `clear`: the
  // stage's reductions zeroed first), then the sync and the reductions' read-back.
  void launch_interaction_part(const SlabInterior* band, bool inside, bool clear);
  InteractionResult finish_interaction();
  // CUB's scratch for either sort of n particles (by cell, cell_bits_ bits; by flag, 1 bit).
  size_t sort_scratch_bytes(size_t n) const;
  // Sorts the keys in sort_keys() (end_bit bits), then (with_cell_starts) computes the cell
  // starts, then reorders every particle array by the sorted order. Its 16 bytes a particle of
  // keys and values (each double-buffered for CUB), and after the sort the scratch of the
  // reorder, are acedrho_'s block: acedrho is dead whenever particles are sorted (the next
  // interaction rewrites it before anything reads it; collect_excluded right after an
  // interaction does not sort, see there). A 16-byte array is gathered into the scratch and the
  // two blocks swap; a smaller one is gathered and copied back.
  void sort_and_permute(int end_bit, bool with_cell_starts);
  uint32_t* sort_keys() const { return acedrho_.as<uint32_t>(); }
  void permute_via_scratch(DeviceBlock& a, size_t elem);
  void move_boundaries(const MotionStep* motions, int motion_count);
  // Neighbour lists (neighbour_list.cuh): a refusal turns them off (auto, with one line) or fails (on).
  void refuse_lists(const std::string& why);
  bool lists_current() const;  // the lists can serve this step's interactions without a rebuild
  void build_lists();          // after a sort: count, size (one sync), fill
  void add_drift(double dt);   // the displacement bound of one step of dt

  BackendSetup setup_;
  CellGrid grid_;
  int variant_ = -1;
  uint32_t n_ = 0;
  uint32_t capacity_ = 0;  // particles the per-particle arrays have room for (n_ at upload)
  int cell_bits_ = 1;
  cudaStream_t stream_ = nullptr;

  // Particle arrays (see DeviceParticles).
  DeviceBlock id_, mk_, type_, excl_, pos_, velrho_, pos_pre_, velrho_pre_, acedrho_, normal_, tau_, boundmode_,
      vel_visc_;
  // order_: the sorted order; sort_temp_: CUB's temporary storage.
  DeviceBlock order_, sort_temp_;
  DeviceBlock cell_start_, cell_has_fluid_, motion_of_mk_, scalars_, mdbc_counts_;
  // Where the case has normals: the current indices of the boundary particles, in the order of
  // their ghost nodes' cells at upload (renumbered after every sort); the mDBC correction runs
  // one thread each. normal_ holds their normals in this order.
  DeviceBlock bound_list_;
  uint32_t bound_count_ = 0;
  bool has_normals_ = false;
  DeviceScalars* host_scalars_ = nullptr;  // pinned
  DeviceBlock health_;                      // the health pass's HealthSums
  HealthSums* host_health_ = nullptr;       // pinned
  uint32_t* host_counts_ = nullptr;         // pinned: the last correction's BoundMode counts
  cudaEvent_t counts_ready_ = nullptr;      // recorded behind their copy
  PinnedBlock staging_;                     // begin_download's copies (sized at upload)
  cudaEvent_t download_done_ = nullptr;     // recorded behind them
  int mk_count_ = 0;
  // Probes: the points (uploaded when they change, i.e. once a run), their results on the
  // device and in pinned memory.
  DeviceBlock probe_points_, probe_out_;
  PinnedBlock probe_host_;
  std::vector<Vec3d> probe_uploaded_;
  bool corrector_stage_next_ = false;  // set by the predictor: the next interact() need not sync
  // Set by a synced interact(): the flagged particles are exactly [active_, n_), the sort's
  // flagged bucket (nothing flags particles between a sort and the interaction); cleared by
  // anything that may flag or move particles.
  bool flagged_at_tail_ = false;
  uint32_t active_ = 0;

  // Neighbour lists: allowed by setup() (mode, grid, skin), on for this upload (the particle
  // count fits; off again when memory does not), valid while no sort reordered the particles
  // (they and the cell list then serve, the walks widened by the drift), due for a rebuild at
  // the next build_neighbours() once particles were flagged.
  bool list_allowed_ = false, list_on_ = false, list_valid_ = false, rebuild_due_ = false;
  CellGrid list_grid_;        // the grid with the stencil one cell wider
  float list_support2_ = 0;   // (2h + skin)^2
  double skin_ = 0;           // m
  // The bound on any particle's displacement since the last rebuild, and its last step's share.
  double drift_bound_ = 0, last_increment_ = 0;
  double speed_all_ = 0, max_ace_ = 0;  // the last synced interaction's (all particles' speed)
  uint32_t list_stride_ = 0;
  DeviceBlock list_, list_count_, list_totals_;
  ListTotals* host_list_totals_ = nullptr;  // pinned
  NeighbourListStats list_stats_;
  double list_entry_means_ = 0;  // summed over the rebuilds

  // Several MPI ranks: halo_ (1 byte a particle, 1 for a copy; empty on one rank), how many are
  // held, the staging of the halo refresh (indices then states), the ids' host copy and the
  // displacement's result.
  DeviceBlock halo_;
  uint32_t halo_count_ = 0;
  IndexedStaging<HaloState> halo_staging_;
  std::optional<SlabInterior> interior_band_;  // set by interact_interior() until interact_rest()
  uint32_t* host_interior_ = nullptr;          // pinned: the interior part's count
  cudaEvent_t interior_done_ = nullptr;        // recorded behind its copy
  cudaEvent_t halo_staged_ = nullptr;  // recorded behind the last copies out of halo_staging_'s host side
  std::vector<uint32_t> host_ids_;
  DeviceBlock displacement_;
  // The in-place exchange's staging (indices, then travellers; every use ends with a
  // synchronisation) and its count of boundary particles removed.
  IndexedStaging<mpi::ParticleRecord> travel_staging_;
  DeviceBlock boundary_removed_;
  DeviceBlock select_temp_, selected_count_;  // owned_near_faces(): the selection's scratch and count
  PinnedBlock host_selected_count_;
  unsigned long long* host_displacement_ = nullptr;  // pinned

  std::vector<PendingTiming> pending_;
  std::vector<cudaEvent_t> free_events_;
  BackendTimings timings_;
  DeviceFloatingBodies floating_;
};

}  // namespace sph

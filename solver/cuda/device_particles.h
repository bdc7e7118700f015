#pragma once
// The CUDA backend's particle arrays as the kernels see them (raw device pointers, passed by
// value), and the host-side launchers of its kernels (implemented in the .cu files).
//
// Precision (docs/DESIGN.md section 7.3): positions are float offsets from the origin of the
// particle's cell, packed with the cell index and the type (solver/cuda/cell_position.h); the
// host keeps double. The pair loop reads 16 bytes per candidate and works in float.
#include <cuda_runtime.h>

#include <cstddef>
#include <cstdint>

#include "common/point_interpolation.h"
#include "common/vec.h"
#include "solver/cuda/cell_position.h"
#include "solver/cuda/device_memory.h"
#include "solver/halo_state.h"
#include "solver/mpi/particle_record.h"
#include "solver/physics/boundmode.h"
#include "solver/physics/cell_grid.h"
#include "solver/physics/health.h"
#include "solver/physics/integrate.h"
#include "solver/physics/motion.h"
#include "solver/physics/pair_terms.h"
#include "solver/physics/params.h"
#include "solver/physics/walls.h"

namespace sph {

struct DeviceParticles {
  uint32_t* id = nullptr;
  uint16_t* mk = nullptr;
  uint8_t* type = nullptr;    // ParticleType (also in pos[i].w, for the pair loop)
  uint8_t* excl = nullptr;    // kExcl* code, kExclNone when active
  float4* pos = nullptr;      // cell-relative position (cell_position.h)
  float4* velrho = nullptr;   // v (xyz), rho (w)
  float4* pos_pre = nullptr;     // Symplectic: x^n (relative to the cell in its own w)
  float4* velrho_pre = nullptr;  // Symplectic: (v, rho)^n; Verlet: (v, rho)^{n-1}
  float4* acedrho = nullptr;     // dv/dt without gravity (xyz), drho/dt (w)
  float3* normal = nullptr;      // normals by bound-list slot (not particle index), null when the case has none
  uint8_t* boundmode = nullptr;  // mDBC: BoundMode code of boundary particles; null for DBC
  float4* vel_visc = nullptr;    // new mDBC, boundary particles: the velocity of the viscous term
                                 // (xyz) and the mass a neighbour sees (w: wall_mass of its
                                 // boundmode, physics/walls.h, written with it); else null
  Sym3f* tau = nullptr;          // SPS stress, null unless 3D laminar+SPS
  uint8_t* halo = nullptr;       // several MPI ranks: 1 for a halo copy (solver/halo_backend.h); null on one rank
  uint32_t n = 0;
};

// A halo copy is a neighbour only: it gathers nothing, is not integrated and leaves the sums.
SPH_HD SPH_INLINE bool is_halo(const DeviceParticles& d, uint32_t i) { return d.halo && d.halo[i]; }

// Reductions of one interaction pass. The maxima are of non-negative floats, kept as their
// bit patterns (which order like the values) so that atomicMax on integers reduces them.
struct DeviceScalars {
  uint32_t max_ace2 = 0, max_vel2 = 0, max_visc = 0;
  uint32_t active = 0;   // particles in cells (not flagged for exclusion)
  uint32_t flagged = 0;  // collect_excluded: how many are flagged
  uint32_t halo_flagged = 0;  // several MPI ranks: halo copies in the flagged bucket (their owners count them)
  uint32_t interior = 0;      // several MPI ranks: the particles an interior part computed (InteractionArgs::band)
  // From here on accumulated from one synced interaction to the next (each interaction clears
  // only the fields above, kStageScalarBytes): what the neighbour lists' displacement bound and
  // rebuilds need (cuda_backend.cu), read at the step's one sync.
  uint32_t max_speed2_all = 0;  // |v|^2 of every active particle (walls, floating bodies too), every interaction
  uint32_t newly_flagged = 0;   // particles the integration flagged for exclusion
};
inline constexpr size_t kStageScalarBytes = offsetof(DeviceScalars, max_speed2_all);

struct InteractionArgs {
  PhysicsParams p;
  CellGrid grid;
  DeviceParticles d;
  const uint32_t* cell_start = nullptr;  // CSR over cell keys 0..nc (nc: the flagged bucket)
  const uint8_t* cell_has_fluid = nullptr;  // 1 where a cell holds active fluid (this sort)
  // How far any particle may have moved since the sort (m; 0 right after it): the cell walks
  // widen by it (for_each_neighbour_since_sort) while the neighbour lists keep the sort.
  float drift = 0;
  bool dt_all_particles = false;
  DeviceScalars* out = nullptr;
  // The interaction only: when set, it reads each particle's neighbour list (neighbour_list.cuh)
  // instead of walking the cells: entry k of particle i at list[k * list_stride + i], list_count[i] entries.
  const uint32_t* list = nullptr;
  const uint32_t* list_count = nullptr;
  uint32_t list_stride = 0;
  // Several MPI ranks, an interaction in two parts around a halo refresh (solver/halo_backend.h):
  // band_axis >= 0 computes only the particles whose coordinate along it lies strictly inside
  // (band_lo, band_hi) (band_inside) or only the others; -1 (one rank, the whole pass) every one.
  int band_axis = -1;
  bool band_inside = false;
  double band_lo = 0, band_hi = 0;
};

// The neighbour list's build (cuda_neighbour_list.cu): the cell list of the sort just done, on the
// stencil one cell wider (list_build_grid), and where the lists and the totals go.
struct ListTotals {
  uint32_t max_count = 0;
  unsigned long long entries = 0;
};
struct ListBuildArgs {
  CellGrid build;  // list_build_grid of the backend's grid
  const uint32_t* cell_start = nullptr;
  const uint8_t* cell_has_fluid = nullptr;
  const float4* pos = nullptr;
  uint32_t n = 0;
  float support2 = 0;  // (2h + skin)^2
  uint32_t* list = nullptr;
  uint32_t* count = nullptr;
  uint32_t stride = 0, rows = 0;  // rows: the entries per particle the list has room for
  ListTotals* totals = nullptr;
};

struct IntegrationArgs {
  PhysicsParams p;
  FluidBodyForces body;  // gravity, or per mk the case's accinputs (physics/body_forces.h)
  CellGrid grid;
  ExclusionLimits limits;
  DeviceParticles d;
  DeviceScalars* scalars = nullptr;  // counts the particles flagged (newly_flagged)
};

// Up to kMotionsPerLaunch motion slots [first, first + count) travel as a kernel argument.
inline constexpr int kMotionsPerLaunch = 8;
struct MotionBatch {
  MotionStep steps[kMotionsPerLaunch];
  int first = 0, count = 0;
};

// --- neighbour list (cuda_neighbours.cu) ------------------------------------------------
void launch_iota(uint32_t* a, uint32_t n, cudaStream_t s);
// key = cell of the particle, or grid.cell_count() when it is flagged for exclusion.
void launch_cell_keys(const CellGrid& grid, const DeviceParticles& d, uint32_t* keys, cudaStream_t s);
// key = 1 when flagged, else 0; counts the flagged into out->flagged.
void launch_exclusion_keys(const DeviceParticles& d, uint32_t* keys, DeviceScalars* out, cudaStream_t s);
// start[c] = first index whose sorted key >= c, for c in 0..slots (slots + 1 entries).
void launch_cell_starts(const uint32_t* sorted_keys, uint32_t n, uint32_t slots, uint32_t* start, cudaStream_t s);
// dst[k] = src[order[k]] for elements of elem_size bytes (1, 2, 4, 8, 12 or 16).
void launch_gather(const void* src, void* dst, size_t elem_size, const uint32_t* order, uint32_t n,
                   cudaStream_t s);
// After a sort of n particles into `order` (new index k held old index order[k]):
// inverse[old] = new (n words), then every old index in list[0, count) becomes its new one.
void launch_invert_order(const uint32_t* order, uint32_t n, uint32_t* inverse, cudaStream_t s);
void launch_renumber(uint32_t* list, uint32_t count, const uint32_t* inverse, cudaStream_t s);
// flags[c] = 1 for every cell c holding an active fluid particle (flags zeroed by the caller).
void launch_cell_fluid_flags(const DeviceParticles& d, const uint32_t* cell_start, uint32_t cell_count,
                             uint8_t* flags, cudaStream_t s);

// --- neighbour lists (cuda_neighbour_list.cu) ------------------------------------------
// list[k * stride + i] = entry k < rows of each active particle i (stride >= n); count[i] = its
// entries, all of them; totals += their max and sum (zeroed by the caller).
void launch_list_build(const ListBuildArgs& a, cudaStream_t s);

// --- interaction (cuda_interaction.cu) --------------------------------------------------
// variant: select_variant() of the physics, -1 for the generic path.
void launch_interaction(int variant, const InteractionArgs& a, cudaStream_t s);

// --- mDBC (cuda_mdbc.cu) ------------------------------------------------------------------
// Ghost-node reconstruction of every active boundary particle with a normal: density,
// boundmode and (new mDBC) vel_visc; counts[k] += particles that took BoundMode k. `motions`
// must hold every motion slot (wall accelerations of the new mDBC's pressure cloning).
// bound_list: the current indices of all boundary particles, one thread each, in the order of
// their ghost nodes' cells (so that a warp's ghosts share cells and walk them in step).
void launch_mdbc(const InteractionArgs& a, const MotionBatch& motions, const int* motion_of_mk, int mk_count,
                 const uint32_t* bound_list, uint32_t bound_count, uint32_t* counts, cudaStream_t s);

// --- probes (cuda_probe.cu) -----------------------------------------------------------------
// out[k]: the Shepard sums (common/point_interpolation.h) over the active fluid around points[k].
void launch_probe(const InteractionArgs& a, const Vec3d* points, uint32_t count, float dry_threshold,
                  ShepardValue<float>* out, cudaStream_t s);

// --- health (cuda_health.cu) ---------------------------------------------------------------
// *out = the health check's sums (physics/health.h) over the n particles of `d`.
void launch_health_sums(const DeviceParticles& d, HealthSums* out, cudaStream_t s);

// --- several MPI ranks (cuda_halo.cu; solver/halo_backend.h) -------------------------------
// out[k] = the state of particle index[k] (absolute position, not wrapped: the copy keeps the cell
// its owner was sorted into, the same on every rank).
void launch_halo_gather(const CellGrid& grid, const DeviceParticles& d, const uint32_t* index, uint32_t count,
                        HaloState* out, cudaStream_t s);
// Particle index[k] takes in[k], its position relative to the cell it was sorted into.
void launch_halo_scatter(const CellGrid& grid, const DeviceParticles& d, float mass_bound, const uint32_t* index,
                         const HaloState* in, uint32_t count, cudaStream_t s);
// *out_bits = the bits of the largest |x_axis - x^n_axis| (double) over the particles that are not halo copies
// (zeroed here).
void launch_owned_displacement(const CellGrid& grid, const DeviceParticles& d, int axis,
                               unsigned long long* out_bits, cudaStream_t s);

// index[k], k < *count: the owned particles whose coordinate along `axis` does not lie strictly
// inside (lo, hi), in index order; coords[k]: that coordinate. index and coords hold d.n entries;
// temp: the selection's scratch, grown as needed.
void launch_near_faces(const CellGrid& grid, const DeviceParticles& d, int axis, double lo, double hi, uint32_t* index,
                       double* coords, uint32_t* count, DeviceBlock& temp, cudaStream_t s);
// slot_of[bound_list[t]] = t, t < count (the other entries untouched).
void launch_bound_slots(const uint32_t* bound_list, uint32_t count, uint32_t* slot_of, cudaStream_t s);
// The in-place exchange (cuda_exchange.cu) sends particles as the ranks' records: out[k] = particle
// index[k], its position wrapped into the period on periodic axes (as download() gives it), its
// normal zero where none, (vel_prev, rho_prev) velrho_pre's with Verlet and (vel, rho) otherwise,
// as a record packed from download() has them, the pressure 0 (the receiver computes it);
// slot_of (null where the case has no normals) gives its normal's slot.
void launch_travel_gather(const CellGrid& grid, const DeviceParticles& d, const uint32_t* slot_of, bool verlet,
                          const uint32_t* index, uint32_t count, mpi::ParticleRecord* out, cudaStream_t s);
// The stable partition's keys: keys[i] = 1 for a halo copy or a particle remove[k], else 0;
// *boundary_removed counts the removed particles that are not fluid.
void launch_exchange_keys(const DeviceParticles& d, const uint32_t* remove, uint32_t count, uint32_t* keys,
                          uint32_t* boundary_removed, cudaStream_t s);
// Particle first + k takes in[k] (k < count), set up as upload() sets up a particle: a halo copy
// from k = owned on.
void launch_travel_append(const IntegrationArgs& a, uint32_t first, const mpi::ParticleRecord* in, uint32_t count,
                          uint32_t owned, cudaStream_t s);

// --- integration (cuda_integrate.cu) ----------------------------------------------------
void launch_flag_fluid(const IntegrationArgs& a, cudaStream_t s);
void launch_symplectic_predictor(const IntegrationArgs& a, double dt, cudaStream_t s);
void launch_symplectic_corrector(const IntegrationArgs& a, double dt, cudaStream_t s);
void launch_verlet(const IntegrationArgs& a, double dt, bool euler, cudaStream_t s);
// Moves the moving boundary particles whose motion slot (motion_of_mk[mk]) is in the batch.
void launch_move_boundaries(const CellGrid& grid, const DeviceParticles& d, const int* motion_of_mk, int mk_count,
                            const MotionBatch& b, cudaStream_t s);

}  // namespace sph

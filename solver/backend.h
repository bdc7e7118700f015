#pragma once
// The interface the time loop (solver/run/) drives. A backend owns the particle arrays (host
// memory for cpu/, device memory for cuda/) and exposes a few passes; the time loop does not
// know which backend runs. All per-particle physics comes from solver/physics/.
//
// One Symplectic step, as solver/run/ calls it (solver/run/integrator.h, symplectic.cpp,
// verlet.cpp; Verlet: the first half only, with verlet_update instead of symplectic_predictor):
//
//   build_neighbours()                 cell list (cells of 2h, or of h on the GPU in 3D), particles sorted by cell;
//                                      particles flagged for exclusion go to the end
//   boundary_correction(Predictor,..)  mDBC hook (physics/walls.h, wall_corrects: no-op for DBC)
//   r = interact()                     pair sums; returns the dt reductions and the number of
//                                      flagged particles: the ONE device->host sync per stage
//   [r.flagged > 0: collect_excluded()]  rare: download and drop flagged particles
//   symplectic_predictor(dt, motion)   saves (x, v, rho)^n, moves boundaries to t + dt/2,
//                                      predicts the fluid, flags exclusions (no sync)
//   refresh_neighbours(); boundary_correction(Corrector,..)  (new mDBC only, wall_corrects); interact()
//   [floating bodies: floating_loads() after each interact(); the bodies' increments travel
//    with the motions (solver/run/floating_driver.h)]
//   symplectic_corrector(dt, motion)   [Shifting != 0: the shifting pass, physics/shifting.h,
//                                      adds each fluid particle's shift to x^n]
//                                      boundaries to t + dt; fluid to n+1; flags exclusions
//
// Probes (solve --probe): the time loop calls probe() right after the Predictor stage's
// build_neighbours(), i.e. on the state at the step's start time, the state a snapshot taken
// at the end of the previous step holds.
//
// Everything stays on the device between upload() and download(): the host only sends the
// few MotionStep structs of the stage and reads back InteractionResult.
//
// Several MPI ranks (solver/mpi/distributed_backend.h, docs/DESIGN.md section 7.8): a Backend
// that wraps each rank's CPU or CUDA backend does the migration, the halo and the reductions inside these
// same calls; this interface is unchanged.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/case_description.h"
#include "common/error.h"
#include "common/particle_file.h"
#include "common/point_interpolation.h"
#include "solver/physics/boundmode.h"
#include "solver/physics/floating.h"
#include "solver/physics/health.h"
#include "solver/physics/integrate.h"
#include "solver/physics/motion.h"
#include "solver/physics/params.h"
#include "solver/physics/timestep.h"
#include "solver/physics/walls.h"

namespace sph {

// Neighbour lists kept over several steps (the CUDA backend, docs/DESIGN.md section 4.6): Auto
// where they apply and fit in memory, On (refused where they do not), Off (the cell walk).
enum class NeighbourListMode { Auto, On, Off };
// The lists' default skin, as a fraction of 2h (docs/PERFORMANCE.md, v15: the entries it costs).
inline constexpr double kDefaultListSkin = 0.15;

// Fixed set-up of a run, given once before upload().
struct BackendSetup {
  PhysicsParams physics;
  StepAlgorithm algorithm = StepAlgorithm::Symplectic;
  ExclusionLimits exclusion;
  bool dt_all_particles = false;
  // mk -> motion slot (index into the MotionStep array of each stage), -1: not moving.
  std::vector<int> motion_of_mk;
  // mk -> floating body (physics/floating.h; index into the loads of floating_loads()), -1: none.
  // A floating mk also has a motion slot: its particles move by the body's MotionStep.
  std::vector<int> floating_of_mk;
  // Per floating body: the mass of each of its particles, M / N (the contact's pair mass,
  // physics/floating_contact.h).
  std::vector<double> floating_particle_mass;
  int threads = 0;  // cpu: OpenMP threads (0: default)
  // gpu: per-particle neighbour lists of radius 2h + list_skin * 2h, rebuilt when the particles'
  // displacement since the last build may exceed half the skin (the cpu backend ignores them).
  NeighbourListMode neighbour_list = NeighbourListMode::Auto;
  double list_skin = kDefaultListSkin;
};

// What a backend's neighbour lists did over a run (solve's summary); used = false: none kept.
struct NeighbourListStats {
  bool used = false;
  uint64_t rebuilds = 0, steps = 0;  // steps: build_neighbours() calls
  double mean_entries = 0;           // per particle, averaged over the rebuilds
  uint32_t max_entries = 0;          // the most entries of a particle at any rebuild
  size_t bytes = 0;                  // device memory the lists hold now
  size_t particles = 0;
};

// What the exchanges of several MPI ranks did over a run (solve's summary, docs/DESIGN.md section
// 7.8); used = false: one rank.
struct ExchangeStats {
  bool used = false;
  // Each step's exchange: in place (only the migrants and the halo travel) or full (every owned
  // particle downloaded and uploaded); rebalancing: the full ones that moved the slab cuts.
  uint64_t incremental = 0, full = 0, rebalancing = 0;
  uint64_t kept = 0;  // steps with no exchange: the halo lists kept, the halo refreshed instead
  uint64_t migrated = 0;  // particles that changed rank in the steps' exchanges, over all ranks
  // The halo refreshes a rank made; those that precede an interaction with no other pass reading
  // the halo in between (deferrable); those deferred (still in flight when interact() began: the
  // backend computed its interior particles meanwhile, HaloBackend::interact_interior; none with
  // solve --mpi-no-overlap). The seconds spent waiting for the deferrable refreshes and for the
  // others to arrive (MPI_Wait) and in the interaction's reductions (MPI_Allreduce, where the
  // ranks' imbalance shows), each the mean over the ranks. interior_share: the share of the owned
  // particles the deferred refreshes' interactions computed while the halo travelled.
  uint64_t refreshes = 0, refreshes_before_interaction = 0, deferred_refreshes = 0;
  double refresh_before_interaction_wait = 0, other_refresh_wait = 0, reduction_wait = 0;
  double interior_share = 0;
  // Where the exchange time went (seconds, means over the ranks; together the several ranks' share
  // of the summary's "transfers"): the steps' exchanges (migration and halo lists), of which the
  // backend's calls (coordinates, copies, remove and append; uploads and downloads when full) and
  // the all-to-alls; the id -> index map's rebuilds; the halo refreshes (their MPI waits above
  // included); the counts and drift checks (all-reduces); the gathers of snapshots and exclusions.
  double exchange_seconds = 0, exchange_backend_seconds = 0, exchange_all_to_all_seconds = 0;
  double id_map_seconds = 0, refresh_seconds = 0, count_seconds = 0, gather_seconds = 0;
};

// What every backend refuses in setup() (gencase and solve check the case first,
// common/case_checks.h, with the XML key's name; this guards direct users of a backend).
inline void check_backend_setup(const BackendSetup& s) {
  if (s.physics.shifting.mode != ShiftMode::None && s.algorithm != StepAlgorithm::Symplectic)
    fail("particle shifting is applied in the Symplectic corrector: it needs StepAlgorithm = 2 (Symplectic)");
}

// The cell grid of a backend (cells of 2h / reach), with the case's periodic axes and
// increments; refuses a period shorter than one kernel support (backend.cpp).
struct CellGrid;
CellGrid backend_cell_grid(const PhysicsParams& p, int reach);

struct InteractionResult {
  StepReductions reductions;
  uint64_t flagged = 0;  // particles flagged for exclusion, waiting for collect_excluded()
};

// The last state of an excluded particle.
struct ExcludedParticle {
  uint32_t id = 0;
  uint16_t mk = 0;
  uint8_t reason = kExclNone;  // kExclOut, kExclRho, kExclNaN
  Vec3d pos;
  Vec3f vel;
  float rho = 0;
};

// A probe point's interpolated values (common/point_interpolation.h, summed in float).
using ProbeSample = ShepardValue<double>;

inline ProbeSample probe_sample(const ShepardValue<float>& v) {
  return {double(v.kernel_sum), v.wet, double(v.press), double(v.rho)};
}

// Per-pass wall time, for the performance breakdown (docs/DESIGN.md section 7.7).
struct BackendTimings {
  double neighbours = 0, boundary_correction = 0, interaction = 0, integration = 0, transfer = 0;
  double shifting = 0;  // the particle-shifting pass (0 when Shifting = 0)
};

class Backend {
 public:
  virtual ~Backend() = default;
  virtual std::string name() const = 0;

  virtual void setup(const BackendSetup& s) = 0;
  // All particles (fluid and boundary). Verlet restarts need vel_prev/rho_prev (else they
  // start equal to vel/rho); `normal` is used by mDBC when present.
  virtual void upload(const ParticleArrays& p) = 0;
  // The active particles in the backend's current order (cell-sorted), with press and, when
  // known, boundmode, and for Verlet vel_prev/rho_prev. Flagged particles are not included;
  // call collect_excluded() first.
  virtual void download(ParticleArrays& p) = 0;
  // A download in two halves, so that the time loop need not wait for it: begin_download()
  // takes the particles as they are now (what download() would give) and returns the function
  // that delivers them. The backend may step on before that function runs, from any thread,
  // once; it must have run before the next begin_download() or download(). The default
  // downloads at once.
  using PendingDownload = std::function<void(ParticleArrays&)>;
  virtual PendingDownload begin_download() {
    auto p = std::make_shared<ParticleArrays>();
    download(*p);
    return [p](ParticleArrays& out) { out = std::move(*p); };
  }
  virtual size_t size() const = 0;

  virtual void build_neighbours() = 0;
  // The cell list for the Symplectic corrector, after the predictor moved the particles by half a
  // step. The default builds it again. A backend that stores positions relative to their sorted
  // cell (cuda/) may keep the predictor's list, as DualSPHysics does (it divides the cells once a
  // step): a pair it then misses lies within the half step's drift of both particles (CFL:
  // v dt / 2 < 0.01 h) of 2h, where W and gradW are below 1e-7 and 1e-5 of their peaks, and the
  // particles the predictor flagged for exclusion take part as neighbours for that one stage
  // (integration skips them; the next build moves them out).
  virtual void refresh_neighbours() { build_neighbours(); }
  // Neighbour lists with a skin (cuda/, BackendSetup::neighbour_list; docs/DESIGN.md section 4.6):
  // build_neighbours() sorts and rebuilds them only when 2 x a bound on any particle's
  // displacement since the last build (the sum over the steps of (v_max + a_max dt) dt, v_max
  // over all particles, a_max with the body forces; + 0.1 dp a step with shifting), with half
  // the last step's share added for the corrector's stage, may exceed the skin, or after particles
  // were flagged, sorted out or uploaded; in between it does nothing, the particles keep their
  // order, and the interaction reads the lists (every pair within 2h is in them). The other cell
  // walks (mDBC ghost nodes, probes, floating loads, shifting, SPS) walk the cell list of the last
  // sort on the stencil one cell wider, less the cells farther than 2h + the bound: they miss no
  // pair either. Particles flagged since the sort stay in the lists and the cells as neighbours
  // (the integration skips them, as the corrector above keeps them) until the next build, which
  // the flag brings about one step later, and collect_excluded() (a snapshot) drops them earlier.
  virtual NeighbourListStats neighbour_list_stats() const { return {}; }
  // Several MPI ranks: every rank calls it (a reduction over the ranks).
  virtual ExchangeStats exchange_stats() { return {}; }
  // mDBC hook: ghost-node sums -> boundary density, boundmode, tangential velocity. `motions`
  // are the kinematics at the current time (wall acceleration for pressure cloning).
  virtual void boundary_correction(Stage stage, const MotionStep* motions, int motion_count) = 0;
  virtual InteractionResult interact() = 0;
  // Shepard interpolation over the fluid at `points` (already wrapped or not: periodic axes
  // are wrapped here), from the cell list of the last build_neighbours().
  virtual std::vector<ProbeSample> probe(const std::vector<Vec3d>& points, double dry_threshold) = 0;

  // The fluid's body accelerations for the updates that follow (physics/body_forces.h):
  // gravity from setup() on, or per mk from the case's accinputs, set by the integrators.
  void set_fluid_body_forces(const FluidBodyForces& f) { body_forces_ = f; }

  // Floating bodies: out[b] = the fluid's force on body b's particles and its torque about
  // centres[b], from the pressures and neighbours of the last interact(), and the contact's
  // (walls, other bodies: physics/floating_contact.h) at the current positions. Only called when
  // setup() had floating bodies; a backend without them refuses those in setup().
  virtual void floating_loads(const Vec3d* centres, int count, FloatingLoad* out) {
    (void)centres, (void)count, (void)out;
    fail("backend ", name(), " has no floating bodies");
  }

  virtual void symplectic_predictor(double dt, const MotionStep* motions, int motion_count) = 0;
  virtual void symplectic_corrector(double dt, const MotionStep* motions, int motion_count) = 0;
  virtual void verlet_update(double dt, bool euler, const MotionStep* motions, int motion_count) = 0;

  // Flags any remaining bad particles, removes every flagged particle and appends their last
  // state to `out`. Returns how many were removed.
  virtual uint64_t collect_excluded(std::vector<ExcludedParticle>& out) = 0;

  virtual BackendTimings timings() const = 0;

  // The numerical health check's sums (physics/health.h) over every particle held, flagged
  // ones too, on the state as the last pass left it: one pass over the arrays (on the GPU one
  // fused reduction kernel and one small copy back).
  virtual HealthSums health_sums() = 0;

  // mDBC diagnostics: how many boundary particles carry each BoundMode code
  // (physics/boundmode.h) after the last boundary correction. Backends without mDBC leave
  // the default (false: nothing to report).
  virtual bool boundmode_counts(uint64_t (&counts)[kBoundModeCount]) const {
    (void)counts;
    return false;
  }

 protected:
  // For setup(): gravity alone until the integrators say otherwise.
  void reset_fluid_body_forces(const PhysicsParams& p) {
    body_forces_ = FluidBodyForces{};
    body_forces_.gravity = p.gravity;
  }
  FluidBodyForces body_forces_;
};

enum class DeviceKind { Cpu, Gpu };

// True when the CUDA backend is built and a GPU is present.
bool gpu_backend_available();
std::unique_ptr<Backend> make_cpu_backend();
std::unique_ptr<Backend> make_gpu_backend();  // throws sph::Error when not available
std::unique_ptr<Backend> make_backend(DeviceKind kind);

}  // namespace sph

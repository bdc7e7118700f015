#include "solver/run/simulation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <optional>

#include "common/case_checks.h"
#include "common/case_description.h"
#include "common/case_fingerprint.h"
#include "common/error.h"
#include "common/particle_file.h"
#include "solver/backend.h"
#include "solver/mpi/communicator.h"
#include "solver/physics/walls.h"
#include "solver/run/health_monitor.h"
#include "solver/run/health_report.h"
#include "solver/run/integrator.h"
#include "solver/run/interrupt.h"
#include "solver/run/motion_driver.h"
#include "solver/run/output.h"
#include "solver/run/output_schedule.h"
#include "solver/run/probe_log.h"
#include "solver/run/progress.h"
#include "solver/run/floating_log.h"
#include "solver/run/restart_check.h"
#include "solver/run/snapshot_writer.h"
#if defined(SPH_HAVE_MPI)
#include "solver/mpi/distributed_backend.h"
#endif

namespace sph {

namespace fs = std::filesystem;

namespace {

// ---- The wall model: (Boundary, SlipMode) and `solve --boundary` -> the solver's model.

const char* name_of(BoundModel b, SlipMode s) { return wall_model_row(wall_model_of(b, s)).name; }

BoundModel bound_model(const Parameters& p) { return wall_bound(wall_model_of(p)); }

void apply_boundary_override(Parameters& p, const std::string& b) { resolve_wall_model(p, b); }

// Whether the wall model corrects the boundary before the Symplectic corrector's interaction too.
bool corrects_in_corrector(BoundModel b) { return wall_corrects(b, Stage::Corrector); }

// The wall model at start-up: the case's choice, the override, and how many boundary particles
// have a normal (mDBC) or none (DBC: both kinds mix in one case).
void print_walls(const ParticleArrays& p, bool has_normals, const char* case_model, const std::string& override_,
                 BoundModel bmodel) {
  size_t with = 0, without = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    if (p.type[i] == uint8_t(ParticleType::Fluid)) continue;
    const bool n = has_normals && i < p.normal.size() && wall_has_normal(p.normal[i]);
    (n ? with : without) += 1;
  }
  std::printf("solve: walls: the case asks for %s", case_model);
  if (!override_.empty()) std::printf("; --boundary %s overrides it", override_.c_str());
  if (bmodel != BoundModel::DBC)
    std::printf("; %zu boundary particles with a normal (mDBC), %zu without (DBC)", with, without);
  std::printf("\n");
}

// How often each mDBC branch was taken: at the last correction and per step on average.
void print_boundmode_summary(const uint64_t (&last)[kBoundModeCount], const uint64_t (&sum)[kBoundModeCount],
                             uint64_t steps) {
  static const char* names[kBoundModeCount] = {"DBC (no normal)", "first-order",       "Shepard (kernel sum)",
                                               "Shepard (det)",   "Shepard (condition)", "rho0 (no fluid)",
                                               "off (dry)"};
  std::printf("solve: mDBC boundary particles at the last correction (mean per step):");
  for (int k = 0; k < kBoundModeCount; ++k)
    std::printf("%s %s %llu (%.1f)", k ? "," : "", names[k], (unsigned long long)last[k],
                double(sum[k]) / double(steps));
  std::printf("\n");
}

// ---- Load and validate.

struct Loaded {
  CaseDescription cd;
  ParticleFile pf;
  std::string case_file;  // the case XML read: CASEDIR/CASE.xml, or OUTDIR/case.xml on a restart
  bool restart = false;
  std::string restart_dir;
  std::string snapshot;      // restart: the snapshot file
  uint64_t fingerprint = 0;  // case_fingerprint(cd), before the command line's overrides
};

std::string with_suffix(std::string s, const char* suffix) {
  const std::string suf(suffix);
  if (s.size() < suf.size() || s.compare(s.size() - suf.size(), suf.size(), suf) != 0) s += suf;
  return s;
}

Loaded load(const RunOptions& opt) {
  Loaded l;
  if (!opt.restart.empty()) {
    const std::string snap = with_suffix(opt.restart, ".bin");
    if (!fs::exists(snap)) fail("--restart: ", snap, " does not exist");
    l.restart = true;
    const fs::path dir = fs::path(snap).parent_path();
    l.restart_dir = (dir.empty() ? fs::path(".") : dir).string();
    l.case_file = (fs::path(l.restart_dir) / "case.xml").string();
    l.cd = read_case_xml(l.case_file);
    l.pf = read_particle_file(snap);
    l.snapshot = snap;
    if (l.pf.info.part < 0) fail(snap, ": not a solver snapshot (part number ", l.pf.info.part, ")");
  } else {
    if (opt.case_path.empty()) fail("no case given (solve CASEDIR/CASE OUTDIR)");
    l.case_file = with_suffix(opt.case_path, ".xml");
    if (!fs::exists(l.case_file)) fail(l.case_file, ": case file not found");
    l.cd = read_case_xml(l.case_file);
    const fs::path pfile = fs::path(l.case_file).parent_path() / l.cd.particles_file;
    l.pf = read_particle_file(pfile.string());
    if (l.pf.particles.size() != l.cd.particle_count)
      fail(pfile.string(), ": holds ", l.pf.particles.size(), " particles, the case says ", l.cd.particle_count);
    l.pf.info = SnapshotInfo{};
  }
  if (l.pf.particles.size() == 0) fail("the case has no particles");
  l.fingerprint = case_fingerprint(l.cd);
  return l;
}


// The wall model the case asks for and the one that runs.
struct Walls {
  BoundModel case_model = BoundModel::DBC, model = BoundModel::DBC;
  SlipMode case_slip = SlipMode::VelZero;
};

// The command line's overrides of the case (--tmax, --tout, --boundary), each noted in
// `origin` so that the validation names the option rather than the file.
Walls apply_overrides(const RunOptions& opt, CaseDescription& cd, CaseOrigin& origin) {
  Parameters& par = cd.parameters;
  if (opt.tmax) par.time_max = *opt.tmax, origin.fields["TimeMax"] = "--tmax";
  if (opt.tout) par.time_out = *opt.tout, origin.fields["TimeOut"] = "--tout";
  Walls w;
  w.case_model = bound_model(par);
  w.case_slip = par.slip_mode;
  apply_boundary_override(par, opt.boundary);
  if (!opt.boundary.empty()) origin.fields["Boundary"] = origin.fields["SlipMode"] = "--boundary " + opt.boundary;
  w.model = bound_model(par);
  return w;
}

// The shared case validation (common/case_checks.h) on the case as it will run, and the
// particles of a fresh run; its warnings go to stderr.
void validate(const Loaded& l, const CaseOrigin& origin) {
  if (l.cd.count_of(ParticleType::Fluid) == 0)
    fail(origin.file, ": the case has no fluid particles: nothing for solve to simulate (gencase writes such cases, "
         "as GenCase does; this solver has no inlets to fill them)");
  for (const std::string& w : validate_case(l.cd, origin, l.restart ? nullptr : &l.pf.particles))
    if (mpi::world_rank() == 0) std::fprintf(stderr, "solve: warning: %s\n", w.c_str());
}

void check_probe_options(const RunOptions& opt) {
  if (opt.health_every < 0)
    fail("--health-every: expected a whole number of steps >= 1 (or auto), got ", opt.health_every);
  if (opt.probe_every < 1) fail("--probe-every: expected a whole number of steps >= 1, got ", opt.probe_every);
  if (!(opt.probe_dry >= 0) || !std::isfinite(opt.probe_dry))
    fail("--probe-dry: expected a kernel sum >= 0 (e.g. 0.5), got ", opt.probe_dry);
  for (const Vec3d& x : opt.probes)
    if (!std::isfinite(x.x) || !std::isfinite(x.y) || !std::isfinite(x.z))
      fail("--probe: expected finite coordinates x,y,z (m), got ", x.x, ",", x.y, ",", x.z);
  if (opt.neighbour_list != "auto" && opt.neighbour_list != "on" && opt.neighbour_list != "off")
    fail("--neighbour-list: expected auto, on or off, got '", opt.neighbour_list, "'");
  // At most one cell of the GPU's grid (h in 3D, 2h in 2D; the backend checks the grid's cells).
  if (opt.list_skin && !(*opt.list_skin > 0 && *opt.list_skin <= 1))
    fail("--list-skin: expected a fraction of 2h in (0, 1] (0.5 at most in 3D), got ", *opt.list_skin);
  if (mpi::world_size() > 1 && !opt.probes.empty())
    fail("--probe: not supported on several MPI ranks yet (", mpi::world_size(), " ranks); run on one rank");
  if (mpi::world_size() == 1 && !opt.slab_cuts.empty()) fail("--slab-cuts: only for a run on several MPI ranks");
  if (mpi::world_size() == 1 && opt.mpi_full_exchange) fail("--mpi-full-exchange: only for a run on several MPI ranks");
  if (mpi::world_size() == 1 && opt.mpi_no_overlap) fail("--mpi-no-overlap: only for a run on several MPI ranks");
  if (mpi::world_size() == 1 && opt.mpi_exchange_every_step)
    fail("--mpi-exchange-every-step: only for a run on several MPI ranks");
}

// ---- Set up.

DeviceKind device_kind(const RunOptions& opt) {
  if (opt.device == "gpu") return DeviceKind::Gpu;
  if (opt.device == "auto") {
    const DeviceKind kind = gpu_backend_available() ? DeviceKind::Gpu : DeviceKind::Cpu;
    if (kind == DeviceKind::Cpu && !opt.quiet)
      std::fprintf(stderr, "solve: no CUDA device found (or this build has no CUDA backend); running on the CPU\n");
    return kind;
  }
  if (opt.device != "cpu") fail("--device: expected cpu or gpu, got '", opt.device, "'");
  return DeviceKind::Cpu;
}

ExclusionLimits exclusion_limits(const CaseDescription& cd) {
  ExclusionLimits e;
  e.domain_min = cd.parameters.domain_min;
  e.domain_max = cd.parameters.domain_max;
  e.check_x = !cd.parameters.periodic_x;
  e.check_y = cd.constants.dim == 3 && !cd.parameters.periodic_y;
  e.check_z = true;
  e.rho_min = float(cd.parameters.rhop_out_min);
  e.rho_max = float(cd.parameters.rhop_out_max);
  return e;
}

BackendSetup backend_setup(const RunOptions& opt, const CaseDescription& cd, BoundModel bmodel,
                           const MotionDriver& motion) {
  BackendSetup setup;
  setup.physics = make_physics_params(cd, bmodel);
  setup.algorithm = cd.parameters.step_algorithm;
  setup.exclusion = exclusion_limits(cd);
  setup.dt_all_particles = cd.parameters.dt_all_particles != 0;
  setup.motion_of_mk = motion.motion_of_mk();
  setup.floating_of_mk = motion.floating().body_of_mk();
  setup.floating_particle_mass = motion.floating().particle_masses();
  setup.threads = opt.threads;
  setup.neighbour_list = opt.neighbour_list == "on"    ? NeighbourListMode::On
                         : opt.neighbour_list == "off" ? NeighbourListMode::Off
                                                       : NeighbourListMode::Auto;
  if (opt.list_skin) setup.list_skin = *opt.list_skin;
  return setup;
}

// The probe points as the backend takes them: 2D cases live in the x-z plane, so points move
// onto the particles' y, as gauges does (postproc/lib/snapshot_field.h).
std::vector<Vec3d> probe_points(const RunOptions& opt, const ParticleArrays& p, int dim) {
  std::vector<Vec3d> pts = opt.probes;
  if (dim != 2) return pts;
  for (size_t i = 0; i < p.size(); ++i)
    if (p.type[i] == uint8_t(ParticleType::Fluid)) {
      for (Vec3d& x : pts) x.y = p.pos[i].y;
      break;
    }
  return pts;
}

const char* shift_mode_name(int mode) {
  static const char* names[] = {"none", "ignore boundaries", "ignore fixed boundaries", "full"};
  return mode >= 0 && mode <= 3 ? names[mode] : "?";
}

void print_start(const RunOptions& opt, const Loaded& l, const Walls& walls, const std::string& backend) {
  const CaseDescription& cd = l.cd;
  const Parameters& par = cd.parameters;
  const char* dims = cd.constants.dim == 2 ? "2D" : "3D";
  std::printf("solve: case %s (%s), %zu particles (%llu fluid), %s, %s, %s kernel, backend %s\n", cd.name.c_str(),
              dims, l.pf.particles.size(), (unsigned long long)cd.count_of(ParticleType::Fluid),
              name_of(walls.model, par.slip_mode),
              par.step_algorithm == StepAlgorithm::Symplectic ? "Symplectic" : "Verlet",
              par.kernel == KernelType::Wendland ? "Wendland" : "cubic spline", backend.c_str());
  print_walls(l.pf.particles, cd.has_normals, name_of(walls.case_model, walls.case_slip), opt.boundary, walls.model);
  if (par.shifting != 0)
    std::printf("solve: particle shifting: Shifting = %d (%s), A = |ShiftCoef| = %g, ShiftTFS = %g%s, at most "
                "0.1 dp per step, ShiftCorrection = %d (%s)\n",
                par.shifting, shift_mode_name(par.shifting), std::fabs(par.shift_coef), par.shift_tfs,
                par.shift_tfs > 0 ? "" : " (no free-surface check)", par.shift_correction,
                par.shift_correction ? "density corrected for the shift" : "density not corrected");
  if (par.tensile_control)
    std::printf("solve: tensile instability control (TensileControl = 1): p_j - p_i where p_i < 0\n");
  if (par.riemann_solver != 0)
    std::printf("solve: low-dissipation Riemann pair terms (RiemannSolver = %d%s, RiemannEta = %g; Zhang, Hu & Adams "
                "2017) between fluid particles, in place of density diffusion and artificial viscosity\n",
                par.riemann_solver, par.riemann_solver == 2 ? ", hydrostatic part out of the continuity's" : "",
                par.riemann_eta);
  if (l.restart)
    std::printf("solve: restart from %s at t = %.6g s, step %llu\n", opt.restart.c_str(), l.pf.info.time,
                (unsigned long long)l.pf.info.step);
}

// ---- The run: the backend and what the loop writes, between set-up and summary.

std::unique_ptr<Backend> set_up_backend(const RunOptions& opt, const CaseDescription& cd, BoundModel bmodel,
                                        const MotionDriver& motion) {
  const DeviceKind kind = device_kind(opt);
  std::unique_ptr<Backend> b;
  if (mpi::world_size() > 1) {
#if defined(SPH_HAVE_MPI)
    b = mpi::make_distributed_backend(opt.slab_cuts, kind, opt.rank_lines, opt.mpi_full_exchange, !opt.mpi_no_overlap,
                                      !opt.mpi_exchange_every_step);
#endif
  } else {
    b = make_backend(kind);
  }
  b->setup(backend_setup(opt, cd, bmodel, motion));
  return b;
}

// Steps between health checks: --health-every, or by default every step on the CPU and every
// kGpuHealthEvery-th on the GPU, where a check is one more device sync (docs/PERFORMANCE.md, v14:
// on a 2D case of 50 k particles a sync is a few per cent of a step). A snapshot is checked anyway.
constexpr uint64_t kGpuHealthEvery = 10;
uint64_t health_interval(const RunOptions& opt, const Backend& b) {
  if (opt.health_every > 0) return uint64_t(opt.health_every);
  return b.name() == "gpu" ? kGpuHealthEvery : 1;
}

class Run {
 public:
  // The backend set up and loaded, OUTDIR's case.xml and logs opened (a restart keeps their
  // rows up to the snapshot), the start-up lines printed; `l`'s particles move to the backend.
  Run(const RunOptions& opt, Loaded& l, const Walls& walls)
      : opt_(opt),
        par_(l.cd.parameters),
        motion_(l.cd),
        backend_(set_up_backend(opt, l.cd, walls.model, motion_)),
        out_(opt.out_dir, mpi::world_rank() == 0),
        writer_(out_),
        fluid0_(l.cd.count_of(ParticleType::Fluid)),
        time_(l.pf.info.time),
        step_(l.pf.info.step),
        part_(l.restart ? l.pf.info.part : 0),
        excluded_total_(l.pf.info.excluded),
        fingerprint_(l.fingerprint),
        health_(l.cd.count_of(ParticleType::Fluid), energy_budget(l.cd, l.pf.particles)),
        h_(l.cd.constants.h),
        dp_(l.cd.constants.dp),
        dims_(l.cd.constants.dim),
        snapshot_step_(l.restart ? step_ : ~uint64_t(0)),
        health_every_(health_interval(opt, *backend_)) {
    // First, as it may refuse a restart (other probes than the file's).
    const std::string* from = l.restart ? &l.restart_dir : nullptr;
    probes_ = probe_points(opt, l.pf.particles, l.cd.constants.dim);
    if (!probes_.empty())
      probe_log_ = std::make_unique<ProbeLog>(opt.out_dir, probes_, opt.probe_dry, from, l.pf.info.time);
    else
      ProbeLog::without_probes(opt.out_dir, from, l.pf.info.time);
    out_.write_case(l.cd);
    out_.open_logs(from, l.pf.info.step, l.pf.info.time);
    if (motion_.floating().count() > 0)
      floating_log_ = std::make_unique<FloatingLog>(opt.out_dir, l.cd, from, l.pf.info.time, motion_.floating());
    else
      FloatingLog::without_bodies(opt.out_dir);
    if (!opt.quiet) print_start(opt, l, walls, backend_->name());
    backend_->upload(l.pf.particles);
    l.pf.particles = ParticleArrays{};
    integrator_ = make_integrator(integrator_setup(l.cd, corrects_in_corrector(walls.model)), *backend_, motion_);
    hooks_.flagged = [this](double at) { collect(at); };
    if (probe_log_)
      hooks_.at_start = [this](double at) {
        if (step_ % uint64_t(opt_.probe_every) == 0) probe_log_->add(at, backend_->probe(probes_, opt_.probe_dry));
      };
    progress_.emplace(opt.quiet, time_, par_.time_max);  // the clock starts with the loop
  }

  double time() const { return time_; }
  uint64_t step() const { return step_; }

  // Bad input (NaN, out of the domain, density out of range) out; a fresh run's Part_0000.
  void start(bool restart) {
    collect(time_);
    if (!restart) snapshot();
  }

  // One step of the integrator and its row of runlog.csv.
  void advance() {
    stepping_ = true;
    const StepResult r = integrator_->step(time_, step_, hooks_);
    stepping_ = false;
    time_ += r.dt;
    ++step_;
    last_dt_ = r.dt;
    dt_at_min_ += r.limiter == DtLimiter::DtMin;
    LogRow row;
    row.step = step_;
    row.time = time_;
    row.dt = r.dt;
    row.dt_limiter = dt_limiter_name(r.limiter);
    row.excluded = excluded_total_;
    row.walltime = progress_->elapsed();
    row.fluid = backend_->size();
    row.red = r.reductions;
    row.has_boundmode = backend_->boundmode_counts(row.boundmode);
    if (row.has_boundmode) {
      for (int k = 0; k < kBoundModeCount; ++k) bm_sum_[k] += row.boundmode[k];
      ++bm_steps_;
    }
    out_.log_step(row);
    if (opt_.after_step) opt_.after_step(step_, *backend_);
    if (step_ % health_every_ == 0) check_health();
  }

  // The health check on the state now (health_monitor.h); stops the run on a problem.
  void check_health() {
    checked_step_ = step_;
    const HealthProblem p = health_.after_step(step_, backend_->health_sums());
    if (p != HealthProblem::None) stop_unhealthy(p, {}, time_);
  }

  // The next snapshot, of a state the health check passed (also between --health-every steps).
  void next_snapshot() {
    if (checked_step_ != step_) check_health();
    ++part_;
    snapshot();
  }

  void show_progress(bool force = false) { progress_->update(time_, step_, backend_->size(), force); }

  // The last excluded particles out, the final state kept (TimeMax not on a TimeOut), every
  // file complete.
  void finish() {
    collect(time_);
    if (snapshot_step_ != step_) next_snapshot();
    writer_.wait();
    out_.flush();
    if (probe_log_) probe_log_->flush();
    show_progress(true);
    progress_->finish();
  }

  RunSummary summary(uint64_t step0) const;

 private:
  // Flagged particles out of the backend, into excluded.csv; stops the run past PartOutMax.
  void collect(double at) {
    const size_t first = excluded_.size();
    const uint64_t n = backend_->collect_excluded(excluded_);
    if (n == 0) return;
    std::vector<Offender> not_finite;
    uint64_t for_density = 0;
    for (size_t k = first; k < excluded_.size(); ++k) {
      const ExcludedParticle& e = excluded_[k];
      if (e.reason != kExclNone) ++excluded_total_;
      if (e.reason == kExclNaN) not_finite.push_back(excluded_offender(e));
      if (e.reason == kExclRho) {
        ++for_density;
        if (density_excluded_.size() == kDensityKept) density_excluded_.pop_front();
        density_excluded_.push_back(excluded_offender(e));
      }
    }
    out_.log_excluded(excluded_, first, at);
    if (!not_finite.empty()) stop_unhealthy(HealthProblem::NonFinite, std::move(not_finite), at);
    health_.excluded_for_density(step_, for_density);
    if (double(excluded_total_) > par_.part_out_max * double(fluid0_)) {
      out_.flush();
      fail("run stopped at t = ", at, " s (step ", step_, "): ", excluded_total_, " of ", fluid0_,
           " fluid particles were excluded, more than PartOutMax = ", par_.part_out_max,
           " of the fluid; see ", out_.dir(), "/excluded.csv for which, why and where");
    }
  }

  static Offender excluded_offender(const ExcludedParticle& e) {
    return {e.id, uint8_t(ParticleType::Fluid), e.mk, e.pos, e.vel, e.rho};  // the integrators flag fluid only
  }

  // Stops the run on a health problem found at simulated time `at` (inside a step: that step's
  // number): the logs and the snapshot in flight completed, the offenders (`known`: those
  // already collected, and the ones the state shows) and their neighbourhood into the error and
  // a VTK file (health_report.h); the state is not written.
  [[noreturn]] void stop_unhealthy(HealthProblem p, std::vector<Offender> known, double at) {
    writer_.wait();
    out_.flush();
    if (probe_log_) probe_log_->flush();
    std::vector<ExcludedParticle> flagged;
    backend_->collect_excluded(flagged);
    ParticleArrays all;
    backend_->download(all);
    HealthFailure f{p, stepping_ ? step_ + 1 : step_, at, {}, std::move(known)};
    char detail[256] = "";
    if (p == HealthProblem::NonFinite) {
      for (const ExcludedParticle& e : flagged)
        if (e.reason == kExclNaN) f.offenders.push_back(excluded_offender(e));
      for (const Offender& o : nonfinite_particles(all)) f.offenders.push_back(o);
    } else if (p == HealthProblem::EnergyGrowth) {
      const EnergyBudget& b = health_.budget();
      const char* unit = dims_ == 2 ? "J/m" : "J";
      std::snprintf(detail, sizeof detail, "K = %.6g %s, budget K0 + P0 - Pmin + U0 = %.6g %s (K0 %.4g, P0 - Pmin "
                    "%.4g, U0 %.4g); the fastest fluid particles", health_.kinetic_energy(), unit, b.budget(), unit,
                    b.kinetic0, b.potential0 - b.potential_min, b.internal0);
      f.offenders = fastest_fluid(all, 5);
    } else {
      std::string counts;
      for (uint64_t c : health_.density_windows()) counts += (counts.empty() ? "" : ", ") + std::to_string(c);
      std::snprintf(detail, sizeof detail, "fluid excluded for density per %llu steps: %s (more than %llu and rising)",
                    (unsigned long long)HealthMonitor::kDensityWindow, counts.c_str(),
                    (unsigned long long)health_.density_threshold());
      f.offenders.assign(density_excluded_.begin(), density_excluded_.end());
    }
    f.detail = detail;
    std::sort(f.offenders.begin(), f.offenders.end(), [](const Offender& a, const Offender& b) { return a.id < b.id; });
    f.offenders.erase(std::unique(f.offenders.begin(), f.offenders.end(),
                                  [](const Offender& a, const Offender& b) { return a.id == b.id; }),
                      f.offenders.end());
    throw HealthError(health_failure_message(f, all, h_, dp_, out_.dir(), part_));
  }

  void snapshot() {
    snapshot_step_ = step_;
    collect(time_);
    SnapshotInfo info;
    info.time = time_;
    info.step = step_;
    info.dt = last_dt_;
    info.excluded = excluded_total_;
    info.case_fingerprint = fingerprint_;
    // The logs reach their files before the snapshot does, so that a kill at any moment leaves
    // every row up to the last complete snapshot for a restart to keep.
    uint64_t counts[kBoundModeCount];
    if (backend_->boundmode_counts(counts)) out_.log_boundmode(part_, time_, counts);
    if (floating_log_) floating_log_->add(time_, motion_.floating());
    out_.flush();
    if (probe_log_) probe_log_->flush();
    writer_.write(*backend_, part_, info);
  }

  const RunOptions& opt_;
  const Parameters& par_;
  MotionDriver motion_;
  // Before the writer: a write in flight may still read the backend and the output folder.
  std::unique_ptr<Backend> backend_;
  RunOutput out_;
  SnapshotWriter writer_;
  std::unique_ptr<Integrator> integrator_;
  StepHooks hooks_;
  std::vector<Vec3d> probes_;
  std::unique_ptr<ProbeLog> probe_log_;
  std::unique_ptr<FloatingLog> floating_log_;  // cases with floating bodies
  std::vector<ExcludedParticle> excluded_;
  const uint64_t fluid0_;
  double time_;
  uint64_t step_;
  int part_;
  uint64_t excluded_total_;
  const uint64_t fingerprint_;  // the case's, into every snapshot
  HealthMonitor health_;
  const double h_, dp_;
  const int dims_;
  bool stepping_ = false;  // inside the integrator's step (its number is step_ + 1)
  uint64_t checked_step_ = ~uint64_t(0);  // the step of the last health check
  static constexpr size_t kDensityKept = 1000;  // the last fluid particles excluded for density
  std::deque<Offender> density_excluded_;
  uint64_t snapshot_step_;  // the step of the last snapshot
  uint64_t health_every_;   // steps between health checks (health_interval)
  double last_dt_ = 0;
  uint64_t bm_sum_[kBoundModeCount] = {}, bm_steps_ = 0;  // mDBC branch counts summed over the steps
  uint64_t dt_at_min_ = 0;                                 // steps whose dt was raised to DtMin
  std::optional<Progress> progress_;
};

RunSummary Run::summary(uint64_t step0) const {
  RunSummary s;
  s.steps = step_ - step0;
  s.total_steps = step_;
  s.sim_time = time_;
  s.wall_time = progress_->elapsed();
  s.particles = backend_->size();
  s.particle_steps_per_s = s.wall_time > 0 ? double(s.steps) * double(s.particles) / s.wall_time : 0;
  s.excluded = excluded_total_;
  s.last_part = part_;
  s.backend = backend_->name();
  uint64_t last[kBoundModeCount];
  const bool have_boundmode = bm_steps_ && backend_->boundmode_counts(last);  // on every rank (MPI: a sum)
  const ExchangeStats ex = backend_->exchange_stats();                        // on every rank (MPI: a sum)
  if (!opt_.quiet) {
    const BackendTimings t = backend_->timings();
    std::printf("solve: %llu steps in %.2f s wall (%.1f steps/s), %.3g particle-steps/s, %llu excluded, last "
                "snapshot Part_%04d\n",
                (unsigned long long)s.steps, s.wall_time, s.wall_time > 0 ? double(s.steps) / s.wall_time : 0.0,
                s.particle_steps_per_s, (unsigned long long)excluded_total_, part_);
    std::printf("solve: time in neighbours %.4f s, boundary correction %.4f s, interaction %.4f s, integration "
                "%.4f s, transfers %.4f s",
                t.neighbours, t.boundary_correction, t.interaction, t.integration, t.transfer);
    if (par_.shifting != 0) std::printf(", shifting %.4f s", t.shifting);
    std::printf("\n");
    const NeighbourListStats nl = backend_->neighbour_list_stats();
    if (nl.used)
      std::printf("solve: neighbour lists: %llu rebuilds in %llu steps (%.1f steps per rebuild), %.1f entries per "
                  "particle (max %u), %.1f MB (%.0f B/particle)\n",
                  (unsigned long long)nl.rebuilds, (unsigned long long)nl.steps,
                  double(nl.steps) / double(nl.rebuilds), nl.mean_entries, nl.max_entries, double(nl.bytes) / 1e6,
                  nl.particles ? double(nl.bytes) / double(nl.particles) : 0.0);
    if (ex.used) {
      std::printf("solve: exchanges: %llu incremental, %llu full (%llu rebalancing); %llu particles migrated; %llu "
                  "steps kept the halo lists (refreshed them instead)\n",
                  (unsigned long long)ex.incremental, (unsigned long long)ex.full, (unsigned long long)ex.rebalancing,
                  (unsigned long long)ex.migrated, (unsigned long long)ex.kept);
      std::printf("solve: halo refreshes: %llu a rank, %llu before an interaction, %llu deferred into it (%.1f %% of "
                  "the owned particles computed meanwhile); waits (means over the ranks): %.4f s for those before an "
                  "interaction, %.4f s for the others, %.4f s in the interaction's reductions\n",
                  (unsigned long long)ex.refreshes, (unsigned long long)ex.refreshes_before_interaction,
                  (unsigned long long)ex.deferred_refreshes, 100 * ex.interior_share,
                  ex.refresh_before_interaction_wait, ex.other_refresh_wait, ex.reduction_wait);
      std::printf("solve: exchange time (means over the ranks): %.4f s in the steps' exchanges (%.4f s of it in the "
                  "backend's calls, %.4f s in the all-to-alls), %.4f s rebuilding the id map, %.4f s in the halo "
                  "refreshes, %.4f s in counts and drift checks, %.4f s gathering snapshots and exclusions\n",
                  ex.exchange_seconds, ex.exchange_backend_seconds, ex.exchange_all_to_all_seconds, ex.id_map_seconds,
                  ex.refresh_seconds, ex.count_seconds, ex.gather_seconds);
    }
    if (have_boundmode) print_boundmode_summary(last, bm_sum_, bm_steps_);
  }
  if (dt_at_min_)
    std::fprintf(stderr, "solve: warning: %llu steps had dt raised to DtMin = %g s (forces or speeds beyond the CFL "
                 "limit; see dt_limiter in runlog.csv)\n", (unsigned long long)dt_at_min_, par_.dt_min);
  return s;
}

}  // namespace

RunSummary run_simulation(const RunOptions& options) {
  // Several MPI ranks: the first prints and writes (RunOutput), the others run quietly.
  const bool root = mpi::world_rank() == 0;
  RunOptions opt = options;
  opt.rank_lines = !options.quiet;  // each rank's device line (several ranks on the GPU)
  if (!root) opt.quiet = true;
  check_probe_options(opt);
  Loaded l = load(opt);
  CaseOrigin origin{l.case_file, {}};
  const Walls walls = apply_overrides(opt, l.cd, origin);
  validate(l, origin);
  if (l.restart) {
    const std::string given = opt.case_path.empty() ? std::string() : with_suffix(opt.case_path, ".xml");
    const std::string w = check_snapshot_belongs(l.snapshot, l.pf, l.case_file, l.cd, given);
    if (!w.empty() && root) std::fprintf(stderr, "solve: warning: %s\n", w.c_str());
  }
  const OutputSchedule schedule(l.cd.parameters.time_out, opt.tout_window);
  const double tmax = l.cd.parameters.time_max, eps = schedule.eps();

  Run run(opt, l, walls);
  run.start(l.restart);
  const uint64_t step0 = run.step();
  double next_out = schedule.next_after(run.time());
  const InterruptGuard interrupts;
  while (run.time() < tmax - eps && (opt.max_steps == 0 || run.step() - step0 < opt.max_steps) &&
         !mpi::max_over_ranks(InterruptGuard::received())) {
    run.advance();
    if (run.time() >= next_out - eps) {
      run.next_snapshot();
      next_out = schedule.next_after(run.time());
    }
    run.show_progress();
  }
  const int stopped_by = mpi::max_over_ranks(InterruptGuard::received());  // one during finish() lets it complete
  run.finish();
  RunSummary s = run.summary(step0);
  s.signal = stopped_by;
  if (s.signal && root) {
    const std::string snap = snapshot_path(opt.out_dir, s.last_part);
    std::fprintf(stderr, "solve: %s received: stopped after step %llu at t = %.9g s; final snapshot %s; continue "
                 "with: solve --restart %s %s\n", signal_name(s.signal), (unsigned long long)s.total_steps,
                 s.sim_time, snap.c_str(), snap.substr(0, snap.size() - 4).c_str(), opt.out_dir.c_str());
  }
  return s;
}

}  // namespace sph

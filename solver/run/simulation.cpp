#include "solver/run/simulation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <future>

#include "common/case_description.h"
#include "common/error.h"
#include "common/particle_file.h"
#include "solver/backend.h"
#include "solver/physics/walls.h"
#include "solver/run/motion_driver.h"
#include "solver/run/output.h"
#include "solver/run/output_schedule.h"
#include "solver/run/probe_log.h"
#include "solver/run/progress.h"

namespace sph {

namespace fs = std::filesystem;

namespace {

// The wall model's table and rules: solver/physics/walls.h.
const char* name_of(BoundModel b, SlipMode s) { return wall_model_row(wall_model_of(b, s)).name; }

BoundModel bound_model(const Parameters& p) { return wall_bound(wall_model_of(p)); }

void apply_boundary_override(Parameters& p, const std::string& b) { resolve_wall_model(p, b); }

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
  if (wall_has_boundmode(bmodel))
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

// Particle shifting (physics/shifting.h) with DualSPHysics's keys and modes.
void check_shifting(const Parameters& par, int dim) {
  if (par.shifting < 0 || par.shifting > 3)
    fail("Shifting = ", par.shifting, ": expected 0 (none), 1 (ignore boundaries), 2 (ignore fixed boundaries) or ",
         "3 (full)");
  if (par.shift_correction != 0 && par.shift_correction != 1)
    fail("ShiftCorrection = ", par.shift_correction, ": expected 0 (the shift leaves the density as it is, as ",
         "DualSPHysics) or 1 (the density is corrected for the shift)");
  if (par.shifting == 0) return;
  if (par.step_algorithm != StepAlgorithm::Symplectic)
    fail("Shifting = ", par.shifting, " needs StepAlgorithm = 2 (Symplectic): the shift is applied in the ",
         "Symplectic corrector; the case has StepAlgorithm = 1 (Verlet)");
  if (!(par.shift_tfs >= 0 && par.shift_tfs < dim))
    fail("ShiftTFS = ", par.shift_tfs, ": expected 0 (no free-surface check) or a threshold on the position ",
         "divergence from 0 to below ", dim, " (", dim, "D; typically 1.5 in 2D, 2.75 in 3D)");
  if (!std::isfinite(par.shift_coef))
    fail("ShiftCoef = ", par.shift_coef, ": expected a finite number (DualSPHysics's default -2)");
}

const char* shift_mode_name(int mode) {
  static const char* names[] = {"none", "ignore boundaries", "ignore fixed boundaries", "full"};
  return mode >= 0 && mode <= 3 ? names[mode] : "?";
}

std::string with_suffix(std::string s, const char* suffix) {
  const std::string suf(suffix);
  if (s.size() < suf.size() || s.compare(s.size() - suf.size(), suf.size(), suf) != 0) s += suf;
  return s;
}

struct Loaded {
  CaseDescription cd;
  ParticleFile pf;
  bool restart = false;
  std::string restart_dir;
};

Loaded load(const RunOptions& opt) {
  Loaded l;
  if (!opt.restart.empty()) {
    const std::string snap = with_suffix(opt.restart, ".bin");
    if (!fs::exists(snap)) fail("--restart: ", snap, " does not exist");
    l.restart = true;
    l.restart_dir = fs::path(snap).parent_path().string();
    if (l.restart_dir.empty()) l.restart_dir = ".";
    l.cd = read_case_xml((fs::path(l.restart_dir) / "case.xml").string());
    l.pf = read_particle_file(snap);
    if (l.pf.info.part < 0) fail(snap, ": not a solver snapshot (part number ", l.pf.info.part, ")");
  } else {
    if (opt.case_path.empty()) fail("no case given (solve CASEDIR/CASE OUTDIR)");
    const std::string xml = with_suffix(opt.case_path, ".xml");
    if (!fs::exists(xml)) fail(xml, ": case file not found");
    l.cd = read_case_xml(xml);
    const fs::path pfile = fs::path(xml).parent_path() / l.cd.particles_file;
    l.pf = read_particle_file(pfile.string());
    if (l.pf.particles.size() != l.cd.particle_count)
      fail(pfile.string(), ": holds ", l.pf.particles.size(), " particles, the case says ", l.cd.particle_count);
    l.pf.info = SnapshotInfo{};
  }
  if (l.pf.particles.size() == 0) fail("the case has no particles");
  return l;
}

void check_probe_options(const RunOptions& opt) {
  if (opt.probe_every < 1) fail("--probe-every: expected a whole number of steps >= 1, got ", opt.probe_every);
  if (!(opt.probe_dry >= 0) || !std::isfinite(opt.probe_dry))
    fail("--probe-dry: expected a kernel sum >= 0 (e.g. 0.5), got ", opt.probe_dry);
  for (const Vec3d& x : opt.probes)
    if (!std::isfinite(x.x) || !std::isfinite(x.y) || !std::isfinite(x.z))
      fail("--probe: expected finite coordinates x,y,z (m), got ", x.x, ",", x.y, ",", x.z);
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

}  // namespace

RunSummary run_simulation(const RunOptions& opt) {
  check_probe_options(opt);
  Loaded l = load(opt);
  CaseDescription& cd = l.cd;
  Parameters& par = cd.parameters;
  if (opt.tmax) par.time_max = *opt.tmax;
  if (opt.tout) par.time_out = *opt.tout;
  const OutputSchedule schedule(par.time_out, opt.tout_window);
  const BoundModel case_bmodel = bound_model(par);
  const SlipMode case_slip = par.slip_mode;
  apply_boundary_override(par, opt.boundary);
  const BoundModel bmodel = bound_model(par);
  require_wall_normals(bmodel, cd.has_normals);
  check_shifting(par, cd.constants.dim);
  if (par.tensile_control != 0 && par.tensile_control != 1)
    fail("TensileControl = ", par.tensile_control, ": expected 0 (the pressure term sums p_i + p_j, as ",
         "DualSPHysics) or 1 (the tensile instability control: p_j - p_i where p_i < 0)");
  if (const std::string w = wall_visco_bound_factor_warning(bmodel, par.visco_bound_factor); !w.empty())
    std::fprintf(stderr, "warning: %s\n", w.c_str());

  DeviceKind kind = DeviceKind::Cpu;
  if (opt.device == "gpu") {
    kind = DeviceKind::Gpu;
  } else if (opt.device == "auto") {
    kind = gpu_backend_available() ? DeviceKind::Gpu : DeviceKind::Cpu;
    if (kind == DeviceKind::Cpu && !opt.quiet)
      std::fprintf(stderr, "solve: no CUDA device found (or this build has no CUDA backend); running on the CPU\n");
  } else if (opt.device != "cpu") {
    fail("--device: expected cpu or gpu, got '", opt.device, "'");
  }
  std::unique_ptr<Backend> backend = make_backend(kind);

  MotionDriver motion(cd);
  BackendSetup setup;
  setup.physics = make_physics_params(cd, bmodel);
  setup.algorithm = par.step_algorithm;
  setup.exclusion = exclusion_limits(cd);
  setup.dt_all_particles = par.dt_all_particles != 0;
  setup.motion_of_mk = motion.motion_of_mk();
  setup.threads = opt.threads;
  backend->setup(setup);
  if (setup.physics.visco_treatment == ViscoTreatment::LaminarSPS && cd.constants.dim == 2 && !opt.quiet)
    std::fprintf(stderr, "warning: SPS turbulence is 3D only; this 2D case runs laminar viscosity alone\n");

  RunOutput out(opt.out_dir);
  // First, as it may refuse a restart (other probes than the file's).
  const std::vector<Vec3d> probes = probe_points(opt, l.pf.particles, cd.constants.dim);
  std::unique_ptr<ProbeLog> probe_log;
  if (!probes.empty())
    probe_log = std::make_unique<ProbeLog>(opt.out_dir, probes, opt.probe_dry, l.restart ? &l.restart_dir : nullptr,
                                           l.pf.info.time);
  else
    ProbeLog::without_probes(opt.out_dir, l.restart ? &l.restart_dir : nullptr, l.pf.info.time);
  out.write_case(cd);
  out.open_logs(l.restart ? &l.restart_dir : nullptr, l.pf.info.step, l.pf.info.time);

  const uint64_t fluid0 = cd.count_of(ParticleType::Fluid);
  double time = l.pf.info.time;
  uint64_t step = l.pf.info.step;
  uint64_t excluded_total = l.pf.info.excluded;
  int part = l.restart ? l.pf.info.part : 0;
  const double tmax = par.time_max;

  if (!opt.quiet) {
    const char* dims = cd.constants.dim == 2 ? "2D" : "3D";
    std::printf("solve: case %s (%s), %zu particles (%llu fluid), %s, %s, %s kernel, backend %s\n", cd.name.c_str(),
                dims, l.pf.particles.size(), (unsigned long long)fluid0, name_of(bmodel, par.slip_mode),
                par.step_algorithm == StepAlgorithm::Symplectic ? "Symplectic" : "Verlet",
                par.kernel == KernelType::Wendland ? "Wendland" : "cubic spline", backend->name().c_str());
    print_walls(l.pf.particles, cd.has_normals, name_of(case_bmodel, case_slip), opt.boundary, bmodel);
    if (par.shifting != 0)
      std::printf("solve: particle shifting: Shifting = %d (%s), A = |ShiftCoef| = %g, ShiftTFS = %g%s, at most "
                  "0.1 dp per step, ShiftCorrection = %d (%s)\n",
                  par.shifting, shift_mode_name(par.shifting), std::fabs(par.shift_coef), par.shift_tfs,
                  par.shift_tfs > 0 ? "" : " (no free-surface check)", par.shift_correction,
                  par.shift_correction ? "density corrected for the shift" : "density not corrected");
    if (par.tensile_control)
      std::printf("solve: tensile instability control (TensileControl = 1): p_j - p_i where p_i < 0\n");
    if (l.restart) std::printf("solve: restart from %s at t = %.6g s, step %llu\n", opt.restart.c_str(), time,
                               (unsigned long long)step);
  }

  backend->upload(l.pf.particles);
  l.pf.particles = ParticleArrays{};

  std::vector<ExcludedParticle> excluded;
  Progress progress(opt.quiet, time, tmax);
  auto collect = [&](double at) {
    const size_t first = excluded.size();
    const uint64_t n = backend->collect_excluded(excluded);
    if (n == 0) return;
    for (size_t k = first; k < excluded.size(); ++k)
      if (excluded[k].reason != kExclNone) ++excluded_total;
    out.log_excluded(excluded, first, at);
    if (double(excluded_total) > par.part_out_max * double(fluid0)) {
      out.flush();
      fail("run stopped at t = ", at, " s (step ", step, "): ", excluded_total, " of ", fluid0,
           " fluid particles were excluded, more than PartOutMax = ", par.part_out_max,
           " of the fluid; see ", out.dir(), "/excluded.csv for which, why and where");
    }
  };
  SnapshotInfo info;
  uint64_t snapshot_step = l.restart ? step : ~uint64_t(0);
  // A snapshot's file is written by a background thread while the run goes on (at most one at
  // a time); waiting for it rethrows the writer's error, e.g. a full disk.
  std::future<void> writing;
  auto wait_writing = [&]() {
    if (writing.valid()) writing.get();
  };
  auto snapshot = [&]() {
    snapshot_step = step;
    collect(time);
    info.time = time;
    info.step = step;
    info.excluded = excluded_total;
    // The previous file must be written, and its download unpacked, before the backend
    // downloads again; this one's copies are unpacked and written while the run goes on.
    wait_writing();
    Backend::PendingDownload finish = backend->begin_download();
    writing = std::async(std::launch::async, [&out, part, info, finish = std::move(finish)]() mutable {
      ParticleArrays p;
      finish(p);
      out.write_snapshot(part, info, std::move(p));
    });
    uint64_t counts[kBoundModeCount];
    if (backend->boundmode_counts(counts)) out.log_boundmode(part, time, counts);
    out.flush();
    if (probe_log) probe_log->flush();
  };

  collect(time);  // bad input (NaN, out of the domain, density out of range)
  if (!l.restart) snapshot();

  const DtParams dtp = make_dt_params(cd);
  const bool symplectic = par.step_algorithm == StepAlgorithm::Symplectic;
  const bool mdbc_corrector = wall_corrects(bmodel, Stage::Corrector);
  const uint64_t step0 = step;
  uint64_t bm_sum[kBoundModeCount] = {}, bm_steps = 0;  // mDBC branch counts summed over the steps
  uint64_t dt_at_min = 0;  // steps whose dt was raised to DtMin
  const double eps = schedule.eps();
  double next_out = schedule.next_after(time);
  while (time < tmax - eps && (opt.max_steps == 0 || step - step0 < opt.max_steps)) {
    backend->build_neighbours();
    // The state at `time`: what the snapshot written at the end of the previous step holds.
    if (probe_log && step % uint64_t(opt.probe_every) == 0) probe_log->add(time, backend->probe(probes, opt.probe_dry));
    {
      const auto& ms = motion.steps(time, time);
      backend->boundary_correction(Stage::Predictor, ms.data(), int(ms.size()));
    }
    const InteractionResult r = backend->interact();
    if (r.flagged) collect(time);
    const DtChoice dc = compute_dt(dtp, r.reductions);
    const double dt = dc.dt;
    dt_at_min += dc.limiter == DtLimiter::DtMin;
    if (symplectic) {
      const double th = time + 0.5 * dt;
      {
        const auto& ms = motion.steps(time, th);
        backend->symplectic_predictor(dt, ms.data(), int(ms.size()));
      }
      backend->build_neighbours();
      if (mdbc_corrector) {
        const auto& ms = motion.steps(th, th);
        backend->boundary_correction(Stage::Corrector, ms.data(), int(ms.size()));
      }
      const InteractionResult r2 = backend->interact();
      if (r2.flagged) collect(th);
      const auto& ms = motion.steps(th, time + dt);
      backend->symplectic_corrector(dt, ms.data(), int(ms.size()));
    } else {
      const bool euler = par.verlet_steps <= 0 || (step + 1) % uint64_t(par.verlet_steps) == 0;
      const auto& ms = motion.steps(time, time + dt);
      backend->verlet_update(dt, euler, ms.data(), int(ms.size()));
    }
    time += dt;
    ++step;
    info.dt = dt;

    LogRow row;
    row.step = step;
    row.time = time;
    row.dt = dt;
    row.dt_limiter = dt_limiter_name(dc.limiter);
    row.excluded = excluded_total;
    row.walltime = progress.elapsed();
    row.fluid = backend->size();
    row.red = r.reductions;
    row.has_boundmode = backend->boundmode_counts(row.boundmode);
    if (row.has_boundmode) {
      for (int k = 0; k < kBoundModeCount; ++k) bm_sum[k] += row.boundmode[k];
      ++bm_steps;
    }
    out.log_step(row);

    if (time >= next_out - eps) {
      ++part;
      snapshot();
      next_out = schedule.next_after(time);
    }
    progress.update(time, step, backend->size());
  }
  collect(time);
  if (snapshot_step != step) {  // TimeMax not on a TimeOut: keep the final state too
    ++part;
    snapshot();
  }
  wait_writing();
  out.flush();
  if (probe_log) probe_log->flush();
  progress.update(time, step, backend->size(), true);
  progress.finish();

  RunSummary s;
  s.steps = step - step0;
  s.total_steps = step;
  s.sim_time = time;
  s.wall_time = progress.elapsed();
  s.particles = backend->size();
  s.particle_steps_per_s = s.wall_time > 0 ? double(s.steps) * double(s.particles) / s.wall_time : 0;
  s.excluded = excluded_total;
  s.last_part = part;
  s.backend = backend->name();
  if (!opt.quiet) {
    const BackendTimings t = backend->timings();
    std::printf("solve: %llu steps in %.2f s wall (%.1f steps/s), %.3g particle-steps/s, %llu excluded, last "
                "snapshot Part_%04d\n",
                (unsigned long long)s.steps, s.wall_time, s.wall_time > 0 ? double(s.steps) / s.wall_time : 0.0,
                s.particle_steps_per_s, (unsigned long long)excluded_total, part);
    std::printf("solve: time in neighbours %.4f s, boundary correction %.4f s, interaction %.4f s, integration "
                "%.4f s, transfers %.4f s",
                t.neighbours, t.boundary_correction, t.interaction, t.integration, t.transfer);
    if (par.shifting != 0) std::printf(", shifting %.4f s", t.shifting);
    std::printf("\n");
    uint64_t last[kBoundModeCount];
    if (bm_steps && backend->boundmode_counts(last)) print_boundmode_summary(last, bm_sum, bm_steps);
  }
  if (dt_at_min)
    std::fprintf(stderr, "solve: warning: %llu steps had dt raised to DtMin = %g s (forces or speeds beyond the CFL "
                 "limit; see dt_limiter in runlog.csv)\n", (unsigned long long)dt_at_min, par.dt_min);
  return s;
}

}  // namespace sph

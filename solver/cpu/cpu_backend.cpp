#include "solver/cpu/cpu_backend.h"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "solver/cpu/cpu_mdbc.h"
#include "solver/cpu/cpu_shifting.h"
#include "solver/mpi/slab_decomposition.h"
#include "solver/physics/boundmode.h"
#include "solver/physics/walls.h"

namespace sph {

namespace {

template <class V>
void gather(std::vector<V>& v, const std::vector<uint32_t>& order, std::vector<V>& tmp) {
  if (v.empty()) return;
  const size_t n = order.size();
  tmp.resize(n);
#pragma omp parallel for schedule(static) if (n > 20000)
  for (size_t k = 0; k < n; ++k) tmp[k] = v[order[k]];
  v.swap(tmp);
}

class Stopwatch {
 public:
  explicit Stopwatch(double& acc) : acc_(acc), t0_(omp_get_wtime()) {}
  ~Stopwatch() { acc_ += omp_get_wtime() - t0_; }

 private:
  double& acc_;
  double t0_;
};

}  // namespace

void CpuBackend::setup(const BackendSetup& s) {
  setup_ = s;
  if (s.threads > 0) omp_set_num_threads(s.threads);
  const PhysicsParams& p = s.physics;
  grid_ = backend_cell_grid(p, 1);
  check_backend_setup(s);
  variant_ = select_variant(p);
  reset_fluid_body_forces(p);
}

void CpuBackend::upload(const ParticleArrays& p) {
  permute({});  // every per-particle array emptied (the one list of them is permute's)
  halo_count_ = 0;
  append_particles(p, false);
}

void CpuBackend::append_particles(const ParticleArrays& p, bool halo) {
  const size_t n = p.size(), at = id_.size();
  const auto add = [](auto& v, const auto& from) { v.insert(v.end(), from.begin(), from.end()); };
  const auto add_n = [n](auto& v, const auto& value) { v.insert(v.end(), n, value); };
  add(id_, p.id);
  add(mk_, p.mk);
  add(type_, p.type);
  add(pos_, p.pos);
  add(vel_, p.vel);
  add(rho_, p.rho);
  add_n(excl_, kExclNone);
  if (halo || !halo_.empty()) {
    halo_.resize(at, 0);
    add_n(halo_, uint8_t(halo));
    if (halo) halo_count_ += n;
  }
  add(pos_pre_, p.pos);
  add(vel_pre_, p.vel_prev.size() == n ? p.vel_prev : p.vel);
  add(rho_pre_, p.rho_prev.size() == n ? p.rho_prev : p.rho);
  add_n(ace_, Vec3f{});
  add_n(drho_, 0.f);
  add_n(press_, 0.f);
  if (setup_.physics.kernel == KernelType::CubicSpline) add_n(tensile_, 0.f);
  if (setup_.physics.sps) add_n(tau_, Sym3f{});
  const BoundModel bound = setup_.physics.bound;
  require_wall_normals(bound, p.normal.size() == n);
  // The normals of the first upload that had them; later particles must bring theirs.
  const bool normals = at == 0 ? n > 0 && p.normal.size() == n : !normal_.empty();
  if (normals && p.normal.size() != n)
    fail("CpuBackend: ", n, " particles added without their normals (", p.normal.size(), ") to ", at, " with normals");
  if (normals) add(normal_, p.normal);
  if (wall_has_boundmode(bound)) {
    if (p.boundmode.size() == n) add(boundmode_, p.boundmode);
    else add_n(boundmode_, uint8_t(kBoundModeDbc));
  }
  if (wall_has_tangential(bound)) add(vel_visc_, p.vel);
  for (size_t i = at; i < id_.size(); ++i)
    if (type_[i] == uint8_t(ParticleType::Fluid)) flag_fluid(i);
}

void CpuBackend::upload_with_halo(const ParticleArrays& p, size_t owned_count) {
  if (owned_count > p.size()) fail("upload_with_halo: ", owned_count, " owned particles of ", p.size());
  upload(p);
  halo_.assign(p.size(), 0);
  std::fill(halo_.begin() + std::ptrdiff_t(owned_count), halo_.end(), uint8_t(1));
  halo_count_ = p.size() - owned_count;
}

void CpuBackend::halo_states(const std::vector<uint32_t>& index, std::vector<HaloState>& out) {
  out.resize(index.size());
  for (size_t k = 0; k < index.size(); ++k) {
    const size_t i = index[k];
    HaloState& s = out[k];
    s = HaloState{};
    s.pos = pos_[i];
    s.vel = vel_[i];
    s.rho = rho_[i];
    s.excl = excl_[i];
    if (!boundmode_.empty()) s.boundmode = boundmode_[i];
    if (!vel_visc_.empty()) s.vel_visc = vel_visc_[i];
  }
}

void CpuBackend::set_halo_states(const std::vector<uint32_t>& index, const std::vector<HaloState>& states) {
  for (size_t k = 0; k < index.size(); ++k) {
    const size_t i = index[k];
    const HaloState& s = states[k];
    excl_[i] = s.excl;
    if (s.gone) continue;
    pos_[i] = s.pos;
    vel_[i] = s.vel;
    rho_[i] = s.rho;
    if (!boundmode_.empty()) boundmode_[i] = s.boundmode;
    if (!vel_visc_.empty()) vel_visc_[i] = s.vel_visc;
  }
}

double CpuBackend::max_owned_displacement(int axis) {
  double d = 0;
  for (size_t i = 0; i < pos_.size(); ++i)
    if (!is_halo(i)) d = std::max(d, std::fabs(mpi::axis_value(pos_[i], axis) - mpi::axis_value(pos_pre_[i], axis)));
  return d;
}

void CpuBackend::download(ParticleArrays& p) {
  Stopwatch sw(timings_.transfer);
  std::vector<uint32_t> index;
  index.reserve(id_.size() - halo_count_);
  for (size_t i = 0; i < id_.size(); ++i)
    if (excl_[i] == kExclNone && !is_halo(i)) index.push_back(uint32_t(i));
  copy_particles(index, p);
}

void CpuBackend::copy_particles(const std::vector<uint32_t>& index, ParticleArrays& p) {
  const size_t count = index.size();
  const bool verlet = setup_.algorithm == StepAlgorithm::Verlet;
  p = ParticleArrays{};
  p.resize(count, !normal_.empty());
  p.press.resize(count);
  if (!boundmode_.empty()) p.boundmode.resize(count);
  if (verlet) {
    p.vel_prev.resize(count);
    p.rho_prev.resize(count);
  }
  for (size_t k = 0; k < count; ++k) {
    const size_t i = index[k];
    p.id[k] = id_[i];
    p.pos[k] = pos_[i];
    p.vel[k] = vel_[i];
    p.rho[k] = rho_[i];
    p.type[k] = type_[i];
    p.mk[k] = mk_[i];
    p.press[k] = tait_pressure(setup_.physics.eos, rho_[i]);
    if (!normal_.empty()) p.normal[k] = normal_[i];
    if (!boundmode_.empty()) p.boundmode[k] = boundmode_[i];
    if (verlet) {
      p.vel_prev[k] = vel_pre_[i];
      p.rho_prev[k] = rho_pre_[i];
    }
  }
}

void CpuBackend::copy_records(const std::vector<uint32_t>& index, std::vector<mpi::ParticleRecord>& out) {
  for (uint32_t i : index)
    if (i >= id_.size()) fail("copy_records: index ", i, " of ", id_.size(), " particles");
  ParticleArrays p;
  copy_particles(index, p);
  out.resize(p.size());
  for (size_t k = 0; k < p.size(); ++k) {
    out[k] = mpi::pack(p, k);
    out[k].press = 0;  // the receiver computes it
  }
}

void CpuBackend::owned_near_faces(int axis, double lo, double hi, std::vector<uint32_t>& index,
                                  std::vector<double>& x) {
  index.clear();
  x.clear();
  for (size_t i = 0; i < id_.size(); ++i) {
    const double c = mpi::axis_value(pos_[i], axis);
    if (!is_halo(i) && !(lo < c && c < hi)) {
      index.push_back(uint32_t(i));
      x.push_back(c);
    }
  }
}

void CpuBackend::remove_and_append(const std::vector<uint32_t>& remove, const std::vector<mpi::ParticleRecord>& owned,
                                   const std::vector<mpi::ParticleRecord>& halo) {
  std::vector<uint8_t> gone(id_.size(), 0);
  for (uint32_t i : remove) {
    if (i >= id_.size()) fail("remove_and_append: index ", i, " of ", id_.size(), " particles");
    gone[i] = 1;
  }
  std::vector<uint32_t> keep;
  keep.reserve(id_.size());
  for (size_t i = 0; i < id_.size(); ++i)
    if (!gone[i] && !is_halo(i)) keep.push_back(uint32_t(i));
  permute(keep);
  halo_count_ = 0;
  mpi::RecordLayout layout;
  layout.normal = !normal_.empty();
  layout.boundmode = !boundmode_.empty();
  layout.verlet = setup_.algorithm == StepAlgorithm::Verlet;
  for (const auto* records : {&owned, &halo}) {
    ParticleArrays p = mpi::empty_arrays(layout, records->size());
    for (const mpi::ParticleRecord& r : *records) mpi::append(p, r, layout);
    append_particles(p, records == &halo);
  }
}

void CpuBackend::permute(const std::vector<uint32_t>& order) {
  auto& td = tmp_.d;
  auto& tf3 = tmp_.f3;
  auto& tf = tmp_.f;
  auto& tb = tmp_.b;
  auto& th = tmp_.h;
  auto& ti = tmp_.i;
  auto& ts = tmp_.s;
  gather(id_, order, ti);
  gather(mk_, order, th);
  gather(type_, order, tb);
  gather(pos_, order, td);
  gather(vel_, order, tf3);
  gather(rho_, order, tf);
  gather(excl_, order, tb);
  gather(halo_, order, tb);
  gather(pos_pre_, order, td);
  gather(vel_pre_, order, tf3);
  gather(rho_pre_, order, tf);
  gather(ace_, order, tf3);
  gather(drho_, order, tf);
  gather(press_, order, tf);
  gather(tensile_, order, tf);
  gather(tau_, order, ts);
  gather(normal_, order, tf3);
  gather(boundmode_, order, tb);
  gather(vel_visc_, order, tf3);
}

void CpuBackend::build_neighbours() {
  Stopwatch sw(timings_.neighbours);
  cells_.build(grid_, pos_.data(), excl_.data(), pos_.size());
  permute(cells_.order());
  // Which cells have fluid in reach: boundary particles elsewhere skip the interaction.
  const int nc = grid_.cell_count();
  cell_fluid_.assign(size_t(nc), 0);
  for (int c = 0; c < nc; ++c)
    for (uint32_t i = cells_.begin(c); i < cells_.end(c); ++i)
      if (type_[i] == uint8_t(ParticleType::Fluid)) {
        cell_fluid_[c] = 1;
        break;
      }
  cells_.dilate(cell_fluid_, cell_near_fluid_);
}

void CpuBackend::boundary_correction(Stage stage, const MotionStep* motions, int motion_count) {
  if (!wall_corrects(setup_.physics.bound, stage)) return;  // DBC never; SlipMode 1 before the predictor only
  Stopwatch sw(timings_.boundary_correction);
  cpu_mdbc_pass(*this, stage, motions, motion_count);  // cpu/cpu_mdbc.cpp
}

bool CpuBackend::boundmode_counts(uint64_t (&counts)[kBoundModeCount]) const {
  if (boundmode_.empty()) return false;
  for (auto& c : counts) c = 0;
  for (size_t i = 0; i < boundmode_.size(); ++i)
    if (type_[i] != uint8_t(ParticleType::Fluid) && excl_[i] == kExclNone && !is_halo(i) &&
        boundmode_[i] < kBoundModeCount)
      ++counts[boundmode_[i]];
  return true;
}

int CpuBackend::motion_slot(size_t i) const {
  const uint16_t mk = mk_[i];
  return mk < setup_.motion_of_mk.size() ? setup_.motion_of_mk[mk] : -1;
}

bool CpuBackend::bound_density_integrated(size_t i) const {
  return wall_integrates_density(setup_.physics.bound, boundmode_.data(), i);
}

void CpuBackend::flag_fluid(size_t i) {
  excl_[i] = exclusion_code(setup_.exclusion, pos_[i], vel_[i], rho_[i]);
}

void CpuBackend::move_boundaries(const MotionStep* motions, int motion_count) {
  if (motion_count == 0) return;
  const size_t n = id_.size();
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < n; ++i) {
    if (type_[i] != uint8_t(ParticleType::Moving) || is_halo(i)) continue;
    const int slot = motion_slot(i);
    if (slot < 0 || slot >= motion_count) continue;
    // Wrapped into the period, as the fluid is (a wall sliding along a periodic axis leaves it;
    // the CUDA backend wraps at its next sort).
    pos_[i] = grid_.wrapped(motion_apply(motions[slot], pos_[i]));
    vel_[i] = Vec3f(motion_velocity(motions[slot], pos_[i]));
    if (!normal_.empty()) normal_[i] = motion_normal(motions[slot], normal_[i]);
    if (!vel_visc_.empty() && wall_viscous_velocity_is_own(boundmode_.empty() ? nullptr : boundmode_.data(), i))
      vel_visc_[i] = vel_[i];
  }
}

ParticleUpdate CpuBackend::damped(ParticleUpdate u, const Vec3d& from, double dt) const {
  u.vel = damped_velocity(setup_.physics.damping, from + u.dx, u.vel, dt);
  return u;
}

void CpuBackend::apply_fluid_update(size_t i, const Vec3d& from, const ParticleUpdate& u) {
  pos_[i] = grid_.wrapped(from + u.dx);
  vel_[i] = u.vel;
  rho_[i] = u.rho;
  flag_fluid(i);
}

template <class Fn>
void CpuBackend::for_each_kept_particle(Fn&& fn) {
  const size_t n = id_.size();
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < n; ++i)
    if (excl_[i] == kExclNone && !is_halo(i)) fn(i, type_[i] == uint8_t(ParticleType::Fluid));
}

void CpuBackend::symplectic_predictor(double dt, const MotionStep* motions, int motion_count) {
  Stopwatch sw(timings_.integration);
  const PhysicsParams& p = setup_.physics;
  for_each_kept_particle([&](size_t i, bool fluid) {
    pos_pre_[i] = pos_[i];
    vel_pre_[i] = vel_[i];
    rho_pre_[i] = rho_[i];
    if (fluid)
      apply_fluid_update(i, pos_pre_[i], symplectic_predict_fluid(vel_[i], rho_[i], ace_[i], drho_[i],
                                                                  fluid_body_acceleration(body_forces_, mk_[i]), dt));
    else if (bound_density_integrated(i))
      rho_[i] = symplectic_predict_bound_rho(rho_[i], drho_[i], p.rho0, dt);
  });
  move_boundaries(motions, motion_count);
}

void CpuBackend::symplectic_corrector(double dt, const MotionStep* motions, int motion_count) {
  if (setup_.physics.shifting.mode != ShiftMode::None) {
    Stopwatch sw(timings_.shifting);
    cpu_shifting_pass(*this, dt);  // cpu/cpu_shifting.cpp: adds the shift to x^n (pos_pre_)
  }
  Stopwatch sw(timings_.integration);
  const PhysicsParams& p = setup_.physics;
  for_each_kept_particle([&](size_t i, bool fluid) {
    if (fluid)
      apply_fluid_update(i, pos_pre_[i],
                         damped(symplectic_correct_fluid(vel_pre_[i], rho_pre_[i], rho_[i], ace_[i], drho_[i],
                                                         fluid_body_acceleration(body_forces_, mk_[i]), dt),
                                pos_pre_[i], dt));
    else if (bound_density_integrated(i))
      rho_[i] = symplectic_correct_bound_rho(rho_pre_[i], rho_[i], drho_[i], p.rho0, dt);
  });
  move_boundaries(motions, motion_count);
}

void CpuBackend::verlet_update(double dt, bool euler, const MotionStep* motions, int motion_count) {
  Stopwatch sw(timings_.integration);
  const PhysicsParams& p = setup_.physics;
  for_each_kept_particle([&](size_t i, bool fluid) {
    if (fluid) {
      const ParticleUpdate u = damped(verlet_fluid(vel_[i], rho_[i], vel_pre_[i], rho_pre_[i], ace_[i], drho_[i],
                                                   fluid_body_acceleration(body_forces_, mk_[i]), dt, euler),
                                      pos_[i], dt);
      vel_pre_[i] = vel_[i];
      rho_pre_[i] = rho_[i];
      apply_fluid_update(i, pos_[i], u);
    } else {
      const float r = bound_density_integrated(i) ? verlet_bound_rho(rho_[i], rho_pre_[i], drho_[i], p.rho0, dt, euler)
                                                  : rho_[i];
      vel_pre_[i] = vel_[i];
      rho_pre_[i] = rho_[i];
      rho_[i] = r;
    }
  });
  move_boundaries(motions, motion_count);
}

HealthSums CpuBackend::health_sums() {
  unsigned long long nonfinite = 0;
  double kinetic = 0;
  const int64_t n = int64_t(id_.size());
#pragma omp parallel for reduction(+ : nonfinite, kinetic)
  for (int64_t i = 0; i < n; ++i) {
    if (is_halo(size_t(i))) continue;
    const Vec3d& x = pos_[i];
    const Vec3f& v = vel_[i];
    if (!all_finite<double>(x.x, x.y, x.z, v.x, v.y, v.z, rho_[i])) {
      ++nonfinite;
      continue;
    }
    if (type_[i] == uint8_t(ParticleType::Fluid)) kinetic += kinetic_per_mass<double>(v.x, v.y, v.z);
  }
  return {nonfinite, kinetic};
}

uint64_t CpuBackend::collect_excluded(std::vector<ExcludedParticle>& out) {
  // Flags were set by upload() and the integrators. After build_neighbours() the flagged
  // particles are the tail, so removing them keeps the cell ranges valid.
  std::vector<uint32_t> keep;
  keep.reserve(id_.size());
  uint64_t removed = 0;
  for (size_t i = 0; i < id_.size(); ++i) {
    if (excl_[i] == kExclNone) {
      keep.push_back(uint32_t(i));
      continue;
    }
    if (is_halo(i)) {  // its owner reports it
      --halo_count_;
      continue;
    }
    ExcludedParticle e;
    e.id = id_[i];
    e.mk = mk_[i];
    e.reason = excl_[i];
    e.pos = pos_[i];
    e.vel = vel_[i];
    e.rho = rho_[i];
    out.push_back(e);
    ++removed;
  }
  if (keep.size() < id_.size()) permute(keep);
  return removed;
}

}  // namespace sph

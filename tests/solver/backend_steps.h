#pragma once
// Drives a Backend for a fixed number of steps with solve's integrators (solver/run/integrator.h:
// the step sequence is written there once) and compares two backends' particle fields particle
// by particle (matched by id).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <unordered_map>
#include <vector>

#include "common/case_description.h"
#include "common/particle_file.h"
#include "solver/backend.h"
#include "solver/physics/timestep.h"
#include "solver/physics/walls.h"
#include "solver/run/integrator.h"
#include "solver/run/motion_driver.h"

namespace sph::test {

// The wall model of a case, as solve resolves it (Boundary, SlipMode; solver/physics/walls.h).
inline BoundModel bound_model_of(const Parameters& p) { return wall_bound(wall_model_of(p)); }

// `lists`: solve's --neighbour-list (the GPU backend's neighbour lists; the CPU ignores it).
inline BackendSetup backend_setup_for(const CaseDescription& cd, NeighbourListMode lists = NeighbourListMode::Auto) {
  const Parameters& par = cd.parameters;
  BackendSetup s;
  s.neighbour_list = lists;
  s.physics = make_physics_params(cd, bound_model_of(par));
  s.algorithm = par.step_algorithm;
  s.exclusion.domain_min = par.domain_min;
  s.exclusion.domain_max = par.domain_max;
  s.exclusion.check_x = !par.periodic_x;
  s.exclusion.check_y = cd.constants.dim == 3 && !par.periodic_y;
  s.exclusion.check_z = true;
  s.exclusion.rho_min = float(par.rhop_out_min);
  s.exclusion.rho_max = float(par.rhop_out_max);
  s.dt_all_particles = par.dt_all_particles != 0;
  const MotionDriver motion(cd);
  s.motion_of_mk = motion.motion_of_mk();
  s.floating_of_mk = motion.floating().body_of_mk();
  s.floating_particle_mass = motion.floating().particle_masses();
  return s;
}

struct SteppedRun {
  ParticleArrays particles;           // after the last step
  std::vector<double> dt;             // each step's dt
  std::vector<StepReductions> red;    // each step's first-stage reductions
  std::vector<ExcludedParticle> excluded;  // in the order they were collected
  std::vector<std::vector<uint64_t>> boundmode_counts;  // mDBC: each step's BoundMode counts
  std::vector<FloatingDriver::Record> bodies;  // floating bodies after the last step
  double time = 0;
  NeighbourListStats lists;  // what the backend's neighbour lists did
};

inline SteppedRun run_steps(Backend& b, const CaseDescription& cd, const ParticleArrays& initial, int steps,
                            NeighbourListMode lists = NeighbourListMode::Auto) {
  b.setup(backend_setup_for(cd, lists));
  b.upload(initial);
  SteppedRun out;
  std::vector<ExcludedParticle>& ex = out.excluded;
  b.collect_excluded(ex);
  MotionDriver motion(cd);
  const bool correct_in_corrector = wall_corrects(bound_model_of(cd.parameters), Stage::Corrector);
  const std::unique_ptr<Integrator> integrator = make_integrator(integrator_setup(cd, correct_in_corrector), b, motion);
  StepHooks hooks;
  hooks.flagged = [&](double) { b.collect_excluded(ex); };
  double time = 0;
  for (int step = 0; step < steps; ++step) {
    const StepResult r = integrator->step(time, uint64_t(step), hooks);
    time += r.dt;
    out.dt.push_back(r.dt);
    out.red.push_back(r.reductions);
    uint64_t counts[kBoundModeCount];
    if (b.boundmode_counts(counts)) out.boundmode_counts.emplace_back(counts, counts + kBoundModeCount);
  }
  b.collect_excluded(ex);
  for (int k = 0; k < motion.floating().count(); ++k) out.bodies.push_back(motion.floating().record(k));
  out.time = time;
  b.download(out.particles);
  out.lists = b.neighbour_list_stats();
  return out;
}

// Largest differences between two runs' fields, each particle matched by id.
struct FieldDiff {
  bool same_ids = true;
  double pos = 0, vel = 0, rho = 0;  // max |x_a - x_b| (m), |v_a - v_b| (m/s), |rho_a - rho_b|
  double rho_bound = 0;              // ... of boundary particles only
  size_t boundmode_mismatches = 0;   // particles whose BoundMode codes differ
  double max_disp = 0;               // max |x - x0| of run a: how far the particles moved
  double max_speed = 0;              // max |v| of run a
};

inline FieldDiff compare_fields(const ParticleArrays& a, const ParticleArrays& b, const ParticleArrays& initial) {
  FieldDiff d;
  if (a.size() != b.size()) {
    d.same_ids = false;
    return d;
  }
  std::unordered_map<uint32_t, size_t> in_b, in_0;
  for (size_t k = 0; k < b.size(); ++k) in_b[b.id[k]] = k;
  for (size_t k = 0; k < initial.size(); ++k) in_0[initial.id[k]] = k;
  for (size_t k = 0; k < a.size(); ++k) {
    const auto it = in_b.find(a.id[k]);
    if (it == in_b.end()) {
      d.same_ids = false;
      return d;
    }
    const size_t j = it->second;
    d.pos = std::max(d.pos, norm(a.pos[k] - b.pos[j]));
    d.vel = std::max(d.vel, double(norm(a.vel[k] - b.vel[j])));
    d.rho = std::max(d.rho, std::fabs(double(a.rho[k]) - double(b.rho[j])));
    if (a.type[k] != uint8_t(ParticleType::Fluid))
      d.rho_bound = std::max(d.rho_bound, std::fabs(double(a.rho[k]) - double(b.rho[j])));
    if (a.boundmode.size() == a.size() && b.boundmode.size() == b.size() && a.boundmode[k] != b.boundmode[j])
      ++d.boundmode_mismatches;
    d.max_disp = std::max(d.max_disp, norm(a.pos[k] - initial.pos[in_0.at(a.id[k])]));
    d.max_speed = std::max(d.max_speed, double(norm(a.vel[k])));
  }
  return d;
}

inline double max_relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0;
  for (size_t k = 0; k < std::min(a.size(), b.size()); ++k) m = std::max(m, std::fabs(a[k] - b[k]) / std::fabs(a[k]));
  return m;
}

}  // namespace sph::test

#pragma once
// Variable time step (docs/DESIGN.md section 4.4), the smallest of
//   force:    CFL sqrt(h/|a|max)                                       (a without gravity)
//   acoustic: CFL h / (max(c0, 10|v|max) + h max_ij(r.v/(r^2+eta^2)))  (DualSPHysics's two)
//   viscous:  0.125 h^2 / nu                 (laminar and laminar+SPS viscosity only)
// never below DtMin; DtFixed overrides.
//
// The viscous bound is the explicit diffusion limit of Morris, Fox & Zhu (1997), J. Comput.
// Phys. 136:214-226, who step with dt <= 0.25 h/c, dt <= 0.25 sqrt(h/|f|) and dt <= 0.125 h^2/nu:
// each bound carries its own coefficient. DualSPHysics's CFLnumber (0.2 by default) stands in
// for the 0.25 of the first two, so it multiplies those and not this one, which keeps its 0.125
// (multiplied by CFL it would be 0.025 h^2/nu, 5x stricter than the source for no stability
// gain). DualSPHysics has no such bound: its h max(r.v/(r^2+eta^2)) term is a velocity-shear
// bound that artificial viscosity needs, present for every viscosity. nu is the case's Visco
// times max(1, ViscoBoundFactor) (fluid-wall pairs diffuse with nu ViscoBoundFactor); SPS's
// eddy viscosity is not included (as in DualSPHysics, which has no bound on it either).
#include <cmath>

#include "common/case_description.h"
#include "common/hd.h"

namespace sph {

// What limited a step's dt (the run log's dt_limiter column).
enum class DtLimiter : int { Force = 0, Acoustic = 1, DtMin = 2, Fixed = 3, Viscous = 4 };

SPH_HD inline const char* dt_limiter_name(DtLimiter l) {
  switch (l) {
    case DtLimiter::Force: return "force";
    case DtLimiter::Acoustic: return "cfl";
    case DtLimiter::DtMin: return "dtmin";
    case DtLimiter::Viscous: return "viscous";
    default: return "fixed";
  }
}

// The per-step reductions every backend returns from its interaction pass.
struct StepReductions {
  double max_ace = 0;   // max |dv/dt - g| over fluid particles (m/s^2)
  double max_vel = 0;   // max |v| over fluid (and moving boundary with DtAllParticles)
  double max_visc = 0;  // max_ij v_ij . r_ij / (r^2 + eta^2) (1/s)
};

// The explicit viscous bound's coefficient (Morris et al. 1997), not multiplied by CFL.
constexpr double kViscousDtCoef = 0.125;

struct DtParams {
  double h = 0, c0 = 0, cfl = 0.2, dt_min = 0, dt_fixed = 0;
  double nu = 0;  // kinematic viscosity of the viscous bound (m^2/s); 0: no viscous bound
};

// The dt parameters of a case: laminar and laminar+SPS viscosity get the viscous bound.
inline DtParams make_dt_params(const CaseDescription& cd) {
  const Parameters& p = cd.parameters;
  DtParams d;
  d.h = cd.constants.h;
  d.c0 = cd.constants.c0;
  d.cfl = cd.constants.cflnumber;
  d.dt_min = p.dt_min;
  d.dt_fixed = p.dt_fixed;
  const bool laminar = p.visco_treatment == ViscoTreatment::Laminar || p.visco_treatment == ViscoTreatment::LaminarSPS;
  d.nu = laminar ? p.visco * fmax(1.0, p.visco_bound_factor) : 0.0;
  return d;
}

struct DtChoice {
  double dt = 0;
  DtLimiter limiter = DtLimiter::Force;
};

SPH_HD inline DtChoice compute_dt(const DtParams& p, const StepReductions& r) {
  DtChoice c;
  if (p.dt_fixed > 0) {
    c.dt = p.dt_fixed;
    c.limiter = DtLimiter::Fixed;
    return c;
  }
  const double dt_force = r.max_ace > 0 ? sqrt(p.h / r.max_ace) : HUGE_VAL;
  const double vmax = fmax(p.c0, 10.0 * r.max_vel);
  const double dt_cv = p.h / (vmax + p.h * fmax(r.max_visc, 0.0));
  if (dt_force < dt_cv) {
    c.dt = p.cfl * dt_force;
    c.limiter = DtLimiter::Force;
  } else {
    c.dt = p.cfl * dt_cv;
    c.limiter = DtLimiter::Acoustic;
  }
  if (p.nu > 0) {
    const double dt_visc = kViscousDtCoef * p.h * p.h / p.nu;
    if (dt_visc < c.dt) {
      c.dt = dt_visc;
      c.limiter = DtLimiter::Viscous;
    }
  }
  if (!(c.dt >= p.dt_min)) {  // also catches NaN
    c.dt = p.dt_min;
    c.limiter = DtLimiter::DtMin;
  }
  return c;
}

}  // namespace sph

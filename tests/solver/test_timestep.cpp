// The time-step rule (solver/physics/timestep.h): the explicit viscous bound 0.125 h^2/nu of
// Morris et al. (1997) takes over exactly where it crosses the acoustic bound
// CFL h / (max(c0, 10 |v|) + h max_visc), it is not multiplied by CFL, and only laminar
// viscosity (and laminar+SPS) has it.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/physics/timestep.h"

namespace sph {
namespace {

// Where 0.125 h^2/nu equals the acoustic bound: nu* = 0.125 h^2 / (CFL h / (c + h max_visc)).
double crossing_nu(const DtParams& p, const StepReductions& r) {
  const double acoustic = p.cfl * p.h / (std::fmax(p.c0, 10 * r.max_vel) + p.h * r.max_visc);
  return kViscousDtCoef * p.h * p.h / acoustic;
}

TEST(TimeStep, ViscousBoundTakesOverWhereItCrossesTheAcousticOne) {
  DtParams p;
  p.h = 0.0056568542494923806;  // sqrt(2) 0.004 (examples/07_couette)
  p.c0 = 1;
  p.cfl = 0.2;
  StepReductions r;
  r.max_ace = 1e-6;  // force bound far away
  for (const double max_visc : {0.0, 3.7}) {
    for (const double max_vel : {0.0, 0.25}) {  // 10 |v| above c0 in the second case
      r.max_visc = max_visc;
      r.max_vel = max_vel;
      const double nus = crossing_nu(p, r);
      const double acoustic = p.cfl * p.h / (std::fmax(p.c0, 10 * max_vel) + p.h * max_visc);
      // Just below nu*: the viscous bound is the larger, the acoustic one limits.
      p.nu = nus * (1 - 1e-9);
      DtChoice c = compute_dt(p, r);
      EXPECT_EQ(c.limiter, DtLimiter::Acoustic) << max_visc << " " << max_vel;
      EXPECT_DOUBLE_EQ(c.dt, acoustic);
      // Just above: the viscous bound, 0.125 h^2/nu itself (no CFL factor).
      p.nu = nus * (1 + 1e-9);
      c = compute_dt(p, r);
      EXPECT_EQ(c.limiter, DtLimiter::Viscous) << max_visc << " " << max_vel;
      EXPECT_DOUBLE_EQ(c.dt, kViscousDtCoef * p.h * p.h / p.nu);
      EXPECT_NEAR(c.dt / acoustic, 1.0, 2e-9);  // continuous through the switch
      EXPECT_STREQ(dt_limiter_name(c.limiter), "viscous");
      // Far above: dt falls as 1/nu.
      p.nu = 10 * nus;
      EXPECT_DOUBLE_EQ(compute_dt(p, r).dt, 0.1 * acoustic);
    }
  }
}

TEST(TimeStep, ForceBoundStillWinsWhenItIsSmallest) {
  DtParams p;
  p.h = 0.01;
  p.c0 = 10;
  p.cfl = 0.2;
  p.nu = 1e-6;  // viscous bound 12.5 s
  StepReductions r;
  r.max_ace = 1e5;  // force bound 0.2 sqrt(1e-7) = 6.3e-5 s, acoustic 0.2 h/c0 = 2e-4 s
  const DtChoice c = compute_dt(p, r);
  EXPECT_EQ(c.limiter, DtLimiter::Force);
  EXPECT_DOUBLE_EQ(c.dt, 0.2 * std::sqrt(0.01 / 1e5));
}

TEST(TimeStep, DtMinAndDtFixedStillOverride) {
  DtParams p;
  p.h = 0.01;
  p.c0 = 10;
  p.nu = 1;  // viscous bound 1.25e-5 s
  p.dt_min = 1e-4;
  StepReductions r;
  DtChoice c = compute_dt(p, r);
  EXPECT_EQ(c.limiter, DtLimiter::DtMin);
  EXPECT_DOUBLE_EQ(c.dt, 1e-4);
  p.dt_fixed = 3e-3;
  c = compute_dt(p, r);
  EXPECT_EQ(c.limiter, DtLimiter::Fixed);
  EXPECT_DOUBLE_EQ(c.dt, 3e-3);
}

TEST(TimeStep, OnlyLaminarViscosityHasTheViscousBound) {
  CaseDescription cd;
  cd.constants.h = 0.02;
  cd.constants.c0 = 5;
  cd.constants.cflnumber = 0.15;
  cd.parameters.visco = 0.25;
  cd.parameters.visco_bound_factor = 1;
  cd.parameters.visco_treatment = ViscoTreatment::Artificial;  // Visco is alpha here
  EXPECT_EQ(make_dt_params(cd).nu, 0.0);
  cd.parameters.visco_treatment = ViscoTreatment::Laminar;
  DtParams d = make_dt_params(cd);
  EXPECT_EQ(d.nu, 0.25);
  EXPECT_EQ(d.h, 0.02);
  EXPECT_EQ(d.c0, 5.0);
  EXPECT_EQ(d.cfl, 0.15);
  cd.parameters.visco_treatment = ViscoTreatment::LaminarSPS;
  EXPECT_EQ(make_dt_params(cd).nu, 0.25);
  cd.parameters.visco_bound_factor = 2;  // fluid-wall pairs diffuse with 2 nu
  EXPECT_EQ(make_dt_params(cd).nu, 0.5);
  cd.parameters.visco_bound_factor = 0;  // no wall friction: the fluid's nu
  EXPECT_EQ(make_dt_params(cd).nu, 0.25);
}

}  // namespace
}  // namespace sph

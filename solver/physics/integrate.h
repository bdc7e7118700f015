#pragma once
// Per-particle updates of the Symplectic and Verlet schemes (docs/DESIGN.md sections 4.1-4.3) and the
// exclusion test. The interaction stores dv/dt WITHOUT gravity; gravity is added here.
// Position updates are returned as displacements (double) so that a backend can keep
// positions in double or as float relative to a cell.
#include <cmath>
#include <cstdint>

#include "common/hd.h"
#include "common/vec.h"

namespace sph {

struct ParticleUpdate {
  Vec3d dx;   // displacement from the reference position of the stage
  Vec3f vel;
  float rho = 0;
};

// Symplectic predictor, fluid: x, v, rho from step n to n+1/2 (x uses v^n).
SPH_HD SPH_INLINE ParticleUpdate symplectic_predict_fluid(const Vec3f& vel_n, float rho_n, const Vec3f& ace,
                                                          float drho, const Vec3f& gravity, double dt) {
  const float hdt = float(0.5 * dt);
  ParticleUpdate u;
  u.dx = Vec3d(vel_n) * (0.5 * dt);
  u.vel = vel_n + (ace + gravity) * hdt;
  u.rho = rho_n + drho * hdt;
  return u;
}

// Symplectic corrector, fluid: v^{n+1} = v^n + dt a^{n+1/2}, rho^{n+1} = rho^n (2-e)/(2+e),
// e = -(drho/rho)^{n+1/2} dt, x^{n+1} = x^n + dt (v^n + v^{n+1})/2.
SPH_HD SPH_INLINE ParticleUpdate symplectic_correct_fluid(const Vec3f& vel_n, float rho_n, float rho_half,
                                                          const Vec3f& ace, float drho, const Vec3f& gravity,
                                                          double dt) {
  ParticleUpdate u;
  u.vel = vel_n + (ace + gravity) * float(dt);
  const float e = -(drho / rho_half) * float(dt);
  u.rho = rho_n * (2.f - e) / (2.f + e);
  u.dx = (Vec3d(vel_n) + Vec3d(u.vel)) * (0.5 * dt);
  return u;
}

// DBC boundary density: integrated like the fluid's, kept >= rho0.
SPH_HD SPH_INLINE float symplectic_predict_bound_rho(float rho_n, float drho, float rho0, double dt) {
  return fmaxf(rho0, rho_n + drho * float(0.5 * dt));
}

SPH_HD SPH_INLINE float symplectic_correct_bound_rho(float rho_n, float rho_half, float drho, float rho0,
                                                     double dt) {
  const float e = -(drho / rho_half) * float(dt);
  return fmaxf(rho0, rho_n * (2.f - e) / (2.f + e));
}

// Verlet, fluid: x^{n+1} = x^n + dt v^n + dt^2/2 a^n; v^{n+1} = v^{n-1} + 2 dt a^n and
// rho^{n+1} = rho^{n-1} + 2 dt drho^n, or on an Euler step v^n + dt a^n, rho^n + dt drho^n.
// The caller then sets (v, rho)_prev = (v, rho)^n.
SPH_HD SPH_INLINE ParticleUpdate verlet_fluid(const Vec3f& vel_n, float rho_n, const Vec3f& vel_prev,
                                              float rho_prev, const Vec3f& ace, float drho,
                                              const Vec3f& gravity, double dt, bool euler) {
  const Vec3f a = ace + gravity;
  ParticleUpdate u;
  u.dx = Vec3d(vel_n) * dt + Vec3d(a) * (0.5 * dt * dt);
  if (euler) {
    u.vel = vel_n + a * float(dt);
    u.rho = rho_n + drho * float(dt);
  } else {
    u.vel = vel_prev + a * float(2.0 * dt);
    u.rho = rho_prev + drho * float(2.0 * dt);
  }
  return u;
}

SPH_HD SPH_INLINE float verlet_bound_rho(float rho_n, float rho_prev, float drho, float rho0, double dt,
                                         bool euler) {
  return fmaxf(rho0, euler ? rho_n + drho * float(dt) : rho_prev + drho * float(2.0 * dt));
}

// Exclusion of fluid particles (docs/DESIGN.md section 4.5). Codes stored per particle.
inline constexpr uint8_t kExclNone = 0;
inline constexpr uint8_t kExclOut = 1;   // left the simulation domain
inline constexpr uint8_t kExclRho = 2;   // density outside [RhopOutMin, RhopOutMax]
inline constexpr uint8_t kExclNaN = 3;   // non-finite position, velocity or density

SPH_HD inline const char* exclusion_reason_name(uint8_t code) {
  return code == kExclOut ? "out" : code == kExclRho ? "rho" : code == kExclNaN ? "nan" : "none";
}

struct ExclusionLimits {
  Vec3d domain_min, domain_max;
  bool check_x = true, check_y = true, check_z = true;  // false on periodic axes (and y in 2D)
  float rho_min = 0, rho_max = 0;
};

SPH_HD SPH_INLINE uint8_t exclusion_code(const ExclusionLimits& l, const Vec3d& x, const Vec3f& v, float rho) {
  const double s = x.x + x.y + x.z + double(v.x) + double(v.y) + double(v.z) + double(rho);
  if (!(s - s == 0.0)) return kExclNaN;  // inf or NaN anywhere (no isfinite on both sides)
  if ((l.check_x && (x.x < l.domain_min.x || x.x > l.domain_max.x)) ||
      (l.check_y && (x.y < l.domain_min.y || x.y > l.domain_max.y)) ||
      (l.check_z && (x.z < l.domain_min.z || x.z > l.domain_max.z)))
    return kExclOut;
  if (!(rho >= l.rho_min && rho <= l.rho_max)) return kExclRho;
  return kExclNone;
}

}  // namespace sph

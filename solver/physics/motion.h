#pragma once
// Prescribed boundary motions (docs/DESIGN.md section 6): displacement, velocity and acceleration
// of one motion segment at time t, and the rigid increment a backend applies to the moving
// particles between two times. Motions are relative: the drawn geometry is the body's
// position at the segment's start. Plain structs (the mvrotfile table by pointer) so that the
// header compiles under nvcc; the host fills them from common/case_description.h.
#include <cmath>

#include "common/hd.h"
#include "common/vec.h"

namespace sph {

enum class MotionType : int { Rect = 0, RectSinu = 1, RotSinu = 2, RotFile = 3, Piston = 4 };

struct MotionParams {
  MotionType type = MotionType::Rect;
  double start = 0, duration = HUGE_VAL;
  Vec3d velocity{};                      // Rect
  Vec3d ampl{}, freq{}, phase{};         // RectSinu: per axis, m, Hz, rad
  Vec3d axis_p1{}, axis_p2{};            // RotSinu, RotFile
  double rot_ampl_deg = 0, rot_freq = 0, rot_phase = 0;
  const double* table_time = nullptr;    // RotFile: time (s, from start), angle (deg)
  const double* table_angle_deg = nullptr;
  int table_size = 0;
  // Piston: stroke from H, T, depth (first order), optional Madsen second order, ramp.
  double depth = 0, wave_height = 0, wave_period = 0, wave_phase = 0, ramp_time = 0;
  bool second_order = false;
  Vec3d direction{1, 0, 0};
  double gravity = 9.81;
};

// Kinematics of a segment at time t: translation disp/vel/acc, or a rotation about the fixed
// axis (axis_p, axis_u) by angle/ang_vel/ang_acc (rad).
struct MotionSample {
  bool rotation = false;
  Vec3d disp{}, vel{}, acc{};
  double angle = 0, ang_vel = 0, ang_acc = 0;
  Vec3d axis_p{}, axis_u{};
};

// --- piston wavemaker -----------------------------------------------------------------
// Wave number from omega^2 = g k tanh(k d) (Newton on kd, started from the deep/shallow blend).
SPH_HD inline double piston_wavenumber(double depth, double period, double g) {
  const double pi = 3.14159265358979323846;
  const double omega = 2 * pi / period;
  const double k0d = omega * omega * depth / g;  // deep-water kd
  double x = k0d > 1 ? k0d : sqrt(k0d);          // x = kd
  for (int it = 0; it < 50; ++it) {
    const double th = tanh(x);
    const double f = x * th - k0d;
    const double df = th + x * (1 - th * th);
    const double nx = x - f / df;
    if (fabs(nx - x) < 1e-15 * fmax(1.0, x)) { x = nx; break; }
    x = nx;
  }
  return x / depth;
}

// H/S = 2 (cosh 2kd - 1) / (sinh 2kd + 2kd) (Biesel): the full stroke S for wave height H.
SPH_HD inline double piston_height_over_stroke(double k, double depth) {
  const double kd2 = 2 * k * depth;
  return 2 * (cosh(kd2) - 1) / (sinh(kd2) + kd2);
}

SPH_HD inline double piston_stroke(double wave_height, double k, double depth) {
  return wave_height / piston_height_over_stroke(k, depth);
}

// Madsen (1971) second-order amplitude: x2 = A2 sin(2 omega t + 2 phase),
// A2 = H^2/(32 d) (3 cosh kd / sinh^3 kd - 2/m1), m1 = H/S.
SPH_HD inline double piston_second_order_amplitude(double wave_height, double k, double depth) {
  const double kd = k * depth, s = sinh(kd);
  return wave_height * wave_height / (32 * depth) *
         (3 * cosh(kd) / (s * s * s) - 2 / piston_height_over_stroke(k, depth));
}

// Ramp r(tau) = (1 - cos(pi tau / Tr)) / 2 over the first Tr seconds, with r' and r''.
SPH_HD inline void piston_ramp(double tau, double tr, double& r, double& dr, double& ddr) {
  const double pi = 3.14159265358979323846;
  if (tr <= 0 || tau >= tr) { r = 1; dr = 0; ddr = 0; return; }
  if (tau <= 0) { r = 0; dr = 0; ddr = 0; return; }
  const double w = pi / tr;
  r = 0.5 * (1 - cos(w * tau));
  dr = 0.5 * w * sin(w * tau);
  ddr = 0.5 * w * w * cos(w * tau);
}

// Piston paddle position along its direction (m) at time tau from the start, with its
// first and second derivatives; absolute, i.e. not yet relative to tau = 0.
SPH_HD inline void piston_position(const MotionParams& m, double tau, double& x, double& v, double& a) {
  const double pi = 3.14159265358979323846;
  const double omega = 2 * pi / m.wave_period;
  const double k = piston_wavenumber(m.depth, m.wave_period, m.gravity);
  const double a1 = 0.5 * piston_stroke(m.wave_height, k, m.depth);
  const double a2 = m.second_order ? piston_second_order_amplitude(m.wave_height, k, m.depth) : 0.0;
  const double p1 = omega * tau + m.wave_phase, p2 = 2 * p1;
  const double f = a1 * sin(p1) + a2 * sin(p2);
  const double df = a1 * omega * cos(p1) + 2 * a2 * omega * cos(p2);
  const double ddf = -a1 * omega * omega * sin(p1) - 4 * a2 * omega * omega * sin(p2);
  double r, dr, ddr;
  piston_ramp(tau, m.ramp_time, r, dr, ddr);
  x = r * f;
  v = dr * f + r * df;
  a = ddr * f + 2 * dr * df + r * ddf;
}

// --- one segment at time t ---------------------------------------------------------------
SPH_HD inline MotionSample motion_sample(const MotionParams& m, double t) {
  const double pi = 3.14159265358979323846, deg = pi / 180;
  MotionSample s;
  const bool active = t >= m.start && t < m.start + m.duration;
  const double tau = fmin(fmax(t - m.start, 0.0), m.duration);
  if (m.type == MotionType::RotSinu || m.type == MotionType::RotFile) {
    s.rotation = true;
    s.axis_p = m.axis_p1;
    const Vec3d ax = m.axis_p2 - m.axis_p1;
    s.axis_u = ax / norm(ax);
  }
  switch (m.type) {
    case MotionType::Rect:
      s.disp = m.velocity * tau;
      if (active) s.vel = m.velocity;
      break;
    case MotionType::RectSinu:
      for (int c = 0; c < 3; ++c) {
        const double w = 2 * pi * m.freq[c], ph = w * tau + m.phase[c];
        s.disp[c] = m.ampl[c] * (sin(ph) - sin(m.phase[c]));
        if (active) {
          s.vel[c] = m.ampl[c] * w * cos(ph);
          s.acc[c] = -m.ampl[c] * w * w * sin(ph);
        }
      }
      break;
    case MotionType::RotSinu: {
      const double w = 2 * pi * m.rot_freq, ph = w * tau + m.rot_phase, a = m.rot_ampl_deg * deg;
      s.angle = a * (sin(ph) - sin(m.rot_phase));
      if (active) {
        s.ang_vel = a * w * cos(ph);
        s.ang_acc = -a * w * w * sin(ph);
      }
      break;
    }
    case MotionType::RotFile: {
      const int n = m.table_size;
      if (n == 0) break;
      const double* tt = m.table_time;
      const double* aa = m.table_angle_deg;
      double ang = aa[n - 1], rate = 0;
      if (tau <= tt[0]) {
        ang = aa[0];
      } else {
        for (int i = 0; i + 1 < n; ++i) {
          if (tau < tt[i + 1]) {
            rate = (aa[i + 1] - aa[i]) / (tt[i + 1] - tt[i]);
            ang = aa[i] + rate * (tau - tt[i]);
            break;
          }
        }
      }
      s.angle = (ang - aa[0]) * deg;
      if (active) s.ang_vel = rate * deg;
      break;
    }
    case MotionType::Piston: {
      double x0, v0, a0, x, v, a;
      piston_position(m, 0.0, x0, v0, a0);
      piston_position(m, tau, x, v, a);
      const Vec3d u = m.direction / norm(m.direction);
      s.disp = u * (x - x0);
      if (active) {
        s.vel = u * v;
        s.acc = u * a;
      }
      break;
    }
  }
  return s;
}

// --- rigid increment applied by the backends ---------------------------------------------
// x' = R(dangle about axis) (x - axis_p) + axis_p + translate; then the point's velocity and
// acceleration at the new time from vel/ang_vel and acc/ang_acc.
struct MotionStep {
  Vec3d translate{};
  bool rotate = false;
  Vec3d axis_p{}, axis_u{};
  double dangle = 0;
  Vec3d vel{}, acc{};
  double ang_vel = 0, ang_acc = 0;
};

SPH_HD inline Vec3d rotate_about(const Vec3d& x, const Vec3d& p, const Vec3d& u, double angle) {
  const Vec3d r = x - p;
  const double c = cos(angle), s = sin(angle);
  // Rodrigues: r c + (u x r) s + u (u.r)(1 - c)
  return p + r * c + cross(u, r) * s + u * (dot(u, r) * (1 - c));
}

SPH_HD inline Vec3d motion_apply(const MotionStep& m, const Vec3d& x) {
  Vec3d y = m.rotate ? rotate_about(x, m.axis_p, m.axis_u, m.dangle) : x;
  return y + m.translate;
}

SPH_HD inline Vec3d motion_velocity(const MotionStep& m, const Vec3d& x) {
  if (!m.rotate) return m.vel;
  return m.vel + cross(m.axis_u, x - m.axis_p) * m.ang_vel;
}

SPH_HD inline Vec3d motion_acceleration(const MotionStep& m, const Vec3d& x) {
  if (!m.rotate) return m.acc;
  const Vec3d r = x - m.axis_p;
  const Vec3d u = m.axis_u;
  return m.acc + cross(u, r) * m.ang_acc + (u * dot(u, r) - r) * (m.ang_vel * m.ang_vel);
}

}  // namespace sph

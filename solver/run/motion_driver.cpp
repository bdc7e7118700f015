#include "solver/run/motion_driver.h"

#include <cmath>

#include "common/error.h"

namespace sph {

MotionParams MotionDriver::to_params(const MotionSegment& s, double gravity) {
  MotionParams m;
  switch (s.kind) {
    case MotionKind::Rect: m.type = MotionType::Rect; break;
    case MotionKind::RectSinu: m.type = MotionType::RectSinu; break;
    case MotionKind::RotSinu: m.type = MotionType::RotSinu; break;
    case MotionKind::RotFile: m.type = MotionType::RotFile; break;
    case MotionKind::Piston: m.type = MotionType::Piston; break;
  }
  m.start = s.start;
  m.duration = s.duration;
  m.velocity = s.velocity;
  m.ampl = s.ampl;
  m.freq = s.freq;
  m.phase = s.phase;
  m.axis_p1 = s.axis_p1;
  m.axis_p2 = s.axis_p2;
  m.rot_ampl_deg = s.rot_ampl_deg;
  m.rot_freq = s.rot_freq;
  m.rot_phase = s.rot_phase;
  m.table_time = s.table_time.data();
  m.table_angle_deg = s.table_angle_deg.data();
  m.table_size = int(s.table_time.size());
  m.depth = s.depth;
  m.wave_height = s.wave_height;
  m.wave_period = s.wave_period;
  m.wave_phase = s.wave_phase;
  m.ramp_time = s.ramp_time;
  m.second_order = s.second_order;
  m.direction = s.direction;
  m.gravity = gravity;
  return m;
}

MotionDriver::MotionDriver(const CaseDescription& cd) {
  const double g = norm(cd.constants.gravity);
  motions_.resize(cd.motions.size());
  for (size_t k = 0; k < cd.motions.size(); ++k) {
    Body& b = motions_[k];
    b.segments = cd.motions[k].segments;
    for (const auto& s : b.segments) {
      if ((s.kind == MotionKind::RotSinu || s.kind == MotionKind::RotFile) && norm(s.axis_p2 - s.axis_p1) == 0)
        fail("motion of mkbound ", cd.motions[k].mkbound, ": rotation axis has two equal points");
      if (s.kind == MotionKind::Piston && !(s.depth > 0 && s.wave_period > 0))
        fail("motion of mkbound ", cd.motions[k].mkbound, ": piston needs depth > 0 and period > 0");
      b.params.push_back(to_params(s, g));
    }
  }
  unsigned max_mk = 0;
  for (const auto& blk : cd.mk_blocks) max_mk = std::max(max_mk, blk.mk);
  motion_of_mk_.assign(max_mk + 1, -1);
  for (const auto& blk : cd.mk_blocks)
    if (blk.type == ParticleType::Moving && blk.motion >= 0) motion_of_mk_[blk.mk] = blk.motion;
  steps_.resize(motions_.size());
}

const std::vector<MotionStep>& MotionDriver::steps(double t0, double t1) {
  for (size_t k = 0; k < motions_.size(); ++k) {
    MotionStep st;
    for (const MotionParams& m : motions_[k].params) {
      const MotionSample a = motion_sample(m, t0), b = motion_sample(m, t1);
      if (!b.rotation) {
        st.translate += b.disp - a.disp;
        st.vel += b.vel;
        st.acc += b.acc;
        continue;
      }
      const double dangle = b.angle - a.angle;
      if (dangle == 0 && b.ang_vel == 0 && b.ang_acc == 0) continue;
      // Same axis up to rounding: axis_u is a unit vector; axis_p is a length, so its tolerance is
      // relative to the points' own size (an absolute 1e-12 m would not be scale-free: tests/similarity).
      if (st.rotate && (norm(st.axis_u - b.axis_u) > 1e-12 ||
                        norm(st.axis_p - b.axis_p) > 1e-12 * (norm(st.axis_p) + norm(b.axis_p))))
        fail("two rotations about different axes act on one body at t = ", t1, " (not supported)");
      st.rotate = true;
      st.axis_p = b.axis_p;
      st.axis_u = b.axis_u;
      st.dangle += dangle;
      st.ang_vel += b.ang_vel;
      st.ang_acc += b.ang_acc;
    }
    steps_[k] = st;
  }
  return steps_;
}

}  // namespace sph

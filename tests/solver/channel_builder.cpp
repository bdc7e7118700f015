#include "channel_builder.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sph::test {

namespace {

// The plates of a periodic channel of gap `gap` from tank_builder's periodic floor: the floor's
// layers stay and a ceiling of the same layers is added above z = gap (type `top_type`; a moving
// ceiling gets mk `top_mk`, mkbound 1 and motion 0, a fixed one the floor's mk). Normals
// n = (interface point) - x_b with the interfaces at z = 0 and z = gap. Boundary particles
// first (floor, ceiling), then the fluid, with the mk blocks to match.
void add_ceiling(BuiltCase& bc, const TankSpec& s, double gap, ParticleType top_type, uint16_t top_mk) {
  const double dp = s.dp;
  ParticleArrays in = bc.particles, all;
  std::vector<size_t> bound, fluid;
  for (size_t i = 0; i < in.size(); ++i) (in.type[i] == uint8_t(ParticleType::Fluid) ? fluid : bound).push_back(i);
  auto push = [&](const Vec3d& x, float rho, uint8_t type, uint16_t mk, const Vec3f& n) {
    all.id.push_back(uint32_t(all.id.size()));
    all.pos.push_back(x);
    all.vel.push_back({});
    all.rho.push_back(rho);
    all.type.push_back(type);
    all.mk.push_back(mk);
    all.normal.push_back(n);
  };
  const float rho0 = float(bc.cd.constants.rho0);
  for (size_t i : bound) push(in.pos[i], rho0, in.type[i], in.mk[i], Vec3f(0, 0, float(-in.pos[i].z)));
  const size_t nfloor = all.size();
  const bool moving = top_type != ParticleType::Fixed;
  const uint16_t mk = moving ? top_mk : in.mk[bound[0]];
  const int nx = int(std::lround(s.length / dp));
  for (int k = 0; k < s.layers; ++k)
    for (int ix = 0; ix < nx; ++ix) {
      const Vec3d x{(ix + 0.5) * dp, 0, gap + (k + 0.5) * dp};
      push(x, rho0, uint8_t(top_type), mk, Vec3f(0, 0, float(gap - x.z)));
    }
  const size_t nb = all.size();
  for (size_t i : fluid) push(in.pos[i], rho0, in.type[i], in.mk[i], Vec3f{});
  bc.particles = all;
  for (MkBlock& b : bc.cd.mk_blocks) {
    if (b.type == ParticleType::Fluid) {
      b.begin = nb;
    } else {
      b.begin = 0;
      b.count = moving ? nfloor : nb;
    }
  }
  if (moving) {
    MkBlock m;
    m.mk = top_mk;
    m.type = top_type;
    m.local = 1;
    m.begin = nfloor;
    m.count = nb - nfloor;
    m.motion = 0;
    bc.cd.mk_blocks.insert(bc.cd.mk_blocks.begin() + 1, m);
  }
  bc.cd.particle_count = all.size();
  bc.cd.has_normals = true;
}

// The spec of a periodic 2D channel of gap `gap` with `across` fluid rows between the plates.
TankSpec channel_spec(double gap, int across, int length_dp, int layers) {
  TankSpec s;
  s.dim = 2;
  s.dp = gap / across;
  s.length = length_dp * s.dp;
  s.height = gap;
  s.fluid_length = s.length;
  s.fluid_height = gap;
  s.layers = layers;
  s.periodic_x = true;
  s.hydrostatic_boundary = false;
  s.domain_top = gap + 5 * s.dp;
  return s;
}

// Laminar viscosity nu (also at the walls), Molteni DDT (no hydrostatic term to keep), mDBC.
void set_channel_physics(CaseDescription& cd, double nu, SlipMode slip, double tmax, double tout) {
  Parameters& p = cd.parameters;
  p.visco_treatment = ViscoTreatment::Laminar;
  p.visco = nu;
  p.visco_bound_factor = 1;
  p.density_dt = DensityDiffusion::Molteni;
  p.boundary = BoundaryMethod::MDBC;
  p.slip_mode = slip;
  p.time_max = tmax;
  p.time_out = tout;
}

}  // namespace

// A periodic channel: tank_builder's periodic floor, plus a fixed ceiling of the same layers
// above z = L, driven by the body force F along x (given as gravity).
BuiltCase build_channel(int across, SlipMode slip, double tmax, double tout, const ChannelShape& shape) {
  TankSpec s = channel_spec(kChannelL, across, shape.length_dp, std::max(3, int(std::ceil(2 * shape.hdp))));
  s.hdp = shape.hdp;
  s.speedsound = 10;  // 100 v_max
  s.gravity = {kChannelF, 0, 0};
  BuiltCase bc = build_tank(s, [&](CaseDescription& cd) { set_channel_physics(cd, kChannelNu, slip, tmax, tout); });
  add_ceiling(bc, s, kChannelL, ParticleType::Fixed, 0);
  return bc;
}

// The same channel without a body force and with the ceiling sliding along the period.
BuiltCase build_couette(int across, SlipMode slip, double tmax, double tout) {
  TankSpec s = channel_spec(kCouetteGap, across, 10, 3);  // 10 dp: as examples/07_couette
  s.coefh = 1;                                           // h = sqrt(2) dp
  s.speedsound = 100 * kCouetteU;
  s.gravity = {0, 0, 0};
  BuiltCase bc = build_tank(s, [&](CaseDescription& cd) { set_channel_physics(cd, kCouetteNu, slip, tmax, tout); });
  add_ceiling(bc, s, kCouetteGap, ParticleType::Moving, 12);
  MotionSegment slide;
  slide.kind = MotionKind::Rect;
  slide.start = 0;
  slide.velocity = {kCouetteU, 0, 0};
  bc.cd.motions = {Motion{1, {slide}}};
  return bc;
}

BuiltCase build_film_3d(int inc_y_dp, bool new_mdbc, bool twice) {
  TankSpec s;
  s.dim = 3;
  s.dp = 0.01;
  s.hdp = 1.3;
  const double period = 8 * s.dp, inc = inc_y_dp * s.dp;
  s.length = twice ? 2 * period : period;
  s.width = 6 * s.dp;
  s.height = 8 * s.dp;
  s.fluid_length = s.length;
  s.fluid_width = s.width;
  s.fluid_height = s.height;
  s.periodic_x = s.periodic_y = true;
  s.gravity = {0.05 * 9.81, 0, -9.81};
  s.speedsound = 6;  // 10 times the film's speed
  s.domain_top = 3 * s.height;
  BuiltCase bc = build_tank(s, [&](CaseDescription& cd) {
    Parameters& p = cd.parameters;
    if (!twice) p.periodic_x_inc = {0, inc, 0};
    if (new_mdbc) {
      p.boundary = BoundaryMethod::MDBC;
      p.slip_mode = SlipMode::NoSlip;
    }
  });
  ParticleArrays& p = bc.particles;
  p.normal.assign(p.size(), Vec3f{});
  const double kPi = 3.14159265358979323846;
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec3d& x = p.pos[i];
    if (p.type[i] == uint8_t(ParticleType::Fluid)) {
      const double y = x.x < period ? x.y : x.y + inc;
      p.vel[i].x = float(0.5 + 0.1 * std::sin(2 * kPi * y / s.width));
    } else if (new_mdbc) {
      p.normal[i] = Vec3f(0, 0, float(-x.z));
    }
  }
  bc.cd.has_normals = new_mdbc;
  return bc;
}

}  // namespace sph::test

#include "channel_builder.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sph::test {

// A periodic channel: tank_builder's periodic floor, plus a ceiling of the same layers above
// z = L; normals n = (interface point) - x_b with the interfaces at z = 0 and z = L.
BuiltCase build_channel(int across, SlipMode slip, double tmax, double tout, const ChannelShape& shape) {
  TankSpec s;
  s.dim = 2;
  s.dp = kChannelL / across;
  s.hdp = shape.hdp;
  s.length = shape.length_dp * s.dp;
  s.height = kChannelL;
  s.fluid_length = s.length;
  s.fluid_height = kChannelL;
  s.layers = std::max(3, int(std::ceil(2 * shape.hdp)));  // walls at least 2h thick
  s.periodic_x = true;
  s.speedsound = 10;  // 100 v_max
  s.gravity = {kChannelF, 0, 0};
  s.hydrostatic_boundary = false;
  s.domain_top = kChannelL + 5 * s.dp;
  BuiltCase bc = build_tank(s, [&](CaseDescription& cd) {
    Parameters& p = cd.parameters;
    p.visco_treatment = ViscoTreatment::Laminar;
    p.visco = kChannelNu;
    p.visco_bound_factor = 1;
    p.density_dt = DensityDiffusion::Molteni;  // no hydrostatic term: the force is along x
    p.boundary = BoundaryMethod::MDBC;
    p.slip_mode = slip;
    p.time_max = tmax;
    p.time_out = tout;
  });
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
  const int nx = int(std::lround(s.length / dp));
  for (int k = 0; k < s.layers; ++k)
    for (int ix = 0; ix < nx; ++ix) {
      const Vec3d x{(ix + 0.5) * dp, 0, kChannelL + (k + 0.5) * dp};
      push(x, rho0, uint8_t(ParticleType::Fixed), in.mk[bound[0]], Vec3f(0, 0, float(kChannelL - x.z)));
    }
  const size_t nb = all.size();
  for (size_t i : fluid) push(in.pos[i], rho0, in.type[i], in.mk[i], Vec3f{});
  bc.particles = all;
  for (MkBlock& b : bc.cd.mk_blocks) {
    if (b.type == ParticleType::Fluid) {
      b.begin = nb;
    } else {
      b.begin = 0;
      b.count = nb;
    }
  }
  bc.cd.particle_count = all.size();
  bc.cd.has_normals = true;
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

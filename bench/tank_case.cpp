#include "tank_case.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "common/eos.h"

namespace sph::bench {

namespace fs = std::filesystem;

void use_new_mdbc(TankCase& c, const TankCaseSpec& s) {
  ParticleArrays& p = c.particles;
  const double support = 2 * c.cd.constants.h;
  p.normal.assign(p.size(), Vec3f{});
  for (size_t i = 0; i < p.size(); ++i) {
    if (p.type[i] == uint8_t(ParticleType::Fluid)) continue;
    const Vec3d& x = p.pos[i];
    const Vec3d in{std::clamp(x.x, 0.0, s.length), s.dim == 3 ? std::clamp(x.y, 0.0, s.width) : x.y,
                   std::max(x.z, 0.0)};
    const Vec3d n = in - x;
    if (norm(n) <= support) p.normal[i] = Vec3f(n);
  }
  c.cd.has_normals = true;
  c.cd.parameters.boundary = BoundaryMethod::MDBC;
  c.cd.parameters.slip_mode = SlipMode::NoSlip;
}

TankCase build_tank_case(const TankCaseSpec& s) {
  TankCase out;
  CaseDescription& cd = out.cd;
  Constants& c = cd.constants;
  Parameters& p = cd.parameters;
  c.dim = s.dim;
  c.dp = s.dp;
  c.gravity = s.gravity;
  c.coefh = s.coefh;
  c.hdp = s.hdp;
  c.coefsound = s.coefsound;
  c.cflnumber = s.cfl;
  p.step_algorithm = StepAlgorithm::Symplectic;
  p.kernel = KernelType::Wendland;
  p.visco_treatment = ViscoTreatment::Artificial;
  p.visco = 0.01;
  p.density_dt = DensityDiffusion::Fourtakas;
  p.density_dt_value = 0.1;
  p.periodic_x = s.periodic_x;
  p.periodic_y = s.periodic_y;
  derive_constants(c, p, s.fluid_height, -1, -1, s.speedsound);
  const double dp = s.dp, lay = s.layers * dp;
  const bool d3 = s.dim == 3;

  // Lattice index ranges covering walls and fluid.
  const int ix0 = s.periodic_x ? 0 : -s.layers, ix1 = int(std::lround(s.length / dp)) + (s.periodic_x ? 0 : s.layers);
  const int iy0 = d3 ? (s.periodic_y ? 0 : -s.layers) : 0,
            iy1 = d3 ? int(std::lround(s.width / dp)) + (s.periodic_y ? 0 : s.layers) : 1;
  const int iz0 = s.floor ? -s.layers : 0, iz1 = int(std::lround(s.height / dp));
  EosCoeffs<double> eos;
  eos.rho0 = c.rho0;
  eos.B = c.B;
  eos.gamma = c.gamma;
  eos.inv_rho0 = 1 / c.rho0;
  const double g = norm(c.gravity);
  auto hydrostatic = [&](double z) { return float(tait_density(eos, c.rho0 * g * (s.fluid_height - z))); };

  ParticleArrays bound, fluid;
  auto add = [](ParticleArrays& a, const Vec3d& x, float rho, ParticleType type, uint16_t mk) {
    a.id.push_back(0);
    a.pos.push_back(x);
    a.vel.push_back({});
    a.rho.push_back(rho);
    a.type.push_back(uint8_t(type));
    a.mk.push_back(mk);
  };
  for (int iz = iz0; iz < iz1; ++iz)
    for (int iy = iy0; iy < iy1; ++iy)
      for (int ix = ix0; ix < ix1; ++ix) {
        const Vec3d x{(ix + 0.5) * dp, d3 ? (iy + 0.5) * dp : 0.0, (iz + 0.5) * dp};
        const bool inside = x.x > 0 && x.x < s.length && (!d3 || (x.y > 0 && x.y < s.width)) && x.z > 0;
        if (!inside)
          add(bound, x, s.hydrostatic_boundary && x.z < s.fluid_height ? hydrostatic(x.z) : float(c.rho0),
              ParticleType::Fixed, 11);
        else if (x.x < s.fluid_length && (!d3 || x.y < s.fluid_width) && x.z < s.fluid_height)
          add(fluid, x, hydrostatic(x.z), ParticleType::Fluid, 1);
      }
  ParticleArrays& all = out.particles;
  all = bound;
  for (size_t i = 0; i < fluid.size(); ++i) add(all, fluid.pos[i], fluid.rho[i], ParticleType::Fluid, 1);
  for (size_t i = 0; i < all.size(); ++i) all.id[i] = uint32_t(i);

  cd.name = "tank";
  cd.particle_count = all.size();
  MkBlock b;
  b.mk = 11;
  b.type = ParticleType::Fixed;
  b.local = 0;
  b.begin = 0;
  b.count = bound.size();
  MkBlock f;
  f.mk = 1;
  f.type = ParticleType::Fluid;
  f.local = 0;
  f.begin = bound.size();
  f.count = fluid.size();
  if (b.count) cd.mk_blocks.push_back(b);
  cd.mk_blocks.push_back(f);
  const double top = s.domain_top > 0 ? s.domain_top : 1.5 * s.height;
  p.domain_min = {s.periodic_x ? 0.0 : -lay - dp, d3 ? (s.periodic_y ? 0.0 : -lay - dp) : 0.0, -lay - dp};
  p.domain_max = {s.periodic_x ? s.length : s.length + lay + dp, d3 ? (s.periodic_y ? s.width : s.width + lay + dp) : 0.0,
                  top};
  cd.point_min = p.domain_min;
  cd.point_max = p.domain_max;
  return out;
}

std::string write_tank_case(const TankCase& c, const std::string& dir, const std::string& name) {
  fs::create_directories(dir);
  CaseDescription cd = c.cd;
  cd.name = name;
  cd.particles_file = name + ".bin";
  cd.particle_count = c.particles.size();
  write_case_xml((fs::path(dir) / (name + ".xml")).string(), cd);
  ParticleFile pf;
  pf.particles = c.particles;
  write_particle_file((fs::path(dir) / (name + ".bin")).string(), pf);
  return (fs::path(dir) / name).string();
}

}  // namespace sph::bench

#include "tank_builder.h"

#include <cmath>
#include <filesystem>
#include <unistd.h>

#include "common/eos.h"

namespace sph::test {

namespace fs = std::filesystem;

BuiltCase build_tank(const TankSpec& s, const std::function<void(CaseDescription&)>& tweak) {
  BuiltCase out;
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

  ParticleArrays bound, fluid;
  for (int iz = iz0; iz < iz1; ++iz)
    for (int iy = iy0; iy < iy1; ++iy)
      for (int ix = ix0; ix < ix1; ++ix) {
        const Vec3d x{(ix + 0.5) * dp, d3 ? (iy + 0.5) * dp : 0.0, (iz + 0.5) * dp};
        const bool in_x = x.x > 0 && x.x < s.length;
        const bool in_y = !d3 || (x.y > 0 && x.y < s.width);
        const bool in_z = x.z > 0;
        if (in_x && in_y && in_z) {
          const bool is_fluid = x.x < s.fluid_length && (!d3 || x.y < s.fluid_width) && x.z < s.fluid_height;
          if (!is_fluid) continue;
          fluid.id.push_back(0);
          fluid.pos.push_back(x);
          fluid.vel.push_back({});
          fluid.rho.push_back(float(tait_density(eos, c.rho0 * g * (s.fluid_height - x.z))));
          fluid.type.push_back(uint8_t(ParticleType::Fluid));
          fluid.mk.push_back(1);
        } else {
          bound.id.push_back(0);
          bound.pos.push_back(x);
          bound.vel.push_back({});
          const bool submerged = s.hydrostatic_boundary && x.z < s.fluid_height;
          bound.rho.push_back(float(submerged ? tait_density(eos, c.rho0 * g * (s.fluid_height - x.z)) : c.rho0));
          bound.type.push_back(uint8_t(ParticleType::Fixed));
          bound.mk.push_back(11);
        }
      }
  ParticleArrays& all = out.particles;
  all = bound;
  for (size_t i = 0; i < fluid.size(); ++i) {
    all.id.push_back(0);
    all.pos.push_back(fluid.pos[i]);
    all.vel.push_back(fluid.vel[i]);
    all.rho.push_back(fluid.rho[i]);
    all.type.push_back(fluid.type[i]);
    all.mk.push_back(fluid.mk[i]);
  }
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
  if (tweak) tweak(cd);
  return out;
}

std::string write_case(const BuiltCase& c, const std::string& dir, const std::string& name) {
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

std::string scratch_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("sph_solver_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

BackendSetup unit_test_setup(const CaseDescription& cd, BoundModel bound, StepAlgorithm algorithm, int threads) {
  BackendSetup st;
  st.physics = make_physics_params(cd, bound);
  st.algorithm = algorithm;
  st.exclusion.domain_min = cd.parameters.domain_min;
  st.exclusion.domain_max = cd.parameters.domain_max;
  st.exclusion.check_x = st.exclusion.check_y = false;
  st.exclusion.rho_min = 0;
  st.exclusion.rho_max = 1e6;
  st.threads = threads;
  return st;
}

RunOptions quiet_cpu_run(const BuiltCase& c, const std::string& dir, const std::string& name) {
  const std::string d = scratch_dir(dir);
  RunOptions o;
  o.case_path = write_case(c, d + "/case", name);
  o.out_dir = d + "/out";
  o.device = "cpu";
  o.quiet = true;
  o.threads = 1;
  return o;
}

}  // namespace sph::test

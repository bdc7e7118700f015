// make_tank_case: writes a still-water tank case (CASE.xml + CASE.bin, as gencase would; the
// tank of bench/tank_case.h), for timing `solve` on a machine without gencase's CGAL/VTK.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "common/error.h"
#include "tank_case.h"

int main(int argc, char** argv) {
  sph::bench::TankCaseSpec s;
  s.dim = 3;
  s.dp = 0.01;
  s.length = 1;
  s.width = 0.5;
  double depth = 0.5;
  std::string out;
  CLI::App app{"make_tank_case: a still-water tank (DBC, Symplectic, Wendland, Fourtakas DDT) as OUTDIR/CASE"};
  app.add_option("out", out, "output path OUTDIR/CASE (OUTDIR is created)")->required();
  app.add_option("--dim", s.dim, "2 or 3")->check(CLI::IsMember({2, 3}));
  app.add_option("--dp", s.dp, "particle spacing (m)")->check(CLI::PositiveNumber);
  app.add_option("--length", s.length, "inner tank length along x (m)")->check(CLI::PositiveNumber);
  app.add_option("--width", s.width, "inner tank width along y (m, 3D)")->check(CLI::PositiveNumber);
  app.add_option("--depth", depth, "water depth (m)")->check(CLI::PositiveNumber);
  bool mdbc = false;
  app.add_flag("--mdbc", mdbc, "the new mDBC (SlipMode 2) with the walls' normals to the inner tank, instead of DBC");
  CLI11_PARSE(app, argc, argv);
  try {
    s.fluid_length = s.length;
    s.fluid_width = s.width;
    s.fluid_height = depth;
    s.height = 1.2 * depth;
    sph::bench::TankCase c = sph::bench::build_tank_case(s);
    if (mdbc) sph::bench::use_new_mdbc(c, s);
    const auto slash = out.find_last_of('/');
    const std::string dir = slash == std::string::npos ? "." : out.substr(0, slash);
    const std::string name = slash == std::string::npos ? out : out.substr(slash + 1);
    sph::bench::write_tank_case(c, dir, name);
    std::printf("make_tank_case: %s: %zu particles (%dD, dp = %g m)\n", out.c_str(), c.particles.size(), s.dim, s.dp);
  } catch (const sph::Error& e) {
    std::fprintf(stderr, "make_tank_case: error: %s\n", e.what());
    return 1;
  }
  return 0;
}

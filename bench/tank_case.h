#pragma once
// The box tank the benchmark tools build without gencase (make_tank_case, make_dambreak_case;
// a GPU machine may lack gencase's CGAL and VTK): DBC wall layers on the particle lattice and a
// rectangular fluid block from the inner corner at hydrostatic density. Lattice points are at
// (i + 1/2) dp, so the fluid/wall interface lies dp/2 in front of the first boundary layer, as
// gencase puts it. Settings: Symplectic, Wendland, artificial viscosity 0.01, Fourtakas density
// diffusion 0.1.
#include <string>

#include "common/case_description.h"
#include "common/particle_file.h"

namespace sph::bench {

struct TankCaseSpec {
  int dim = 3;
  double dp = 0.01;
  double length = 1, width = 0, height = 1;                    // inner tank (x, y in 3D, wall height z)
  double fluid_length = 1, fluid_width = 0, fluid_height = 1;  // fluid block from the inner corner
  int layers = 3;                                              // wall layers (floor and sides)
  bool periodic_x = false;  // no x walls; the period is `length`
  bool periodic_y = false;  // 3D: no y walls; the period is `width`
  bool floor = true;
  double coefh = 1.2, coefsound = 20, cfl = 0.2;
  double speedsound = -1;  // > 0: c0 given (needed without gravity)
  double hdp = 0;          // > 0: h = hdp * dp instead of coefh * sqrt(dim) * dp
  double domain_top = 0;   // default: 1.5 * height
  Vec3d gravity{0, 0, -9.81};
  // Boundary particles below the free surface start at the density of the water column above
  // them, as a settled DBC wall has (false: at rho0): starting them at rho0 drops the fluid onto
  // the wall and rings the column's acoustic mode.
  bool hydrostatic_boundary = true;
};

struct TankCase {
  CaseDescription cd;
  ParticleArrays particles;  // boundary block (mk 11) first, then the fluid (mk 1)
};

TankCase build_tank_case(const TankCaseSpec& spec);

// The new mDBC (SlipMode 2) on the tank of `spec`: each wall particle within 2h of the inner box
// (the fluid's side of the walls, floor and sides) gets the normal to it, n_b = x_in - x_b, the
// vector to the nearest point of the box, as gencase's normals point from a boundary particle
// to the boundary.
void use_new_mdbc(TankCase& c, const TankCaseSpec& spec);

// Writes DIR/NAME.xml and DIR/NAME.bin (DIR is created); returns DIR/NAME, the `solve` argument.
std::string write_tank_case(const TankCase& c, const std::string& dir, const std::string& name);

}  // namespace sph::bench

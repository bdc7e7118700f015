#pragma once
// Builds simple test cases in memory (gencase is a separate stage): a box tank with DBC wall
// layers on the particle lattice and a rectangular fluid block at hydrostatic density.
// Lattice points are at (i + 1/2) dp, so the fluid/wall interface lies dp/2 in front of the
// first boundary layer, as gencase does.
#include <functional>
#include <string>

#include "common/case_description.h"
#include "common/particle_file.h"
#include "solver/backend.h"
#include "solver/run/run_options.h"

namespace sph::test {

struct TankSpec {
  int dim = 2;
  double dp = 0.02;
  double length = 1, width = 0, height = 1;          // inner tank (x, y in 3D, z wall height)
  double fluid_length = 1, fluid_width = 0, fluid_height = 1;  // fluid block from the inner corner
  int layers = 3;
  bool periodic_x = false;   // no x walls; the period is `length`
  bool periodic_y = false;   // 3D: no y walls; the period is `width`
  bool floor = true;
  double coefh = 1.2, coefsound = 20, cfl = 0.2;
  double speedsound = -1;    // > 0: c0 given (needed without gravity)
  double hdp = 0;            // > 0: h = hdp * dp instead of coefh * sqrt(dim) * dp
  double domain_top = 0;     // default: 1.5 * height
  Vec3d gravity{0, 0, -9.81};
  // Boundary particles below the free surface start at the density of the water column above
  // them (as a settled DBC wall has), instead of rho0: starting at rho0 drops the fluid onto
  // the wall and rings the column's acoustic mode for seconds.
  bool hydrostatic_boundary = true;
};

struct BuiltCase {
  CaseDescription cd;
  ParticleArrays particles;
};

// `tweak` may change parameters after the defaults (Symplectic, Wendland, artificial
// viscosity 0.01, Fourtakas DDT 0.1) are set.
BuiltCase build_tank(const TankSpec& spec, const std::function<void(CaseDescription&)>& tweak = {});

// A backend setup for unit tests that drive a backend directly: the case's physics, no
// exclusion by position on x and y nor by density (only z's domain limits apply).
BackendSetup unit_test_setup(const CaseDescription& cd, BoundModel bound, StepAlgorithm algorithm, int threads);

// Writes DIR/NAME.xml and DIR/NAME.bin; returns DIR/NAME (the `solve` case argument).
std::string write_case(const BuiltCase& c, const std::string& dir, const std::string& name);

// A fresh empty directory under the test's temporary folder.
std::string scratch_dir(const std::string& name);

// The options of an in-process `solve` of `c` as the tests run it: the case written to
// scratch_dir(dir)/case/NAME, output to scratch_dir(dir)/out, CPU, one thread (ctest runs tests
// side by side), quiet.
RunOptions quiet_cpu_run(const BuiltCase& c, const std::string& dir, const std::string& name);

}  // namespace sph::test

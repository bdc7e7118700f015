#pragma once
// From a drawn case to the resolved case and its particles: file order (fixed, moving, fluid;
// by mk), constants, densities, normals, simulation domain.
#include "common/particle_file.h"
#include "gencase/normals.h"

namespace sph::gen {

struct Generated {
  CaseDescription cd;
  ParticleFile file;
  NormalsStats normals;
  bool with_normals = false;
};

// `name` is CASE (particles_file = CASE.bin). Throws sph::Error.
Generated generate(GenCase& gc, const std::string& name);

}  // namespace sph::gen

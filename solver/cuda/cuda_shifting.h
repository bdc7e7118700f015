#pragma once
// The CUDA backend's particle-shifting pass (solver/physics/shifting.h), as the CPU's
// cpu/cpu_shifting.cpp: launched by the Symplectic corrector only when Shifting != 0.
#include <cuda_runtime.h>

#include "solver/cuda/device_particles.h"

namespace sph {

struct ShiftingArgs {
  PhysicsParams p;
  CellGrid grid;
  DeviceParticles d;
  const uint32_t* cell_start = nullptr;  // of the last sort (the corrector's neighbour list)
  float drift = 0;                       // as InteractionArgs::drift
};

// For every active fluid particle: the shifting sums at its current (n+1/2) position and its
// shift added to x^n (pos_pre), with ShiftCorrection = 1 its density change added to rho^n
// (velrho_pre.w). Reads pos, velrho, boundmode; writes pos_pre and velrho_pre.w.
void launch_shifting(const ShiftingArgs& a, double dt, cudaStream_t s);

}  // namespace sph

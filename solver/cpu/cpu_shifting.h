#pragma once
// The CPU backend's particle-shifting pass (solver/physics/shifting.h).

namespace sph {

class CpuBackend;

// At the start of the Symplectic corrector: for every active fluid particle, the shifting sums
// over its neighbours at the current (n+1/2) positions, and its shift added to x^n
// (positions_pre()), which the corrector then advances, and with ShiftCorrection = 1 its density
// change added to rho^n (densities_pre()). Reads the positions, velocities and densities.
void cpu_shifting_pass(CpuBackend& b, double dt);

}  // namespace sph

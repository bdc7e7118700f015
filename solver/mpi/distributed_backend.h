#pragma once
// A Backend on several MPI ranks (docs/DESIGN.md section 7.8): this rank's CPU backend holds
// its slab's particles and halo copies; the exchanges (migration, halo, halo refresh) and the
// reductions happen inside the Backend calls the integrators already make, so the time loop and
// the integrators are those of one rank. Only built with MPI (SPH_HAVE_MPI).
#include <memory>
#include <vector>

#include "solver/backend.h"

namespace sph::mpi {

// `fixed_cuts` (solve --slab-cuts): the ranks - 1 slab bounds along the slab axis, never
// rebalanced; empty: particle-count quantiles, rebalanced as the particles move.
std::unique_ptr<Backend> make_distributed_backend(std::vector<double> fixed_cuts);

}  // namespace sph::mpi

#pragma once
// A Backend on several MPI ranks (docs/DESIGN.md section 7.8): this rank's CPU or GPU backend
// (solver/halo_backend.h) holds its slab's particles and halo copies; the exchanges (migration, halo, halo refresh) and the
// reductions happen inside the Backend calls the integrators already make, so the time loop and
// the integrators are those of one rank. Only built with MPI (SPH_HAVE_MPI).
#include <memory>
#include <vector>

#include "solver/backend.h"

namespace sph::mpi {

// `fixed_cuts` (solve --slab-cuts): the ranks - 1 slab bounds along the slab axis, never
// rebalanced; empty: particle-count quantiles, rebalanced as the particles move. `kind`: the
// backend of every rank; on the GPU each rank takes its node-local rank's device (modulo the
// node's devices) and, with `announce`, prints which, with whether MPI is CUDA-aware.
// `full_exchange` (solve --mpi-full-exchange): every step's exchange downloads and uploads every
// owned particle, also where the backend could exchange in place (HaloBackend::exchanges_in_place).
// `overlap` (solve --mpi-no-overlap: false): a halo refresh that precedes an interaction stays in
// flight while the backend computes the particles no halo copy can reach (HaloBackend::interact_interior).
// `keep_halo` (solve --mpi-exchange-every-step: false): with the in-place exchange and the Symplectic
// scheme, the halo lists are kept over steps (margin h instead of h/2) while no particle can have
// drifted half the margin since the last exchange; a step that keeps them refreshes the halo instead.
std::unique_ptr<Backend> make_distributed_backend(std::vector<double> fixed_cuts, DeviceKind kind, bool announce,
                                                  bool full_exchange, bool overlap, bool keep_halo);

}  // namespace sph::mpi

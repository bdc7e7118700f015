#pragma once
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "common/vec.h"
#include "solver/run/output_schedule.h"

namespace sph {

class Backend;

// What `solve` was asked to do (solver/main.cpp fills it from the command line).
struct RunOptions {
  std::string case_path;      // CASEDIR/CASE (without .xml); with --restart optional, checked against the snapshot
  std::string out_dir;
  std::string device = "auto";  // auto | cpu | gpu
  std::optional<double> tmax, tout;
  std::optional<OutputWindow> tout_window;  // snapshots every dt within [t0, t1] too
  std::string restart;        // OUTDIR/Part_NNNN[.bin]; empty: fresh run
  std::string boundary;       // "", dbc, mdbc, mdbc-noslip, mdbc-freeslip
  int threads = 0;
  uint64_t max_steps = 0;     // > 0: stop after this many steps (benchmarks), even before TimeMax
  bool quiet = false;
  bool rank_lines = false;  // set by run_simulation: every rank prints its device line (MPI, GPU)
  // Pressure probes (OUTDIR/probes.csv): interpolated every probe_every steps, at the start of
  // the step; a point is dry where its kernel sum is below probe_dry.
  std::vector<Vec3d> probes;
  int64_t probe_every = 1;  // signed, so that a negative value reaches the range check
  double probe_dry = 0.5;
  // The numerical health check (solver/run/health_monitor.h) runs after every health_every-th step.
  int64_t health_every = 0;  // 0: every step on the CPU, every 10th on the GPU (simulation.cpp)
  // GPU neighbour lists (solver/backend.h, BackendSetup): auto, on or off, and the skin as a
  // fraction of 2h.
  std::string neighbour_list = "auto";
  std::optional<double> list_skin;  // none: kDefaultListSkin
  // Several MPI ranks (docs/DESIGN.md section 7.8): fixed slab bounds along the slab axis
  // (ranks - 1 of them); empty: particle-count quantiles, rebalanced.
  std::vector<double> slab_cuts;
  bool mpi_full_exchange = false;  // every step's exchange moves every owned particle (not in place)
  bool mpi_no_overlap = false;     // every halo refresh finishes before the pass that follows it
  bool mpi_exchange_every_step = false;  // no halo lists kept over steps: an exchange at every step
  // Tests only: called after each step (its number) and before its health check, e.g. to put a
  // bad value into the backend's state.
  std::function<void(uint64_t step, Backend& backend)> after_step;
};

}  // namespace sph

// solve: the command line only; the time loop is solver/run/simulation.cpp.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <thread>
#include <exception>
#include <sstream>
#include <string>

#include "common/cli_validators.h"
#include "common/cli_values.h"
#include "common/error.h"
#include "common/xml_util.h"
#include "solver/mpi/communicator.h"
#include "solver/run/health_report.h"
#include "solver/run/simulation.h"

namespace {

void print_error_lines(const char* what) {
  std::istringstream lines(what);
  for (std::string line; std::getline(lines, line);) std::fprintf(stderr, "solve: error: %s\n", line.c_str());
}

// An error on several MPI ranks: rank 0 reports it and ends the run; another rank waits a moment
// first, so that an error every rank meets (bad input) is printed once, by rank 0, while one
// only it meets is still printed (rank 0 then waits in a collective call) before it ends all.
int end_with(int code, const char* what, bool internal) {
  const int rank = sph::mpi::world_rank(), ranks = sph::mpi::world_size();
  if (ranks > 1 && rank > 0) std::this_thread::sleep_for(std::chrono::seconds(2));
  if (internal) std::fprintf(stderr, "solve: internal error: %s\n", what);
  else print_error_lines(what);
  if (ranks > 1) {
    std::fflush(stderr);
    sph::mpi::abort_all(code);
  }
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  const sph::mpi::Session mpi_session(argc, argv);  // MPI_Init under mpirun only
  sph::RunOptions opt;
  std::vector<std::string> positional;
  CLI::App app{
      "solve: weakly compressible SPH time loop (walls: DBC, mDBC or the new mDBC, as the case's Boundary and\n"
      "SlipMode ask, or --boundary; Symplectic or Verlet; CPU or CUDA backend).\n"
      "  solve CASEDIR/CASE OUTDIR [options]       run the case CASEDIR/CASE.xml made by gencase\n"
      "  solve --restart OUTDIR/Part_NNNN [CASEDIR/CASE] OUTDIR2   continue a run from a snapshot\n"
      "  mpirun -np N solve CASEDIR/CASE OUTDIR [options]   one case on N MPI ranks (CPU or GPU backend, rank r\n"
      "                                            on GPU r mod the node's GPUs; slabs, halo exchange; one set of\n"
      "                                            output files; see solver/README.md)\n"
      "Writes OUTDIR/case.xml, Part_NNNN.bin every TimeOut (and every DT of --tout-window), runlog.csv,\n"
      "excluded.csv, and with --probe probes.csv (pressure at points at the start of every --probe-every-th step).\n"
      "The case's values are checked first, as gencase checks them (docs/FORMATS.md): each refused value exits 1\n"
      "with a line naming the file (or the option that overrides it), the key, the value and what is allowed.\n"
      "SIGINT (Ctrl-C) or SIGTERM: the step in progress ends, a final snapshot is written and solve exits 130 or\n"
      "143 with the restart command; a kill at any moment leaves OUTDIR restartable from its last Part file.\n"
      "Exit codes: 0 done; 1 refused input or the run stopped on an error; 2 bad command line; 3 internal error;\n"
      "4 stopped by the numerical health check (--health-every); 130 / 143 stopped by SIGINT / SIGTERM (final\n"
      "snapshot written)."};
  app.add_option("paths", positional, "CASEDIR/CASE (the case XML without .xml) and OUTDIR; with --restart, "
                                      "OUTDIR, and CASEDIR/CASE may be given to check that the snapshot is of that case")
      ->expected(1, 2);
  app.add_option("--device", opt.device, "backend: cpu or gpu (default: gpu when a CUDA device is present)")
      ->check(CLI::IsMember({"cpu", "gpu", "auto"}));
  app.add_option("--tmax", opt.tmax, "simulated time to reach (s), overrides TimeMax");
  app.add_option("--tout", opt.tout, "interval between snapshots (s), overrides TimeOut");
  std::vector<double> window;
  app.add_option("--tout-window", window,
                 "T0,T1,DT: also a snapshot every DT s from T0 to T1 (e.g. a finely sampled impact); not kept "
                 "in OUTDIR/case.xml, so give it again on a restart")
      ->delimiter(',')
      ->expected(3);
  app.add_option("--restart", opt.restart,
                 "continue from this snapshot (OUTDIR/Part_NNNN, with or without .bin); reads OUTDIR/case.xml");
  app.add_option("--boundary", opt.boundary, "override the case's wall model: dbc, mdbc (SlipMode 1), "
                                             "mdbc-noslip, mdbc-freeslip")
      ->check(CLI::IsMember({"dbc", "mdbc", "mdbc-noslip", "mdbc-freeslip"}));
  app.add_option("--threads", opt.threads, "CPU backend: OpenMP threads (default: all)")->check(sph::finite_number_above_zero("a thread count (0: all)", true));
  app.add_option("--steps", opt.max_steps, "stop after this many time steps even before TimeMax (benchmarks; "
                                         "default 0: no limit)");
  std::vector<std::string> probes;
  app.add_option("--probe", probes,
                 "X,Y,Z: a pressure probe (m); repeat for more. Its gauge pressure (Pa), SPH-interpolated over the "
                 "fluid as gauges does, goes to OUTDIR/probes.csv (header time,P0,P1,...: P0 is the first --probe, "
                 "P1 the second, and so on, as the file's '# Pk at x=... y=... z=... m' lines say; an empty cell when "
                 "dry) at the start of every --probe-every-th time step; on a restart give the same probes")
      ->allow_extra_args(false);
  std::string probe_every = "1", probe_dry = "0.5";
  app.add_option("--probe-every", probe_every, "sample the probes every N time steps (default 1: every step)");
  app.add_option("--probe-dry", probe_dry,
                 "kernel sum sum_j V_j W below which a probe is dry (default 0.5, as gauges --dry-threshold)");
  std::string health_every = "auto";
  app.add_option("--health-every", health_every,
                 "check the state's numerical health after every N-th step (default auto: every step on the CPU, every "
                 "10th on the GPU, where a check costs a device sync) and before every snapshot: a "
                 "non-finite value, density "
                 "out of RhopOut for a growing share of the fluid, or kinetic energy beyond a closed run's budget "
                 "stops the run (exit 4) with the offending particles and OUTDIR/health_step_NNNNNNNN.vtk");
  app.add_option("--neighbour-list", opt.neighbour_list,
                 "GPU: per-particle neighbour lists of radius 2h + skin, kept over several steps and rebuilt when "
                 "the particles' displacement since the last build may exceed half the skin: auto (default: where "
                 "they apply and fit in GPU memory; not with periodic increments nor on several MPI ranks), on (refused "
                 "where not), off (walk the cells every step); the CPU backend ignores it")
      ->check(CLI::IsMember({"auto", "on", "off"}));
  std::string list_skin;
  app.add_option("--list-skin", list_skin,
                 "the neighbour lists' skin as a fraction of 2h (default 0.15; at most 0.5 in 3D, 1 in 2D: one "
                 "cell): a wider skin rebuilds less often and holds more entries per particle");
  app.add_option("--slab-cuts", opt.slab_cuts,
                 "X1,X2,...: under mpirun -np N, the N - 1 slab bounds (m) along the slab axis (the longest "
                 "non-periodic axis of the fluid's bounding box), fixed for the run (default: balanced by "
                 "particle count and rebalanced as the fluid moves)")
      ->delimiter(',');
  app.add_flag("--mpi-full-exchange", opt.mpi_full_exchange,
               "under mpirun: every step's exchange downloads and uploads all of a rank's particles instead of "
               "moving only the migrants and the halo in place (the default on the CPU and the GPU; for "
               "comparisons)");
  app.add_flag("--mpi-no-overlap", opt.mpi_no_overlap,
               "under mpirun: every halo refresh finishes before the pass that follows it, instead of staying in "
               "flight while the interaction computes the particles no halo copy can reach (the default where the "
               "pass allows it; for comparisons)");
  app.add_flag("--mpi-exchange-every-step", opt.mpi_exchange_every_step,
               "under mpirun: the migration and the halo exchange at every step, instead of keeping the halo lists "
               "(with a margin of h) while no particle can have moved h/2 since the last exchange and refreshing "
               "the halo in the steps between (the default with the in-place exchange and the Symplectic scheme; "
               "for comparisons)");
  app.add_flag("--quiet", opt.quiet, "no progress line or summary");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    for (const std::string& p : probes) opt.probes.push_back(sph::parse_point(p, "--probe"));
    // Their ranges are checked by run_simulation, for every caller.
    opt.probe_every = sph::parse_int(probe_every, "--probe-every (a whole number of steps >= 1)");
    opt.probe_dry = sph::parse_double(probe_dry, "--probe-dry (a kernel sum >= 0)");
    if (!list_skin.empty()) opt.list_skin = sph::parse_double(list_skin, "--list-skin (a fraction of 2h in (0, 1])");
    if (health_every != "auto") {
      opt.health_every = sph::parse_int(health_every, "--health-every (a whole number of steps >= 1, or auto)");
      if (opt.health_every < 1) sph::fail("--health-every: expected a whole number of steps >= 1 or auto, got ", health_every);
    }
  } catch (const sph::Error& e) {
    std::fprintf(stderr, "solve: error: %s\n", e.what());
    return 2;
  }
  if (!window.empty()) opt.tout_window = sph::OutputWindow{window[0], window[1], window[2]};
  if (opt.restart.empty()) {
    if (positional.size() != 2) {
      std::fprintf(stderr, "solve: expected CASEDIR/CASE OUTDIR (see --help)\n");
      return 2;
    }
    opt.case_path = positional[0];
    opt.out_dir = positional[1];
  } else {
    opt.out_dir = positional.back();
    if (positional.size() == 2) opt.case_path = positional[0];  // checked against the snapshot
  }
  try {
    const sph::RunSummary s = sph::run_simulation(opt);
    if (s.signal) return 128 + s.signal;  // 130 SIGINT, 143 SIGTERM: stopped early, final snapshot written
  } catch (const sph::HealthError& e) {
    return end_with(4, e.what(), false);
  } catch (const sph::Error& e) {
    // One line per failure (the case validation reports every value it refuses).
    return end_with(1, e.what(), false);
  } catch (const std::exception& e) {
    return end_with(3, e.what(), true);
  }
  return 0;
}

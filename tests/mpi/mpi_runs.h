#pragma once
// The runs behind the MPI tests (test_mpi_runs.cpp on the CPU, test_mpi_gpu_runs.cpp on the GPU):
// `mpirun -np N solve` for 200 steps of short 2D and 3D box-tank cases equals the one-rank run
// within float rounding, with the particle ids and count conserved across the migrations.
//
// The bound. Every rank walks the same cells of the whole case's grid in the same order as one
// rank; only the order of the particles inside a cell differs (migrated particles and halo copies
// are appended before the stable cell sort). Each pair sum of a particle is then a reordered
// float sum: it differs by a few ulps (2^-24 relative) of the sum of its terms' magnitudes, and
// the dynamics carries that over the 200 steps. The reference for "float rounding" is therefore
// measured, not guessed: the same case on one rank with its particle file reversed (the same
// particles, another order inside every cell, no MPI) differs from the plain one-rank run by
// d_order. A rank count passes when max |x_N - x_1| over the particles matched by id is at most
// kOrderFactor d_order + kFloor (and so for |v| and rho): reordered sums spread like a random
// walk over the particles, so another reordering lands within a small multiple of the first (measured ratios 0.3-3, see
// solver/README.md); a missed neighbour or a stale halo is an O(dp) error per step, orders of
// magnitude above. kFloor (1e-9 dp) only covers a case where both differences vanish.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "common/particle_file.h"
#include "tank_case.h"

namespace sph::mpi_test {

constexpr double kOrderFactor = 10;
constexpr double kFloorDp = 1e-9;
constexpr int kSteps = 200;

// The backend options of every run of a test: the CPU tests' one thread, or the GPU with the cell
// walk on one rank too (several ranks refuse the neighbour lists), so that both sides differ only
// by the decomposition.
inline const std::string kCpuRun = "--device cpu --threads 1";
inline const std::string kGpuRun = "--device gpu --neighbour-list off";

struct Difference {
  double dx = 0, dv = 0, drho = 0;  // max over the particles matched by id
  bool same_ids = false;
};

// `solve`: beside the test executable where it lies there (a build packed for another machine,
// scripts/gpu/pack_build), else the build's. The launcher: $SPH_MPIEXEC where set (an MPI runtime
// brought along to a machine without one), else the one CMake found.
const std::string& solve_exe();
const std::string& mpiexec();

Difference compare(const ParticleArrays& a, const ParticleArrays& b);
// d (position, velocity, density) within kOrderFactor times the reordering's difference `order`
// (+ the floors), as gtest expectations labelled `what`.
void expect_within_order(const Difference& d, const Difference& order, double dp, const std::string& what);
// A fresh work directory under the build's tests/mpi/work.
std::string work(const std::string& name);
// The last snapshot of OUTDIR: its path (a test failure and "" where there is none) and its content.
std::string last_part_path(const std::string& out);
ParticleFile last_part(const std::string& out);
// The last line of OUT.log (a run without --quiet) that holds `prefix`, from the prefix on; a test
// failure and "" where none does.
std::string summary_line(const std::string& out, const std::string& prefix);
// solve on `ranks` ranks (1: without mpirun), `steps` steps, with `device` (kCpuRun, kGpuRun) and
// `extra`, --quiet unless `quiet` is false (the summary lines); returns its exit status. Its output
// goes to OUT.log.
int solve(const std::string& case_path, const std::string& out, int ranks, const std::string& extra = "",
          const std::string& device = kCpuRun, int steps = kSteps, bool quiet = true);

// What a test case changes in the box tank of bench/tank_case.h.
struct CaseOptions {
  bool mdbc = false;     // new mDBC (SlipMode 2), normals to the inner box's interface; else DBC
  bool verlet = false;   // StepAlgorithm 1
  int shifting = 0;      // Shifting
  double rhop_out_min = 0;  // > 0: RhopOutMin (kg/m^3)
  double periodic_x_inc_z = 0;  // XPeriodicIncZ (m), with TankCaseSpec::periodic_x
};

// A box tank: still water (fluid_length = length) or a dam break. `reversed`: the particle file
// in reverse order. Returns the case's path (without .xml).
std::string make_case(const std::string& dir, bench::TankCaseSpec s, const CaseOptions& o, bool reversed);
bench::TankCaseSpec tank2d(double fluid_length);
// The 3D dam break with two boundary layers.
bench::TankCaseSpec tank3d();

// One rank, the reversed file on one rank, then each rank count (with extras[k], or extra_for):
// the differences, the bound, the ids, as gtest expectations. Returns the initial and the 1-rank
// final states.
std::pair<ParticleFile, ParticleFile> expect_ranks_match(const std::string& name, const bench::TankCaseSpec& s,
                                                         const CaseOptions& o, const std::vector<int>& rank_counts,
                                                         const std::string& extra_for = "",
                                                         const std::vector<std::string>& extras = {},
                                                         const std::string& device = kCpuRun);

// What solve's summary line "solve: exchanges: N incremental, M full (R rebalancing); K particles
// migrated" of OUT.log says (a run without --quiet).
struct Exchanges {
  unsigned long long incremental = 0, full = 0, rebalancing = 0, migrated = 0, kept = 0;
  bool found = false;
};
Exchanges exchanges_of(const std::string& out);

// Case `s` (with `o`) on 1 rank, its reversed file on 1 rank, then on `ranks` ranks with `extra`
// both in place and with --mpi-full-exchange, all with `device`: both within the bound of one rank
// and of each other. Returns the exchanges of the in-place run and of the full one, and how many
// particles of the one-rank run ended on the other side of z = `cut` than they started.
struct ExchangeRuns {
  Exchanges in_place, full;
  size_t crossed = 0;
  Difference paths;  // in place against full
};
ExchangeRuns in_place_and_full(const std::string& name, const bench::TankCaseSpec& s, const CaseOptions& o, int ranks,
                               const std::string& extra, const std::string& device, double cut = 0);

// Fixed cuts never rebalance (DESIGN 7.8): every step exchanges in place, or every step in full
// with --mpi-full-exchange. The 2D dam break's slab axis is z (the column, 0.4 m x 0.5 m, is taller
// than long); the cut at z = 0.489 m, dp/20 below the column's top row, is crossed by that row as
// the column falls, so each of its particles migrates (at least once: a particle may cross back).
// Every migrant goes down to rank 0, which both paths append after the particles that stay there
// (the full path concatenates rank 0's own, then rank 1's): the same order, so the two runs must be
// bitwise equal, which also shows that the full path's fresh upload (accelerations, density rates
// and the previous state set anew) leaves no trace the in-place path lacks.
void expect_in_place_equals_full_at_cut(const std::string& name, const std::string& device);
// Balanced cuts on `ranks` ranks: the steps that rebalance exchange in full, all the others in place.
void expect_full_only_when_rebalancing(const std::string& name, const bench::TankCaseSpec& s, const CaseOptions& o,
                                       int ranks, const std::string& device);

// Empty where mpirun can start two processes on this machine, else why not (a container may forbid
// what Open MPI needs): the tests then skip with it instead of failing on the launcher.
const std::string& mpi_launch_failure();

// The CPU runs' fixture: skips with mpi_launch_failure() where mpirun cannot start.
class CpuRanksTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!mpi_launch_failure().empty()) GTEST_SKIP() << mpi_launch_failure();
  }
};

}  // namespace sph::mpi_test

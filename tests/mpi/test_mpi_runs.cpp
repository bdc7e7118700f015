// Several MPI ranks against one (issue 27, docs/DESIGN.md section 7.8): `mpirun -np N solve`
// for 200 steps of short 2D and 3D cases equals the one-rank run within float rounding, with the
// particle ids and count conserved across the migrations.
//
// The bound. Every rank walks the same cells of the whole case's grid in the same order as one
// rank; only the order of the particles inside a cell differs (migrated particles and halo copies
// are appended before the stable cell sort). Each pair sum of a particle is then a reordered
// float sum: it differs by a few ulps (2^-24 relative) of the sum of its terms' magnitudes, and
// the dynamics carries that over the 200 steps. The reference for "float rounding" is therefore
// measured, not guessed: the same case on one rank with its particle file reversed (the same
// particles, another order inside every cell, no MPI) differs from the plain one-rank run by
// d_order. A rank count passes when max |x_N - x_1| over the particles matched by id is at most
// kOrderFactor d_order + kFloor (and so for |v| and rho): reordered sums spread like a random walk over the particles, so
// another reordering lands within a small multiple of the first (measured ratios 0.3-3, see
// solver/README.md); a missed neighbour or a stale halo is an O(dp) error per step, orders of
// magnitude above. kFloor (1e-9 dp) only covers a case where both differences vanish.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <string>

#include "common/particle_file.h"
#include "solver/mpi/particle_record.h"
#include "tank_case.h"

namespace sph {
namespace {

namespace fs = std::filesystem;

constexpr double kOrderFactor = 10;
constexpr double kFloorDp = 1e-9;
constexpr int kSteps = 200;

struct Difference {
  double dx = 0, dv = 0, drho = 0;  // max over the particles matched by id
  bool same_ids = false;
};

Difference compare(const ParticleArrays& a, const ParticleArrays& b) {
  Difference d;
  std::map<uint32_t, size_t> at;
  for (size_t i = 0; i < b.size(); ++i) at[b.id[i]] = i;
  d.same_ids = a.size() == b.size() && at.size() == b.size();
  for (size_t i = 0; i < a.size(); ++i) {
    const auto it = at.find(a.id[i]);
    if (it == at.end()) {
      d.same_ids = false;
      continue;
    }
    const size_t j = it->second;
    d.dx = std::max(d.dx, norm(a.pos[i] - b.pos[j]));
    d.dv = std::max(d.dv, double(norm(a.vel[i] - b.vel[j])));
    d.drho = std::max(d.drho, double(std::fabs(a.rho[i] - b.rho[j])));
  }
  return d;
}

std::string work(const std::string& name) {
  const fs::path dir = fs::path(SPH_MPI_WORK) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

// The last snapshot of OUTDIR.
ParticleFile last_part(const std::string& out) {
  std::string last;
  for (const auto& e : fs::directory_iterator(out))
    if (e.path().filename().string().rfind("Part_", 0) == 0) last = std::max(last, e.path().string());
  if (last.empty()) ADD_FAILURE() << out << ": no snapshot";
  return last.empty() ? ParticleFile{} : read_particle_file(last);
}

// solve on `ranks` ranks (1: without mpirun), kSteps steps; returns its exit status.
int solve(const std::string& case_path, const std::string& out, int ranks, const std::string& extra = "") {
  std::string cmd = ranks == 1 ? std::string()
                               : std::string(SPH_MPIEXEC) + " --oversubscribe -np " + std::to_string(ranks) + " ";
  cmd += std::string(SPH_SOLVE_EXE) + " " + case_path + " " + out + " --device cpu --threads 1 --quiet --steps " +
         std::to_string(kSteps) + " " + extra + " > " + out + ".log 2>&1";
  return std::system(cmd.c_str());
}

// What a test case changes in the box tank of bench/tank_case.h.
struct CaseOptions {
  bool mdbc = false;     // new mDBC (SlipMode 2), normals to the inner box's interface; else DBC
  bool verlet = false;   // StepAlgorithm 1
  int shifting = 0;      // Shifting
  double rhop_out_min = 0;  // > 0: RhopOutMin (kg/m^3)
};

// A box tank: still water (fluid_length = length) or a dam break. `reversed`: the particle file
// in reverse order.
std::string make_case(const std::string& dir, bench::TankCaseSpec s, const CaseOptions& o, bool reversed) {
  const bool mdbc = o.mdbc;
  bench::TankCase c = bench::build_tank_case(s);
  if (o.verlet) c.cd.parameters.step_algorithm = StepAlgorithm::Verlet;
  c.cd.parameters.shifting = o.shifting;
  if (o.rhop_out_min > 0) c.cd.parameters.rhop_out_min = o.rhop_out_min;
  ParticleArrays& p = c.particles;
  if (mdbc) {
    const double support = 2 * c.cd.constants.h;
    p.normal.assign(p.size(), Vec3f{});
    for (size_t i = 0; i < p.size(); ++i) {
      if (p.type[i] == uint8_t(ParticleType::Fluid)) continue;
      const Vec3d& x = p.pos[i];
      const Vec3d in{std::clamp(x.x, 0.0, s.length), s.dim == 3 ? std::clamp(x.y, 0.0, s.width) : x.y,
                     std::max(x.z, 0.0)};
      const Vec3d n = in - x;
      if (norm(n) <= support) p.normal[i] = Vec3f(n);
    }
    c.cd.has_normals = true;
    c.cd.parameters.boundary = BoundaryMethod::MDBC;
    c.cd.parameters.slip_mode = SlipMode::NoSlip;
  }
  if (reversed) {
    const mpi::RecordLayout layout = mpi::layout_of(p);
    ParticleArrays r = mpi::empty_arrays(layout, p.size());
    for (size_t k = p.size(); k-- > 0;) mpi::append(r, mpi::pack(p, k), layout);
    p = std::move(r);
  }
  return bench::write_tank_case(c, dir, reversed ? "reversed" : "case");
}

bench::TankCaseSpec tank2d(double fluid_length) {
  bench::TankCaseSpec s;
  s.dim = 2;
  s.dp = 0.02;
  s.length = 1.0;
  s.height = 0.6;
  s.fluid_length = fluid_length;
  s.fluid_height = 0.5;
  return s;
}

// One rank, the reversed file on one rank, then each rank count: the differences, the bound,
// the ids. Returns the initial and the 1-rank final states.
std::pair<ParticleFile, ParticleFile> expect_ranks_match(const std::string& name, const bench::TankCaseSpec& s,
                                                        const CaseOptions& o,
                        const std::vector<int>& rank_counts, const std::string& extra_for = "",
                        const std::vector<std::string>& extras = {}) {
  const std::string dir = work(name);
  const std::string plain = make_case(dir, s, o, false), reversed = make_case(dir, s, o, true);
  EXPECT_EQ(solve(plain, dir + "/np1", 1), 0) << dir << "/np1.log";
  EXPECT_EQ(solve(reversed, dir + "/rev", 1), 0) << dir << "/rev.log";
  const ParticleFile one = last_part(dir + "/np1"), rev = last_part(dir + "/rev");
  const ParticleFile initial = read_particle_file(plain + ".bin");
  EXPECT_EQ(one.info.step, uint64_t(kSteps));
  const Difference order = compare(rev.particles, one.particles);
  EXPECT_TRUE(order.same_ids);
  const double bound = kOrderFactor * order.dx + kFloorDp * s.dp;
  std::printf("%s: reordered file on 1 rank: max |dx| = %.3g m (%.3g dp), |dv| = %.3g m/s, |drho| = %.3g kg/m^3, "
              "t - t_1 = %.3g s\n",
              name.c_str(), order.dx, order.dx / s.dp, order.dv, order.drho, rev.info.time - one.info.time);
  for (size_t k = 0; k < rank_counts.size(); ++k) {
    const int n = rank_counts[k];
    const std::string out = dir + "/np" + std::to_string(n) + (extras.empty() ? "" : "_" + std::to_string(k));
    EXPECT_EQ(solve(plain, out, n, extras.empty() ? extra_for : extras[k]), 0) << out << ".log";
    const ParticleFile many = last_part(out);
    EXPECT_EQ(many.info.step, uint64_t(kSteps));
    // dt is chosen from the reductions of every rank (Allreduce): it follows the same rounding.
    const double dt_order = std::fabs(rev.info.time - one.info.time);
    EXPECT_LE(std::fabs(many.info.time - one.info.time), kOrderFactor * dt_order + 1e-15 * one.info.time);
    const Difference d = compare(many.particles, one.particles);
    EXPECT_TRUE(d.same_ids) << n << " ranks: ids or count not conserved";
    // One rank's format: the same optional fields (normals, BoundMode, Verlet's state, pressure).
    const ParticleArrays &pm = many.particles, &p1 = one.particles;
    EXPECT_EQ(pm.normal.size(), p1.normal.size());
    EXPECT_EQ(pm.boundmode.size(), p1.boundmode.size());
    EXPECT_EQ(pm.vel_prev.size(), p1.vel_prev.size());
    EXPECT_EQ(pm.press.size(), p1.press.size());
    EXPECT_EQ(many.info.excluded, one.info.excluded);
    EXPECT_EQ(many.particles.size() + many.info.excluded, initial.particles.size());
    std::printf("%s: %d ranks: max |dx| = %.3g m (%.3g dp; %.2f of the reordering's), |dv| = %.3g m/s, |drho| = "
                "%.3g kg/m^3, t - t_1 = %.3g s\n",
                name.c_str(), n, d.dx, d.dx / s.dp, order.dx > 0 ? d.dx / order.dx : 0.0, d.dv, d.drho,
                many.info.time - one.info.time);
    EXPECT_LE(d.dx, bound) << n << " ranks";
    // The same rule for velocities and densities (boundary densities included: where a wall's
    // ghost-node sums miss fluid, they show it first).
    EXPECT_LE(d.dv, kOrderFactor * order.dv + kFloorDp * s.dp) << n << " ranks";
    EXPECT_LE(d.drho, kOrderFactor * order.drho + 1e-9 * 1000) << n << " ranks";
  }
  return {initial, one};
}

// Whether mpirun can start two processes on this machine at all (a container may forbid what Open MPI
// needs): where it cannot, the tests skip with its message instead of failing on the launcher.
const std::string& mpi_launch_failure() {
  static const std::string failure = [] {
    const std::string log = work("launch_probe") + "/probe.log";
    const std::string cmd = std::string(SPH_MPIEXEC) + " --oversubscribe -np 2 true > " + log + " 2>&1";
    if (std::system(cmd.c_str()) == 0) return std::string();
    std::ifstream in(log);
    return "mpirun cannot start 2 processes here: " + std::string(std::istreambuf_iterator<char>(in), {});
  }();
  return failure;
}

class MpiRanks : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!mpi_launch_failure().empty()) GTEST_SKIP() << mpi_launch_failure();
  }
};

TEST_F(MpiRanks, StillWater2dDbc) { expect_ranks_match("still_water_2d_dbc", tank2d(1.0), {}, {2, 4}); }

// The third run fixes the rank boundary at x = 0.395 m, dp/4 beyond the column's front: the surge
// carries particles across it (counted below), so they migrate, and every id must still arrive.
TEST_F(MpiRanks, DamBreak2dDbc) {
  const double cut = 0.395;
  const auto [initial, one] = expect_ranks_match("dam_break_2d_dbc", tank2d(0.4), {}, {2, 4, 2}, "",
                                                 {"", "", "--slab-cuts 0.395"});
  std::map<uint32_t, double> x0;
  for (size_t i = 0; i < initial.particles.size(); ++i) x0[initial.particles.id[i]] = initial.particles.pos[i].x;
  size_t crossed = 0;
  for (size_t i = 0; i < one.particles.size(); ++i)
    crossed += (x0[one.particles.id[i]] < cut) != (one.particles.pos[i].x < cut);
  std::printf("dam_break_2d_dbc: %zu particles crossed x = %g m (migrated in the third run)\n", crossed, cut);
  EXPECT_GT(crossed, 0u);  // 5 at this resolution
}

TEST_F(MpiRanks, DamBreak2dNewMdbc) { expect_ranks_match("dam_break_2d_mdbc", tank2d(0.4), {.mdbc = true}, {2, 4}); }

// Rank boundaries right at the walls' interfaces (x = 0 and x = 1 m) of the dam break, its column
// against the x = 0 wall: the wall particles with their normals on one side, their ghost nodes
// (x_b + 2 n_b, across the interface) and the fluid the ghost sums need on the other, so that
// fluid reaches the wall's rank only through the halo's ghost-node width (without it, 2h + h/2
// only, the 2-rank run's densities differ from the 1-rank ones by 24 times the reordering's
// difference, its positions not yet after 200 steps). Still water would not show it: its density is linear in z, which the first-order
// ghost-node fit reproduces from any subset of its neighbours.
TEST_F(MpiRanks, RankBoundaryAtMdbcWall) {
  expect_ranks_match("wall_cut_2d_mdbc", tank2d(0.4), {.mdbc = true}, {2, 4}, "", {"--slab-cuts 0", "--slab-cuts 0,0.2,1"});
}

TEST_F(MpiRanks, DamBreak3dNewMdbc) {
  bench::TankCaseSpec s;
  s.dim = 3;
  s.dp = 0.025;
  s.length = 0.6;
  s.width = 0.15;
  s.height = 0.35;
  s.fluid_length = 0.2;
  s.fluid_width = 0.15;
  s.fluid_height = 0.3;
  s.layers = 2;
  expect_ranks_match("dam_break_3d_mdbc", s, {.mdbc = true}, {2, 4});
}

// 999.4 kg/m^3: the 1-rank run's lowest fluid density is 999.3 at step 66 and 998.6 at step 200
// (surface particles of the collapsing column; the initial lattice holds >= 1000.05).
constexpr double kExclusionRho = 999.4;

// RhopOutMin just under rho0: the collapsing column's surface particles fall below it during the
// run and are excluded on the rank that owns them, while halo copies of them sit on others; every
// rank must count the same exclusions (the snapshot's excluded count, excluded.csv's rows) and
// keep the same particles as one rank.
TEST_F(MpiRanks, ExclusionsCountedOverRanks) {
  const auto [initial, one] = expect_ranks_match("exclusions_2d", tank2d(0.4), {.rhop_out_min = kExclusionRho}, {2, 4});
  std::printf("exclusions_2d: %llu of %zu particles excluded on 1 rank\n", (unsigned long long)one.info.excluded,
              initial.particles.size());
  EXPECT_GT(one.info.excluded, 0u);
  EXPECT_EQ(one.info.excluded + one.particles.size(), initial.particles.size());
  for (const char* run : {"np2", "np4"}) {
    std::ifstream csv(std::string(SPH_MPI_WORK) + "/exclusions_2d/" + run + "/excluded.csv");
    size_t rows = 0;
    for (std::string line; std::getline(csv, line);) rows += !line.empty();
    EXPECT_EQ(rows, one.info.excluded + 1) << run << "/excluded.csv: the header and one row per exclusion";
  }
}

// Periodic along x, so the slabs cut along z (horizontal layers, halos above and below, the
// periodic wrap inside each rank), with the Verlet scheme (one interaction a step, no refresh).
TEST_F(MpiRanks, PeriodicXVerletCutAlongZ) {
  bench::TankCaseSpec s = tank2d(1.0);
  s.periodic_x = true;
  expect_ranks_match("periodic_x_verlet_2d", s, {.verlet = true}, {2, 4});
}
// A snapshot of one rank continued on two (every rank reads it and keeps its slab) equals the
// uninterrupted one-rank run within the same bound.
TEST_F(MpiRanks, RestartOnAnotherRankCount) {
  const std::string dir = work("restart_2d");
  const bench::TankCaseSpec s = tank2d(0.4);
  const std::string plain = make_case(dir, s, {}, false), reversed = make_case(dir, s, {}, true);
  ASSERT_EQ(solve(plain, dir + "/np1", 1), 0);
  ASSERT_EQ(solve(reversed, dir + "/rev", 1), 0);
  const std::string half = std::string(SPH_SOLVE_EXE) + " " + plain + " " + dir + "/half --device cpu --threads 1 "
                           "--quiet --steps " + std::to_string(kSteps / 2) + " > " + dir + "/half.log 2>&1";
  ASSERT_EQ(std::system(half.c_str()), 0);
  const ParticleFile mid = last_part(dir + "/half");
  ASSERT_EQ(mid.info.step, uint64_t(kSteps / 2));
  char snap[64];
  std::snprintf(snap, sizeof snap, "/half/Part_%04d", mid.info.part);
  const std::string cont = std::string(SPH_MPIEXEC) + " --oversubscribe -np 2 " + SPH_SOLVE_EXE + " --restart " +
                           dir + snap + " " + dir + "/cont --device cpu --threads 1 --quiet --steps " +
                           std::to_string(kSteps / 2) + " > " + dir + "/cont.log 2>&1";
  ASSERT_EQ(std::system(cont.c_str()), 0) << dir << "/cont.log";
  const ParticleFile one = last_part(dir + "/np1"), rev = last_part(dir + "/rev"), two = last_part(dir + "/cont");
  EXPECT_EQ(two.info.step, uint64_t(kSteps));
  const Difference order = compare(rev.particles, one.particles), d = compare(two.particles, one.particles);
  EXPECT_TRUE(d.same_ids);
  std::printf("restart on 2 ranks at step %d: max |dx| = %.3g m (%.2f of the reordering's %.3g m)\n", kSteps / 2,
              d.dx, d.dx / order.dx, order.dx);
  EXPECT_LE(d.dx, kOrderFactor * order.dx + kFloorDp * s.dp);
}

// What is not supported on several ranks yet is refused, exit 1, the reason printed once (by rank
// 0; solver/main.cpp), before any step.
TEST_F(MpiRanks, RefusesWhatIsNotSupported) {
  const std::string dir = work("refusals");
  const std::string plain = make_case(dir, tank2d(0.4), {}, false);
  const std::string shifted = make_case(dir + "/shift", tank2d(0.4), {.shifting = 3}, false);
  const struct {
    std::string case_path, extra, message;
  } refused[] = {
      {plain, "--probe 0.5,0,0.2", "--probe: not supported on several MPI ranks yet"},
      {plain, "--slab-cuts 0.1,0.2", "--slab-cuts: expected 1 cuts for 2 ranks, got 2"},
      {shifted, "", "not supported yet: particle shifting (Shifting != 0)"},
  };
  int k = 0;
  for (const auto& r : refused) {
    const std::string out = dir + "/out" + std::to_string(k++);
    EXPECT_NE(solve(r.case_path, out, 2, r.extra), 0) << r.extra;
    std::ifstream log(out + ".log");
    const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
    size_t count = 0;
    for (size_t at = text.find(r.message); at != std::string::npos; at = text.find(r.message, at + 1)) ++count;
    EXPECT_EQ(count, 1u) << out << ".log:\n" << text;
    EXPECT_FALSE(fs::exists(out + "/Part_0001.bin"));
  }
  // --slab-cuts means nothing on one rank.
  EXPECT_NE(solve(plain, dir + "/one", 1, "--slab-cuts 0.3"), 0);
}

}  // namespace
}  // namespace sph

// CPU and CUDA backends give the same particle fields after 200 steps (issue 3), on the
// still-water tank, the 2D dam break, a 3D dam break (the two fixed variants; with new mDBC
// walls, the warp-walk variant), a periodic
// Verlet/cubic-spline/laminar/Molteni channel (the generic path), the tank with original and
// new mDBC walls, and a rocking tank (moving walls) with excluded particles. Skips without a
// GPU.
//
// Tolerance ("within float rounding"): the two backends round differently (the GPU contracts
// a*b+c into FMAs, its powf/sqrtf differ in the last bits, its reductions run in another
// order), and 200 steps carry those differences forward. Their size was measured on the CPU
// alone, running these cases twice with only the rounding changed (g++ -mfma
// -ffp-contract=fast against the plain build): after 200 steps positions differed by at most
// 1.55e-5 dp, velocities by 6.3e-5 m/s (1.0e-6 c0), densities by 4.9e-3 kg/m^3 (4.9e-6 rho0,
// periodic case; 1.7e-3 in still water), dt by 7e-7 relative, and no mDBC particle changed
// branch. The limits below are about ten times those (6.5 times for positions): 1e-4 dp,
// 1e-5 c0, 5e-5 rho0, 1e-5 relative in dt, identical BoundMode codes. A real discrepancy (a
// missed neighbour, a wrong term, a mis-sorted array) shows up as an O(1) difference in dp, c0
// or rho0 terms, orders of magnitude above these. (On the device the GPU-vs-CPU differences
// came out equal, to three digits, to those of the FMA-contracted CPU build.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <utility>

#include "backend_steps.h"
#include "comparison_cases.h"

namespace sph::test {
namespace {

constexpr int kSteps = 200;

// Runs a and b of `bc` agree within the tolerances above (`versus`: "CPU vs GPU", ...).
void expect_within_rounding(const char* name, const char* versus, const BuiltCase& bc, const SteppedRun& a,
                            const SteppedRun& b, size_t expected_exclusions) {
  const Constants& c = bc.cd.constants;
  const FieldDiff d = compare_fields(a.particles, b.particles, bc.particles);
  const double ddt = max_relative_difference(a.dt, b.dt);
  std::printf("%s: %zu particles, %zu steps to t = %.5f s (max displacement %.3g dp, max speed %.3g m/s)\n"
              "  %s: max |dx| = %.3g dp, max |dv| = %.3g m/s = %.3g c0, max |drho| = %.3g kg/m^3 = %.3g rho0, "
              "max dt difference %.3g (relative)\n",
              name, a.particles.size(), a.dt.size(), a.time, d.max_disp / c.dp, d.max_speed, versus, d.pos / c.dp,
              d.vel, d.vel / c.c0, d.rho, d.rho / c.rho0, ddt);
  for (const SteppedRun* r : {&a, &b})
    if (r->lists.used)
      std::printf("  neighbour lists: %llu rebuilds in %llu steps, %.1f entries per particle (max %u)\n",
                  (unsigned long long)r->lists.rebuilds, (unsigned long long)r->lists.steps, r->lists.mean_entries,
                  r->lists.max_entries);
  if (!a.boundmode_counts.empty())
    std::printf("  mDBC: max |drho| of wall particles %.3g kg/m^3, BoundMode differing on %zu particles, "
                "last counts (CPU) DBC %llu first-order %llu Shepard %llu/%llu/%llu rho0 %llu off %llu\n",
                d.rho_bound, d.boundmode_mismatches, (unsigned long long)a.boundmode_counts.back()[0],
                (unsigned long long)a.boundmode_counts.back()[1], (unsigned long long)a.boundmode_counts.back()[2],
                (unsigned long long)a.boundmode_counts.back()[3], (unsigned long long)a.boundmode_counts.back()[4],
                (unsigned long long)a.boundmode_counts.back()[5], (unsigned long long)a.boundmode_counts.back()[6]);
  // The same branch everywhere (a rounding-level difference never crossed a threshold here).
  EXPECT_EQ(d.boundmode_mismatches, 0u);
  EXPECT_EQ(a.boundmode_counts, b.boundmode_counts);
  ASSERT_EQ(a.excluded.size(), expected_exclusions);
  ASSERT_EQ(b.excluded.size(), expected_exclusions);
  for (size_t k = 0; k < a.excluded.size(); ++k) {  // same particles, same reasons, same last state
    const ExcludedParticle &ea = a.excluded[k], &eb = b.excluded[k];
    EXPECT_EQ(ea.id, eb.id);
    EXPECT_EQ(ea.reason, eb.reason) << "particle " << ea.id;
    if (ea.reason == kExclNaN) continue;
    EXPECT_LT(norm(ea.pos - eb.pos), 1e-4 * c.dp) << "particle " << ea.id;
    EXPECT_LT(norm(ea.vel - eb.vel), 1e-5 * c.c0) << "particle " << ea.id;
    EXPECT_LT(std::fabs(ea.rho - eb.rho), 5e-5 * c.rho0) << "particle " << ea.id;
  }
  ASSERT_EQ(a.particles.size(), bc.particles.size() - expected_exclusions);
  ASSERT_TRUE(d.same_ids) << "the two backends hold different particles";
  EXPECT_GT(d.max_disp, 1e-3 * c.dp) << "the case did not move: the comparison would prove nothing";
  EXPECT_LT(d.pos, 1e-4 * c.dp);
  EXPECT_LT(d.vel, 1e-5 * c.c0);
  EXPECT_LT(d.rho, 5e-5 * c.rho0);
  EXPECT_LT(ddt, 1e-5);
}

// The two runs are left in *runs (CPU, GPU) when given, for checks of their own.
void expect_same_fields(const char* name, const BuiltCase& bc, size_t expected_exclusions = 0,
                        std::pair<SteppedRun, SteppedRun>* runs = nullptr) {
  if (!gpu_backend_available()) GTEST_SKIP() << "no CUDA device (or no CUDA backend in this build)";
  auto cpu = make_cpu_backend();
  auto gpu = make_gpu_backend();
  const SteppedRun a = run_steps(*cpu, bc.cd, bc.particles, kSteps);
  const SteppedRun b = run_steps(*gpu, bc.cd, bc.particles, kSteps);
  if (runs) *runs = {a, b};
  expect_within_rounding(name, "CPU vs GPU", bc, a, b, expected_exclusions);
}

// The GPU's neighbour lists (solve --neighbour-list): 200 steps of the 3D dam break with the
// lists on against the lists off (the cell walk every step) and against the CPU, within the same
// tolerances; the lists were rebuilt more than once and reused on at least half of the steps.
TEST(CpuVsGpu, DamBreak3DNeighbourListsOnAndOff) {
  if (!gpu_backend_available()) GTEST_SKIP() << "no CUDA device (or no CUDA backend in this build)";
  const BuiltCase bc = dam_break_3d_case();
  constexpr int kListSteps = kSteps;
  auto cpu = make_cpu_backend();
  auto on = make_gpu_backend();
  auto off = make_gpu_backend();
  const SteppedRun a = run_steps(*cpu, bc.cd, bc.particles, kListSteps);
  const SteppedRun b = run_steps(*on, bc.cd, bc.particles, kListSteps, NeighbourListMode::On);
  const SteppedRun c = run_steps(*off, bc.cd, bc.particles, kListSteps, NeighbourListMode::Off);
  ASSERT_TRUE(b.lists.used);
  EXPECT_EQ(b.lists.steps, uint64_t(kListSteps));
  EXPECT_GT(b.lists.rebuilds, 1u);
  EXPECT_LE(b.lists.rebuilds, uint64_t(kListSteps / 2));
  EXPECT_FALSE(c.lists.used);
  expect_within_rounding("dam break 3D, lists on", "GPU lists on vs off", bc, b, c, 0);
  expect_within_rounding("dam break 3D, lists on", "CPU vs GPU lists on", bc, a, b, 0);
}

TEST(CpuVsGpu, StillWater2D) { expect_same_fields("still water 2D", still_water_case()); }
TEST(CpuVsGpu, DamBreak2D) { expect_same_fields("dam break 2D", dam_break_case()); }
TEST(CpuVsGpu, DamBreak3D) { expect_same_fields("dam break 3D", dam_break_3d_case()); }
TEST(CpuVsGpu, PeriodicVerletCubicLaminarMolteni) {
  expect_same_fields("periodic generic", periodic_generic_case());
}
// mDBC walls: the original (SlipMode 1, the generic path) and the new no-slip mDBC.
TEST(CpuVsGpu, StillWaterOriginalMdbc) {
  expect_same_fields("still water, mDBC SlipMode 1", still_water_mdbc_case(SlipMode::VelZero));
}
TEST(CpuVsGpu, StillWaterNewMdbcNoSlip) {
  expect_same_fields("still water, new mDBC no-slip", still_water_mdbc_case(SlipMode::NoSlip));
}
// The 3D new-mDBC variant walks its neighbours warp by warp (solver/cuda/warp_walk.cuh).
TEST(CpuVsGpu, DamBreak3DNewMdbcNoSlip) {
  expect_same_fields("dam break 3D, new mDBC no-slip",
                     with_box_mdbc_normals(dam_break_3d_case(), 0.3, SlipMode::NoSlip, 0.1));
}
// The Poiseuille channel of the mDBC checks (periodic, laminar, body force), new mDBC with
// no-slip and free-slip walls: the mirrored tangential velocity on both backends.
TEST(CpuVsGpu, PoiseuilleNewMdbcNoSlip) {
  expect_same_fields("Poiseuille, new mDBC no-slip", build_channel(25, SlipMode::NoSlip, 1.0, 0.5));
}
TEST(CpuVsGpu, PoiseuilleNewMdbcFreeSlip) {
  expect_same_fields("Poiseuille, new mDBC free-slip", build_channel(25, SlipMode::FreeSlip, 1.0, 0.5));
}
// Periodic axes down to one kernel support: the channel's period of 2h (cells visited through
// several images); a 3D sheared film with the periodic increment XPeriodicIncY (the walk once per
// side of the seam; 3D: cells of h, 8 dp = 3.1 h along x), DBC and new mDBC.
TEST(CpuVsGpu, PoiseuillePeriodOfOneKernelSupport) {
  expect_same_fields("Poiseuille, period 2h", build_channel(25, SlipMode::NoSlip, 1.0, 0.5, {4, 2.0}));
}
TEST(CpuVsGpu, Film3DPeriodicIncrementDbc) {
  expect_same_fields("film 3D, XPeriodicIncY, DBC", build_film_3d(3, false));
}
TEST(CpuVsGpu, Film3DPeriodicIncrementNewMdbc) {
  expect_same_fields("film 3D, XPeriodicIncY, new mDBC", build_film_3d(3, true));
}
// A sliding wall: the Couette plate with the new mDBC, and the same plate without normals (DBC
// particles in a new-mDBC run, whose viscous velocity the motion must set on both backends).
TEST(CpuVsGpu, CouetteNewMdbcNoSlip) {
  expect_same_fields("Couette, new mDBC no-slip", build_couette(25, SlipMode::NoSlip, 1.0, 0.5));
}
TEST(CpuVsGpu, CouetteMovingPlateWithoutNormalsInNewMdbcRun) {
  BuiltCase bc = build_couette(25, SlipMode::NoSlip, 1.0, 0.5);
  for (size_t i = 0; i < bc.particles.size(); ++i)
    if (bc.particles.type[i] == uint8_t(ParticleType::Moving)) bc.particles.normal[i] = Vec3f{};
  expect_same_fields("Couette, moving DBC plate in a new-mDBC run", bc);
}
// Moving walls (rotation) and the exclusion path (flagged on upload and by an integrator).
TEST(CpuVsGpu, RockingTankWithExclusions) {
  expect_same_fields("rocking tank", rocking_tank_with_exclusions_case(), 3);
}

// Particle shifting (physics/shifting.h), the pass at the start of the Symplectic corrector:
// full mode with the free-surface check on the 2D dam break (DBC walls, the fixed 2D
// variant, and new mDBC walls), mode 1 on the 3D dam break (no shift next to walls). The CPU
// first runs the case without shifting too: the shift must move particles by at least
// 1e-2 dp, a hundred times the comparison's 1e-4 dp, so that a backend that skipped or
// botched it would fail. With ShiftCorrection = 1 the CPU also runs it with shifting but
// without the correction: the densities must differ by at least 5 times the comparison's
// 5e-5 rho0 (5.6e-4 rho0, 11 times, on this CPU).
void expect_same_fields_with_shifting(const char* name, BuiltCase bc, int mode, double tfs, int correction = 0) {
  if (!gpu_backend_available()) GTEST_SKIP() << "no CUDA device (or no CUDA backend in this build)";
  const BuiltCase plain = bc;
  bc.cd.parameters.shifting = mode;
  bc.cd.parameters.shift_tfs = tfs;
  {
    auto a = make_cpu_backend(), b = make_cpu_backend();
    const SteppedRun with = run_steps(*a, bc.cd, bc.particles, kSteps);
    const SteppedRun without = run_steps(*b, plain.cd, plain.particles, kSteps);
    const FieldDiff d = compare_fields(with.particles, without.particles, bc.particles);
    std::printf("%s: with against without shifting (CPU): max |dx| = %.3g dp\n", name, d.pos / bc.cd.constants.dp);
    ASSERT_TRUE(d.same_ids);
    EXPECT_GT(d.pos, 1e-2 * bc.cd.constants.dp);
    if (correction) {
      BuiltCase corrected = bc;
      corrected.cd.parameters.shift_correction = correction;
      auto c = make_cpu_backend();
      const SteppedRun with_correction = run_steps(*c, corrected.cd, corrected.particles, kSteps);
      const FieldDiff e = compare_fields(with_correction.particles, with.particles, bc.particles);
      std::printf("%s: with against without ShiftCorrection %d (CPU): max |drho| = %.3g rho0\n", name, correction,
                  e.rho / bc.cd.constants.rho0);
      ASSERT_TRUE(e.same_ids);
      EXPECT_GT(e.rho, 5 * 5e-5 * bc.cd.constants.rho0);
      bc = corrected;
    }
  }
  expect_same_fields(name, bc);
}
TEST(CpuVsGpu, DamBreak2DShiftingFull) {
  expect_same_fields_with_shifting("dam break 2D, Shifting 3, ShiftTFS 1.5", dam_break_case(), 3, 1.5);
}
TEST(CpuVsGpu, DamBreak2DNewMdbcShiftingFull) {
  expect_same_fields_with_shifting("dam break 2D, new mDBC no-slip, Shifting 3, ShiftTFS 1.5",
                                   with_box_mdbc_normals(dam_break_case(), 0.4, SlipMode::NoSlip), 3, 1.5);
}
TEST(CpuVsGpu, DamBreak2DNewMdbcShiftingFullDensityCorrection) {
  expect_same_fields_with_shifting("dam break 2D, new mDBC no-slip, Shifting 3, ShiftTFS 1.5, ShiftCorrection 1",
                                   with_box_mdbc_normals(dam_break_case(), 0.4, SlipMode::NoSlip), 3, 1.5, 1);
}
TEST(CpuVsGpu, DamBreak3DShiftingNoBound) {
  expect_same_fields_with_shifting("dam break 3D, Shifting 1, ShiftTFS 2.75", dam_break_3d_case(), 1, 2.75);
}

// A case option that the CPU and the GPU must both apply: the CPU first runs the case without it
// too (before the skip, so that this part also runs on machines without a GPU): the positions
// must differ by at least 100 times the comparison's 1e-4 dp, so that a backend that ignored the
// option would fail.
void expect_same_fields_with_option(const char* name, BuiltCase bc, const char* option,
                                    void (*turn_on)(Parameters&)) {
  // The CPU's with-against-without runs only make the GPU comparison meaningful: none without a GPU.
  if (!gpu_backend_available()) GTEST_SKIP() << "no CUDA device (or no CUDA backend in this build)";
  const BuiltCase plain = bc;
  turn_on(bc.cd.parameters);
  {
    auto a = make_cpu_backend(), b = make_cpu_backend();
    const SteppedRun with = run_steps(*a, bc.cd, bc.particles, kSteps);
    const SteppedRun without = run_steps(*b, plain.cd, plain.particles, kSteps);
    const FieldDiff d = compare_fields(with.particles, without.particles, bc.particles);
    std::printf("%s: with against without %s (CPU): max |dx| = %.3g dp, max |dv| = %.3g c0, excluded %zu / %zu\n",
                name, option, d.pos / bc.cd.constants.dp, d.vel / bc.cd.constants.c0, with.excluded.size(),
                without.excluded.size());
    ASSERT_TRUE(d.same_ids);
    EXPECT_GT(d.pos, 100 * 1e-4 * bc.cd.constants.dp);
  }
  expect_same_fields(name, bc);
}

// TensileControl = 1 (physics/pair_terms.h: p_j - p_i where p_i < 0) on the Poiseuille channel
// with the fluid started below rho0 (comparison_cases.h: new mDBC no-slip, laminar, the generic
// path; confined, as TIC without a free-surface check needs: on the 2D dam break it excludes a
// particle at the free surface within 200 steps on the CPU). With against without: 1.9e-2 dp on
// the CPU.
TEST(CpuVsGpu, PoiseuilleNewMdbcNoSlipTensileControl) {
  expect_same_fields_with_option("Poiseuille, new mDBC no-slip, fluid at 0.998 rho0, TensileControl 1",
                                 poiseuille_under_tension_case(), "TensileControl",
                                 [](Parameters& p) { p.tensile_control = 1; });
}

// RiemannSolver 2 (physics/riemann.h) in place of the DDT: the 3D dam break with new mDBC walls
// runs its fixed variant (06's), the 2D one the generic path.
void use_riemann(Parameters& p) {
  p.riemann_solver = 2;
  p.density_dt = DensityDiffusion::None;
}
TEST(CpuVsGpu, DamBreak3DNewMdbcFreeSlipRiemann) {
  expect_same_fields_with_option("dam break 3D, new mDBC free-slip, RiemannSolver 2",
                                 with_box_mdbc_normals(dam_break_3d_case(), 0.3, SlipMode::FreeSlip, 0.1),
                                 "RiemannSolver", use_riemann);
}
TEST(CpuVsGpu, DamBreak2DRiemannGeneric) {
  expect_same_fields_with_option("dam break 2D, DBC, RiemannSolver 2 (generic path)", dam_break_case(),
                                 "RiemannSolver", use_riemann);
}

// Floating bodies (issue 25): the box of floating_box_case, moved by the fluid's load and, on the
// floor, the contact's, which each backend sums its own way (cpu_floating.cpp; cuda_floating.cu,
// its own pass and order). Besides the particle fields (the body's particles among them), the
// body's state within the same limits: its centre to 1e-4 dp, its velocity and the speed of its
// corners (|w| times the half diagonal) to 1e-5 c0; and the contact force to 1e-4 of the body's
// weight (a pair law of the positions: 1e-4 dp of difference in a gap of 0.7 dp moves it by less).
void expect_same_bodies(const char* name, const BuiltCase& bc, bool on_floor) {
  const Constants& c = bc.cd.constants;
  const FloatingBody& body = bc.cd.floatings.at(0);
  const double weight = body.mass * norm(c.gravity);
  {  // on the CPU alone (before the skip, so that this part runs without a GPU too): the box moves
    auto cpu = make_cpu_backend();
    const SteppedRun a = run_steps(*cpu, bc.cd, bc.particles, kSteps);
    ASSERT_EQ(a.bodies.size(), 1u);
    const FloatingDriver::Record& r = a.bodies[0];
    std::printf("%s (CPU): the body moved %.3g dp in %d steps, v_z %.4g m/s, the fluid's force %.4g N/m (z), the "
                "contact's %.4g, its weight %.4g N/m\n",
                name, norm(r.state.center - body.center) / c.dp, kSteps, r.state.vel.z, r.load.force.z,
                r.load.contact_force.z, weight);
    EXPECT_GT(norm(r.state.center - body.center), 1e-2 * c.dp) << "the body did not move";
    if (on_floor) {  // dense, released within the contact's range of the floor: the floor pushes it up
      EXPECT_GT(r.load.contact_force.z, 0.1 * weight);
    } else {
      EXPECT_LT(r.state.vel.z, 0.0) << "released above its draft, the box must sink first";
      EXPECT_EQ(r.load.contact_force.z, 0.0) << "clear of the walls, the box touches nothing";
    }
  }
  std::pair<SteppedRun, SteppedRun> runs;
  expect_same_fields(name, bc, 0, &runs);
  if (!gpu_backend_available()) GTEST_SKIP() << "no CUDA device (or no CUDA backend in this build)";
  ASSERT_EQ(runs.second.bodies.size(), 1u);
  const FloatingDriver::Record &a = runs.first.bodies[0], &b = runs.second.bodies[0];
  const double half_diagonal = 0.5 * std::hypot(0.2, 0.1);
  std::printf("  body, CPU vs GPU: centre %.3g dp, velocity %.3g c0, corner speed %.3g c0, force %.6g vs %.6g N/m (z), "
              "contact %.6g vs %.6g N/m (z)\n",
              norm(a.state.center - b.state.center) / c.dp, norm(a.state.vel - b.state.vel) / c.c0,
              norm(a.state.omega - b.state.omega) * half_diagonal / c.c0, a.load.force.z, b.load.force.z,
              a.load.contact_force.z, b.load.contact_force.z);
  EXPECT_LT(norm(a.state.center - b.state.center), 1e-4 * c.dp);
  EXPECT_LT(norm(a.state.vel - b.state.vel), 1e-5 * c.c0);
  EXPECT_LT(norm(a.state.omega - b.state.omega) * half_diagonal, 1e-5 * c.c0);
  EXPECT_LT(norm(a.load.contact_force - b.load.contact_force), 1e-4 * weight);
}
TEST(CpuVsGpu, FloatingBoxDbc) { expect_same_bodies("floating box 2D, DBC", floating_box_case(false), false); }
TEST(CpuVsGpu, FloatingBoxNewMdbcNoSlip) {
  expect_same_bodies("floating box 2D, new mDBC no-slip", floating_box_case(true, SlipMode::NoSlip), false);
}
// Density 2000 with its outline's bottom 0.2 dp below the floor's interface: its bottom row 0.8 dp
// from the floor's top row, within the contact's range (dp).
TEST(CpuVsGpu, FloatingBoxOnTheFloorNewMdbcNoSlip) {
  expect_same_bodies("dense box on the floor 2D, new mDBC no-slip",
                     floating_box_case(true, SlipMode::NoSlip, 2000, -0.2 * 0.01), true);
}

}  // namespace
}  // namespace sph::test

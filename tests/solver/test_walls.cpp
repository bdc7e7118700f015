// The wall models of solver/physics/walls.h against their documented rows (wall_model_table.h):
// the table itself, the resolution of every (Boundary, SlipMode, --boundary), and every rule
// (when a correction runs, which particles integrate their density, a neighbour's mass, the
// ghost node and the no-normal test, the correction's branch code, the checks) for every model
// and BoundMode code. The CPU backend and the CUDA kernels call these functions; the device's
// answers are checked in tests/gpu/test_walls_kernel.cu, the backends' in test_wall_decisions.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/error.h"
#include "solver/physics/walls.h"
#include "wall_decisions.h"
#include "wall_model_table.h"

namespace sph::test {
namespace {

// Compile-time answers (the fixed variants fold the rules to constants).
static_assert(!wall_corrects(BoundModel::DBC, Stage::Predictor));
static_assert(wall_corrects(BoundModel::MdbcVelZero, Stage::Predictor));
static_assert(!wall_corrects(BoundModel::MdbcVelZero, Stage::Corrector));
static_assert(wall_corrects(BoundModel::MdbcNew, Stage::Corrector));
static_assert(wall_integrates_density(BoundModel::DBC, nullptr, 0));
static_assert(wall_neighbour_mass(BoundModel::DBC, nullptr, 0, 2.f) == 2.f);
static_assert(wall_model_of(BoundaryMethod::MDBC, SlipMode::FreeSlip) == WallModel::MdbcFreeSlip);
static_assert(wall_bound(WallModel::MdbcNoSlip) == BoundModel::MdbcNew);

const Stage kStages[] = {Stage::Predictor, Stage::Corrector};

TEST(WallModels, TableMatchesTheDocumentedRows) {
  ASSERT_EQ(kWallModelCount, kDocumentedWallModelCount);
  for (int k = 0; k < kWallModelCount; ++k) {
    const WallModelRow& r = kWallModels[k];
    const DocumentedWallModel& d = kDocumentedWallModels[k];
    SCOPED_TRACE(d.option);
    EXPECT_EQ(int(r.model), k);  // rows in enum order: wall_model_row indexes them
    EXPECT_EQ(r.model, d.model);
    EXPECT_EQ(r.boundary, d.boundary);
    if (d.boundary == BoundaryMethod::MDBC) EXPECT_EQ(r.slip, d.slip);
    EXPECT_EQ(r.bound, d.bound);
    EXPECT_STREQ(r.option, d.option);
    EXPECT_NE(std::string(r.name), "");
    EXPECT_EQ(&wall_model_row(d.model), &r);
    EXPECT_EQ(wall_bound(d.model), d.bound);
    EXPECT_EQ(wall_model_from_option(d.option), d.model);
  }
}

// Every Boundary x SlipMode x --boundary: the model, the case keys written back (the resolved
// case must say what ran), and the PhysicsParams round trip (BoundModel, SlipMode) -> model.
TEST(WallModels, ResolvesEveryBoundarySlipModeAndOverride) {
  int combinations = 0;
  for (BoundaryMethod b : kAllBoundaries)
    for (SlipMode s : kAllSlipModes)
      for (const char* o : kAllOverrides) {
        SCOPED_TRACE(std::string("Boundary ") + std::to_string(int(b)) + ", SlipMode " + std::to_string(int(s)) +
                     ", --boundary '" + o + "'");
        const WallModel want = documented_resolution(b, s, o);
        const DocumentedWallModel& d = documented(want);
        Parameters p;
        p.boundary = b;
        p.slip_mode = s;
        if (o[0] == '\0') EXPECT_EQ(wall_model_of(p), want);
        const WallModel got = resolve_wall_model(p, o);
        EXPECT_EQ(got, want);
        EXPECT_EQ(wall_model_of(p), want);  // the keys now choose what runs
        EXPECT_EQ(p.boundary, d.boundary);
        // DBC leaves the case's SlipMode (it plays no part); mDBC models set theirs.
        EXPECT_EQ(p.slip_mode, want == WallModel::Dbc ? s : d.slip);
        PhysicsParams pp;
        pp.bound = wall_bound(got);
        pp.slip = p.slip_mode;
        EXPECT_EQ(wall_model_of(pp), want);
        EXPECT_EQ(wall_model_of(pp.bound, pp.slip), want);
        if (d.keeps_tangential) EXPECT_EQ(mdbc_new_params(pp).no_slip, d.no_slip);
        ++combinations;
      }
  EXPECT_EQ(combinations, 2 * 3 * 5);
}

TEST(WallModels, RefusesAnUnknownOverride) {
  Parameters p;
  for (const char* bad : {"wall", "DBC", "mdbc-slip", " dbc"}) {
    try {
      resolve_wall_model(p, bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("expected dbc, mdbc, mdbc-noslip or mdbc-freeslip"), std::string::npos)
          << e.what();
    }
  }
  EXPECT_EQ(p.boundary, BoundaryMethod::DBC);  // unchanged
}

// Every rule, every model, every BoundMode code.
TEST(WallModels, RulesFollowTheDocumentedRows) {
  for (const DocumentedWallModel& d : kDocumentedWallModels) {
    SCOPED_TRACE(d.option);
    const BoundModel m = d.bound;
    EXPECT_EQ(wall_corrects(m, Stage::Predictor), d.corrects_before_predictor);
    EXPECT_EQ(wall_corrects(m, Stage::Corrector), d.corrects_before_corrector);
    EXPECT_EQ(wall_has_boundmode(m), d.keeps_boundmode);
    EXPECT_EQ(wall_has_tangential(m), d.keeps_tangential);
    EXPECT_EQ(wall_uses_acceleration(m), d.keeps_tangential);
    EXPECT_EQ(wall_keeps_corrected_density(m), !d.corrected_integrate);
    const float mb = 0.37f;
    for (int k = 0; k < kBoundModeCount; ++k) {
      const uint8_t mode = uint8_t(k);
      SCOPED_TRACE("BoundMode " + std::to_string(k));
      EXPECT_EQ(wall_integrates_density(m, &mode, 0), documented_integrates(d, mode));
      EXPECT_EQ(wall_neighbour_mass(m, &mode, 0, mb), documented_mass(d, mode, mb));
      EXPECT_EQ(wall_mass(mode, mb), mode == kBoundModeOff ? 0.f : mb);
    }
    // Models without BoundMode codes never read them (the arrays do not exist).
    if (!d.keeps_boundmode) EXPECT_EQ(wall_neighbour_mass(m, nullptr, 7, mb), mb);
    if (d.corrected_integrate) EXPECT_TRUE(wall_integrates_density(m, nullptr, 7));
    EXPECT_EQ(wall_neighbour_mass(m, nullptr, 7, mb), mb);  // no array: nobody is off
    // The checks.
    EXPECT_NO_THROW(require_wall_normals(m, true));
    if (d.keeps_boundmode) EXPECT_THROW(require_wall_normals(m, false), Error);
    else EXPECT_NO_THROW(require_wall_normals(m, false));
  }
  for (Stage s : kStages) EXPECT_FALSE(wall_corrects(BoundModel::DBC, s));
}

TEST(WallModels, GhostNodeNoNormalAndBranchCodes) {
  const Vec3d xb(1.0, 2.0, 3.0);
  const Vec3f nb(0.1f, 0.f, -0.2f);
  const Vec3d xg = mdbc_ghost_node(xb, nb);
  EXPECT_EQ(xg.x, 1.0 + 2.0 * double(0.1f));
  EXPECT_EQ(xg.y, 2.0);
  EXPECT_EQ(xg.z, 3.0 - 2.0 * double(0.2f));
  EXPECT_FALSE(wall_has_normal(Vec3f{}));
  EXPECT_FALSE(wall_has_normal(Vec3f(-0.f, 0.f, -0.f)));
  EXPECT_TRUE(wall_has_normal(Vec3f(0.f, 1e-30f, 0.f)));  // tiny, but a normal (norm2 would be 0)
  EXPECT_TRUE(wall_has_normal(nb));
  for (int b = 0; b < kMdbcBranchCount; ++b) EXPECT_EQ(mdbc_boundmode(MdbcBranch(b)), 1 + b);
}

// mdbc_correct takes the model's reconstruction: mdbc_original for SlipMode 1, mdbc_new with the
// wall's motion for the new mDBC, and its branch code.
TEST(WallModels, CorrectionTakesTheModelsReconstruction) {
  const float dp = 0.01f, h = 1.3f * dp, rho0 = 1000;
  const KernelCoeffs<float> kc = make_kernel_coeffs<float>(KernelType::Wendland, 2, h);
  PhysicsParams pp;
  pp.rho0 = rho0;
  pp.c0 = 30;
  pp.dp = dp;
  pp.gravity = Vec3f(0, 0, -9.81f);
  const Vec3f normal(0, 0, 0.5f * dp), wall_v(0.1f, 0, 0), wall_a(0, 0, 1.5f);
  // Fluid above the floor z = 0 with a density gradient and a shear; the ghost at 2 n_b.
  MdbcGhostSums<2, double> wet(rho0), dry(rho0);
  const Vec3f xg(0, 0, 0.5f * dp);
  for (int i = -5; i <= 5; ++i)
    for (int k = 0; k < 5; ++k) {
      const Vec3f xj(i * dp, 0, (k + 0.5f) * dp);
      wet.add_neighbour<KernelType::Wendland>(kc, Vec3f(xg - xj), rho0 * dp * dp, rho0 + 3.f - 40.f * xj.z,
                                              Vec3f(5.f * xj.z, 0, 0));
    }
  for (const DocumentedWallModel& d : kDocumentedWallModels) {
    if (!d.keeps_boundmode) continue;  // DBC corrects nothing
    SCOPED_TRACE(d.option);
    pp.bound = d.bound;
    pp.slip = d.slip;
    const MdbcNewParams<float> np = mdbc_new_params(pp);
    for (const MdbcGhostSums<2, double>* s : {&wet, &dry}) {
      const WallCorrection<float> c = mdbc_correct(d.bound, *s, normal, wall_v, wall_a, np);
      if (d.keeps_tangential) {
        const MdbcNewResult<float> r = mdbc_new(*s, normal, wall_v, wall_a, np);
        EXPECT_EQ(c.rho, r.rho);
        EXPECT_EQ(c.tangential, r.tangential);
        EXPECT_EQ(c.boundmode, mdbc_boundmode(r.branch));
      } else {
        const MdbcOriginalResult<float> r = mdbc_original(*s, normal, rho0, dp);
        EXPECT_EQ(c.rho, r.rho);
        EXPECT_EQ(c.boundmode, mdbc_boundmode(r.branch));
      }
    }
    const uint8_t wet_mode = mdbc_correct(d.bound, wet, normal, wall_v, wall_a, np).boundmode;
    const uint8_t dry_mode = mdbc_correct(d.bound, dry, normal, wall_v, wall_a, np).boundmode;
    EXPECT_EQ(wet_mode, kBoundModeFirstOrder);
    // No fluid: SlipMode 1 takes rho0 and stays in the fluid's equations; the new mDBC switches
    // the particle off.
    EXPECT_EQ(dry_mode, d.can_switch_off ? kBoundModeOff : kBoundModeRho0);
    EXPECT_EQ(wall_neighbour_mass(d.bound, &dry_mode, 0, 1.f), d.can_switch_off ? 0.f : 1.f);
  }
}

// The CPU backend's decisions, observed through the Backend interface on a tank with mDBC and DBC
// walls, for every Boundary x SlipMode x --boundary as solve resolves them (wall_decisions.h;
// tests/gpu/test_wall_decisions_gpu.cpp holds the CUDA backend to the same rows).
TEST(WallDecisions, CpuBackendFollowsTheRows) {
  const BuiltCase bc = wall_decisions_case();
  for (BoundaryMethod b : kAllBoundaries)
    for (SlipMode s : kAllSlipModes)
      for (const char* o : kAllOverrides) {
        CaseDescription cd = bc.cd;
        cd.parameters.boundary = b;
        cd.parameters.slip_mode = s;
        resolve_wall_model(cd.parameters, o);
        const DocumentedWallModel& d = documented(documented_resolution(b, s, o));
        const WallDecisions w = observe_wall_decisions(*make_cpu_backend(), cd, bc.particles);
        EXPECT_EQ(wall_decisions_mismatch(w, d), "")
            << "Boundary " << int(b) << ", SlipMode " << int(s) << ", --boundary '" << o << "' (" << d.option << ")";
        EXPECT_EQ(w.walls, w.boundmode.size());
      }
}

}  // namespace
}  // namespace sph::test

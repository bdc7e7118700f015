#pragma once
// The wall models and every rule that depends on which one runs, written once for the time
// loop (solver/run/), both backends, postproc's forces and the tests. The backends keep the
// loops and the memory layout; what a loop does with a wall particle is asked here.
//
// A case chooses its model with Boundary and SlipMode; `solve --boundary` overrides both. The
// models are the rows of kWallModels:
//
//   WallModel     Boundary SlipMode --boundary    BoundModel   corrects before the   density of corrected
//                                                              predictor / corrector particles
//   Dbc           1        any      dbc           DBC          -         / -         (none are corrected)
//   MdbcOriginal  2        1        mdbc          MdbcVelZero  yes       / -         integrated (>= rho0)
//   MdbcNoSlip    2        2        mdbc-noslip   MdbcNew      yes       / yes       the correction's
//   MdbcFreeSlip  2        3        mdbc-freeslip MdbcNew      yes       / yes       the correction's
//
// Every mDBC model keeps a BoundMode byte per particle (boundmode.h) and needs the case's
// normals; a boundary particle without a normal stays DBC (kBoundModeDbc, density integrated)
// in any model. The new mDBC (MdbcNew) also keeps each wall particle's tangential velocity t_b
// for the viscous term, clones the pressure with the wall's acceleration, and may switch a
// particle off (kBoundModeOff: mass 0 for the fluid until a correction switches it on again).
//
// BoundModel is what the loops are compiled for (variants.h: O::bound(p)); the no-slip and
// free-slip rows share it and differ only inside mdbc_new (MdbcNewParams::no_slip). The rules
// below are constexpr host+device functions of BoundModel: in a fixed variant they fold to
// constants. They read no memory but the one BoundMode byte a rule needs, and that only where the
// model keeps BoundMode codes.
//
// Adding a model: a WallModel value, its row in kWallModels (and a BoundModel where its loops
// differ), and its row in tests/solver/wall_model_table.h, the documented rows that
// tests/solver/test_walls.cpp holds every rule below to for every (Boundary, SlipMode,
// --boundary), on the host and through the CPU backend, and tests/gpu/ on the device and through
// the CUDA backend.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

#include "common/case_description.h"
#include "common/error.h"
#include "common/hd.h"
#include "common/vec.h"
#include "solver/physics/boundmode.h"
#include "solver/physics/mdbc.h"
#include "solver/physics/params.h"

namespace sph {

// The stages of a Symplectic step at which the time loop offers a boundary correction (Verlet:
// Predictor only).
enum class Stage { Predictor, Corrector };

enum class WallModel : int { Dbc = 0, MdbcOriginal = 1, MdbcNoSlip = 2, MdbcFreeSlip = 3 };
inline constexpr int kWallModelCount = 4;

struct WallModelRow {
  WallModel model;
  BoundaryMethod boundary;  // the case keys that choose it
  SlipMode slip;            // (Dbc: any; set_wall_model leaves the case's)
  BoundModel bound;         // what the loops are compiled for
  const char* option;       // solve --boundary
  const char* name;         // the run log's
};

inline constexpr WallModelRow kWallModels[kWallModelCount] = {
    {WallModel::Dbc, BoundaryMethod::DBC, SlipMode::VelZero, BoundModel::DBC, "dbc", "DBC (Boundary=1)"},
    {WallModel::MdbcOriginal, BoundaryMethod::MDBC, SlipMode::VelZero, BoundModel::MdbcVelZero, "mdbc",
     "mDBC, SlipMode=1 (vel=0)"},
    {WallModel::MdbcNoSlip, BoundaryMethod::MDBC, SlipMode::NoSlip, BoundModel::MdbcNew, "mdbc-noslip",
     "new mDBC, SlipMode=2 (no-slip)"},
    {WallModel::MdbcFreeSlip, BoundaryMethod::MDBC, SlipMode::FreeSlip, BoundModel::MdbcNew, "mdbc-freeslip",
     "new mDBC, SlipMode=3 (free-slip)"},
};

constexpr const WallModelRow& wall_model_row(WallModel m) { return kWallModels[int(m)]; }
constexpr BoundModel wall_bound(WallModel m) { return wall_model_row(m).bound; }

// --- resolving the model (host) ---------------------------------------------------------------

// (Boundary, SlipMode) -> model. A SlipMode outside 1..3 (refused by gencase) runs as no-slip,
// as mdbc_new_params reads it.
constexpr WallModel wall_model_of(BoundaryMethod boundary, SlipMode slip) {
  if (boundary == BoundaryMethod::DBC) return WallModel::Dbc;
  if (slip == SlipMode::VelZero) return WallModel::MdbcOriginal;
  return slip == SlipMode::FreeSlip ? WallModel::MdbcFreeSlip : WallModel::MdbcNoSlip;
}
inline WallModel wall_model_of(const Parameters& p) { return wall_model_of(p.boundary, p.slip_mode); }

// (BoundModel, SlipMode) -> model: the row a PhysicsParams runs.
constexpr WallModel wall_model_of(BoundModel bound, SlipMode slip) {
  if (bound == BoundModel::DBC) return WallModel::Dbc;
  if (bound == BoundModel::MdbcVelZero) return WallModel::MdbcOriginal;
  return slip == SlipMode::FreeSlip ? WallModel::MdbcFreeSlip : WallModel::MdbcNoSlip;
}
inline WallModel wall_model_of(const PhysicsParams& p) { return wall_model_of(p.bound, p.slip); }

// The model a `solve --boundary` string names; refuses anything else.
inline WallModel wall_model_from_option(std::string_view option) {
  for (const WallModelRow& r : kWallModels)
    if (option == r.option) return r.model;
  std::string expected;
  for (int k = 0; k < kWallModelCount; ++k)
    expected += std::string(k == 0 ? "" : k + 1 == kWallModelCount ? " or " : ", ") + kWallModels[k].option;
  fail("--boundary: expected ", expected, ", got '", std::string(option), "'");
}

// Sets the case keys that choose m. DBC leaves SlipMode as the case has it (it plays no part).
inline void set_wall_model(Parameters& p, WallModel m) {
  const WallModelRow& r = wall_model_row(m);
  p.boundary = r.boundary;
  if (m != WallModel::Dbc) p.slip_mode = r.slip;
}

// The model of a run: the case's, or `--boundary option` when given (written into p, so that the
// resolved case says what ran).
inline WallModel resolve_wall_model(Parameters& p, std::string_view option) {
  if (!option.empty()) set_wall_model(p, wall_model_from_option(option));
  return wall_model_of(p);
}

// --- the rules (host and device) ------------------------------------------------------------

// Whether the correction runs at this stage: the original mDBC before the predictor only, the
// new mDBC before both, DBC never.
SPH_HD SPH_INLINE constexpr bool wall_corrects(BoundModel m, Stage s) {
  return m == BoundModel::MdbcNew || (m == BoundModel::MdbcVelZero && s == Stage::Predictor);
}

// Whether the model keeps a BoundMode byte per particle and needs the case's normals.
SPH_HD SPH_INLINE constexpr bool wall_has_boundmode(BoundModel m) { return m != BoundModel::DBC; }

// Whether wall particles carry a tangential velocity t_b for the viscous term of fluid-wall
// pairs (and, on the device, their mass beside it); the same models clone the pressure with the
// wall's acceleration.
SPH_HD SPH_INLINE constexpr bool wall_has_tangential(BoundModel m) { return m == BoundModel::MdbcNew; }
SPH_HD SPH_INLINE constexpr bool wall_uses_acceleration(BoundModel m) { return m == BoundModel::MdbcNew; }

// Whether the model's corrected particles keep the density of the correction instead of
// integrating it (the new mDBC). Where it does not, every boundary particle integrates.
SPH_HD SPH_INLINE constexpr bool wall_keeps_corrected_density(BoundModel m) { return m == BoundModel::MdbcNew; }

// Whether boundary particle i's velocity in the viscous term (the new mDBC's t_b array) is its own
// velocity, which the motion sets each time it moves the particle: where no correction writes t_b
// (no normal: BoundMode DBC). `boundmode` may be null (every particle then counts as DBC).
SPH_HD SPH_INLINE constexpr bool wall_viscous_velocity_is_own(const uint8_t* boundmode, size_t i) {
  return !boundmode || boundmode[i] == kBoundModeDbc;
}

// Whether boundary particle i integrates its density (continuity, kept >= rho0): DBC and the
// original mDBC integrate every one; the new mDBC only those it left as DBC (no normal), while
// its corrected (or switched-off) particles keep the density of the correction. `boundmode` is
// read only for the new mDBC (it may be null for DBC).
SPH_HD SPH_INLINE constexpr bool wall_integrates_density(BoundModel m, const uint8_t* boundmode, size_t i) {
  return !wall_keeps_corrected_density(m) || boundmode[i] == kBoundModeDbc;
}

// The mass a wall particle with BoundMode code `mode` has in the fluid's equations (interaction,
// SPS, shifting, the forces on walls): 0 when switched off.
SPH_HD SPH_INLINE constexpr float wall_mass(uint8_t mode, float mass_bound) {
  return mode == kBoundModeOff ? 0.f : mass_bound;
}
static_assert(wall_mass(kBoundModeOff, 1.f) == 0.f && wall_mass(kBoundModeFirstOrder, 1.f) == 1.f);

// ... the same for boundary neighbour j of a loop: `boundmode` is read only where the model
// keeps it (null or not, it is not read for DBC). The device's pair loops (cuda_interaction.cu,
// cuda_shifting.cu) write this expression out in the form they were tuned with: through a call,
// or in any other order, nvcc compiles those tuned kernels to other code (docs/PERFORMANCE.md,
// "The wall rules in one header").
SPH_HD SPH_INLINE constexpr float wall_neighbour_mass(BoundModel m, const uint8_t* boundmode, size_t j,
                                                      float mass_bound) {
  return wall_has_boundmode(m) && boundmode && boundmode_is_off(boundmode[j]) ? 0.f : mass_bound;
}

// Whether a boundary particle has a normal (is corrected by mDBC): n_b != 0.
template <class T>
SPH_HD SPH_INLINE constexpr bool wall_has_normal(const Vec3<T>& n) {
  return !(n.x == T(0) && n.y == T(0) && n.z == T(0));
}

// The ghost node x_g = x_b + 2 n_b (n_b: from x_b to the closest point of the interface), where
// the fluid is sampled for b. The caller wraps it into the period where it has one.
SPH_HD SPH_INLINE constexpr Vec3d mdbc_ghost_node(const Vec3d& xb, const Vec3f& nb) { return xb + Vec3d(nb) * 2.0; }

// The BoundMode code of an mDBC branch.
SPH_HD SPH_INLINE constexpr uint8_t mdbc_boundmode(MdbcBranch b) { return uint8_t(1 + int(b)); }
static_assert(mdbc_boundmode(MdbcBranch::FirstOrder) == kBoundModeFirstOrder);
static_assert(mdbc_boundmode(MdbcBranch::ShepardLowKernelSum) == kBoundModeShepardSum);
static_assert(mdbc_boundmode(MdbcBranch::ShepardDet) == kBoundModeShepardDet);
static_assert(mdbc_boundmode(MdbcBranch::ShepardCondition) == kBoundModeShepardCond);
static_assert(mdbc_boundmode(MdbcBranch::Rho0NoNeighbours) == kBoundModeRho0);
static_assert(mdbc_boundmode(MdbcBranch::Off) == kBoundModeOff);
static_assert(kBoundModeCount == 1 + kMdbcBranchCount);

// What the correction writes for a boundary particle with a normal.
template <class T>
struct WallCorrection {
  T rho = 0;
  Vec3<T> tangential{};  // t_b (where wall_has_tangential; else unset)
  uint8_t boundmode = kBoundModeDbc;
};

// The correction of a boundary particle with a normal from its ghost sums (mdbc.h): SlipMode 1
// by mdbc_original, the new mDBC by mdbc_new with the wall's velocity and acceleration (read
// only where wall_uses_acceleration). Not for DBC (wall_corrects is false).
template <int D, class R, class T>
SPH_HD SPH_INLINE WallCorrection<T> mdbc_correct(BoundModel m, const MdbcGhostSums<D, R>& s, const Vec3<T>& normal,
                                                 const Vec3<T>& wall_velocity, const Vec3<T>& wall_accel,
                                                 const MdbcNewParams<T>& np) {
  WallCorrection<T> out;
  if (m == BoundModel::MdbcNew) {
    const MdbcNewResult<T> r = mdbc_new(s, normal, wall_velocity, wall_accel, np);
    out.rho = r.rho;
    out.tangential = r.tangential;
    out.boundmode = mdbc_boundmode(r.branch);
  } else {
    const MdbcOriginalResult<T> r = mdbc_original(s, normal, np.rho0, np.dp);
    out.rho = r.rho;
    out.boundmode = mdbc_boundmode(r.branch);
  }
  return out;
}

// --- the backends' guard (host; solve's check with the file's name is common/case_checks) -----

// Refuses an mDBC model without the case's normals.
inline void require_wall_normals(BoundModel m, bool has_normals) {
  if (wall_has_boundmode(m) && !has_normals)
    fail("mDBC (Boundary=2) needs boundary normals, and the case has none (run gencase with Boundary=2)");
}

}  // namespace sph

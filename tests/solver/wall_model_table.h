#pragma once
// The wall models as documented (solver/physics/walls.h's table), written out independently of
// the header, one row per model: what every rule of walls.h must answer for it. The tests
// enumerate these rows (tests/solver/test_walls.cpp on the host and through the CPU backend,
// tests/gpu/test_walls_kernel.cu in a kernel, tests/gpu/test_wall_decisions_gpu.cpp through the
// CUDA backend). A new model is one more row here and in kWallModels.
#include <string_view>

#include "common/case_description.h"
#include "solver/physics/params.h"
#include "solver/physics/walls.h"

namespace sph::test {

struct DocumentedWallModel {
  WallModel model;
  BoundaryMethod boundary;
  SlipMode slip;          // the case's SlipMode that selects it (any for DBC: VelZero here)
  const char* option;     // solve --boundary
  BoundModel bound;
  bool corrects_before_predictor;
  bool corrects_before_corrector;
  bool keeps_boundmode;     // BoundMode codes per particle, normals required
  bool keeps_tangential;    // t_b in the viscous term; pressure cloned with the wall's acceleration
  bool corrected_integrate; // a corrected (or switched-off) particle integrates its density
  bool can_switch_off;      // a particle may be switched off (mass 0 for the fluid)
  bool no_slip;             // new mDBC: mirrored (true) or free-slip (false) ghost velocity
};

inline constexpr DocumentedWallModel kDocumentedWallModels[] = {
    // model                   Boundary             SlipMode           option           BoundModel
    //                         pred.  corr.  modes  t_b    integr. off    no-slip
    {WallModel::Dbc, BoundaryMethod::DBC, SlipMode::VelZero, "dbc", BoundModel::DBC,  //
     false, false, false, false, true, false, false},
    {WallModel::MdbcOriginal, BoundaryMethod::MDBC, SlipMode::VelZero, "mdbc", BoundModel::MdbcVelZero,  //
     true, false, true, false, true, false, false},
    {WallModel::MdbcNoSlip, BoundaryMethod::MDBC, SlipMode::NoSlip, "mdbc-noslip", BoundModel::MdbcNew,  //
     true, true, true, true, false, true, true},
    {WallModel::MdbcFreeSlip, BoundaryMethod::MDBC, SlipMode::FreeSlip, "mdbc-freeslip", BoundModel::MdbcNew,  //
     true, true, true, true, false, true, false},
};
inline constexpr int kDocumentedWallModelCount = int(sizeof(kDocumentedWallModels) / sizeof(kDocumentedWallModels[0]));

inline const DocumentedWallModel& documented(WallModel m) {
  for (const DocumentedWallModel& r : kDocumentedWallModels)
    if (r.model == m) return r;
  return kDocumentedWallModels[0];
}

// What a boundary particle with BoundMode code `mode` should do under row r.
inline bool documented_integrates(const DocumentedWallModel& r, uint8_t mode) {
  return mode == kBoundModeDbc || r.corrected_integrate;
}
inline float documented_mass(const DocumentedWallModel& r, uint8_t mode, float mass_bound) {
  return r.keeps_boundmode && mode == kBoundModeOff ? 0.f : mass_bound;
}

// Every case key and override solve may see: Boundary x SlipMode x --boundary ("" = none).
inline constexpr BoundaryMethod kAllBoundaries[] = {BoundaryMethod::DBC, BoundaryMethod::MDBC};
inline constexpr SlipMode kAllSlipModes[] = {SlipMode::VelZero, SlipMode::NoSlip, SlipMode::FreeSlip};
inline constexpr const char* kAllOverrides[] = {"", "dbc", "mdbc", "mdbc-noslip", "mdbc-freeslip"};

// The model solve should run for a case with (boundary, slip) and `--boundary option`.
inline WallModel documented_resolution(BoundaryMethod boundary, SlipMode slip, const char* option) {
  for (const DocumentedWallModel& r : kDocumentedWallModels)
    if (option[0] != '\0' && std::string_view(option) == r.option) return r.model;
  if (boundary == BoundaryMethod::DBC) return WallModel::Dbc;
  for (const DocumentedWallModel& r : kDocumentedWallModels)
    if (r.boundary == BoundaryMethod::MDBC && r.slip == slip) return r.model;
  return WallModel::Dbc;
}

}  // namespace sph::test

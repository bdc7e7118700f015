#pragma once
// What a backend decides about its wall particles, observed through the Backend interface on a
// small 2D tank, for the tests that hold each model's decisions to its documented row
// (wall_model_table.h): tests/solver/test_walls.cpp (CPU) and
// tests/gpu/test_wall_decisions_gpu.cpp (CUDA, the same observation and the same rows).
//
// The tank: the floor and the right wall have normals (mDBC), the left wall has none (DBC in
// every model); the water is 0.3 m deep in walls 0.5 m high (the right wall's upper part is dry)
// and moves at (0.2, 0, -0.3) m/s, so that the walls under it compress and their densities change.
// One Symplectic step as solve runs it, downloading the particles between the passes:
//   build, [download 0], correction (Predictor), [1], interact, predictor, [2], build, [3],
//   correction (Corrector), [4].
#include <cmath>
#include <string>
#include <unordered_map>
#include <vector>

#include "backend_steps.h"
#include "tank_builder.h"
#include "wall_model_table.h"

namespace sph::test {

inline BuiltCase wall_decisions_case() {
  TankSpec s;
  s.dim = 2;
  s.dp = 0.02;
  s.length = 0.4;
  s.height = 0.5;
  s.fluid_length = 0.4;
  s.fluid_height = 0.3;
  BuiltCase bc = build_tank(s);
  ParticleArrays& p = bc.particles;
  p.normal.assign(p.size(), Vec3f{});
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec3d& x = p.pos[i];
    if (p.type[i] == uint8_t(ParticleType::Fluid)) {
      p.vel[i] = Vec3f(0.2f, 0.f, -0.3f);
      continue;
    }
    if (x.x < 0) continue;  // the left wall (and its corner): no normal
    const Vec3d closest{std::fmin(x.x, s.length), x.y, std::fmax(x.z, 0.0)};
    p.normal[i] = Vec3f(closest - x);
  }
  bc.cd.has_normals = true;
  return bc;
}

struct WallDecisions {
  bool corrected_before_predictor = false;  // a correction changed a wall particle (density or code)
  bool corrected_before_corrector = false;
  bool has_boundmode = false;               // the downloads carry BoundMode codes
  // Per wall particle (by id), after the Predictor stage's correction: its code (kBoundModeDbc
  // without codes) and whether it has a normal; whether the predictor changed its density.
  std::unordered_map<uint32_t, uint8_t> boundmode;
  std::unordered_map<uint32_t, bool> normal, density_changed;
  size_t walls = 0;
};

inline WallDecisions observe_wall_decisions(Backend& b, const CaseDescription& cd, const ParticleArrays& initial) {
  b.setup(backend_setup_for(cd));
  b.upload(initial);
  auto walls_of = [](const ParticleArrays& p) {
    std::unordered_map<uint32_t, std::pair<float, uint8_t>> w;
    for (size_t k = 0; k < p.size(); ++k)
      if (p.type[k] != uint8_t(ParticleType::Fluid))
        w[p.id[k]] = {p.rho[k], p.boundmode.size() == p.size() ? p.boundmode[k] : kBoundModeDbc};
    return w;
  };
  auto changed = [](const auto& a, const auto& c) {
    for (const auto& [id, v] : a)
      if (c.at(id) != v) return true;
    return false;
  };
  WallDecisions o;
  ParticleArrays d0, d1, d2, d3, d4;
  b.build_neighbours();
  b.download(d0);
  b.boundary_correction(Stage::Predictor, nullptr, 0);
  b.download(d1);
  const InteractionResult r = b.interact();
  const double dt = compute_dt(make_dt_params(cd), r.reductions).dt;
  b.symplectic_predictor(dt, nullptr, 0);
  b.download(d2);
  b.build_neighbours();
  b.download(d3);
  b.boundary_correction(Stage::Corrector, nullptr, 0);
  b.download(d4);
  const auto w0 = walls_of(d0), w1 = walls_of(d1), w2 = walls_of(d2), w3 = walls_of(d3), w4 = walls_of(d4);
  o.corrected_before_predictor = changed(w0, w1);
  o.corrected_before_corrector = changed(w3, w4);
  o.has_boundmode = d1.boundmode.size() == d1.size();
  o.walls = w1.size();
  for (size_t k = 0; k < d1.size(); ++k) {
    if (d1.type[k] == uint8_t(ParticleType::Fluid)) continue;
    const uint32_t id = d1.id[k];
    o.boundmode[id] = w1.at(id).second;
    o.normal[id] = d1.normal.size() == d1.size() && wall_has_normal(d1.normal[k]);
    o.density_changed[id] = w2.at(id).first != w1.at(id).first;
  }
  return o;
}

// Checks an observation against the documented row; returns "" or what differs.
inline std::string wall_decisions_mismatch(const WallDecisions& o, const DocumentedWallModel& d) {
  std::string err;
  auto expect = [&](bool ok, const std::string& what) {
    if (!ok) err += what + "; ";
  };
  expect(o.corrected_before_predictor == d.corrects_before_predictor, "correction before the predictor");
  expect(o.corrected_before_corrector == d.corrects_before_corrector, "correction before the corrector");
  expect(o.has_boundmode == d.keeps_boundmode, "BoundMode codes kept");
  size_t integrated_changed = 0, off = 0, corrected = 0, frozen_changed = 0;
  for (const auto& [id, mode] : o.boundmode) {
    if (!o.normal.at(id)) expect(mode == kBoundModeDbc, "a wall particle without a normal left DBC");
    corrected += mode != kBoundModeDbc;
    off += mode == kBoundModeOff;
    if (documented_integrates(d, mode)) integrated_changed += o.density_changed.at(id);
    else frozen_changed += o.density_changed.at(id);
  }
  expect(frozen_changed == 0, std::to_string(frozen_changed) + " densities integrated that the model keeps");
  expect(integrated_changed > 0, "no integrated density changed");
  expect((corrected > 0) == d.keeps_boundmode, "corrected particles");
  expect((off > 0) == d.can_switch_off, "switched-off particles (the dry part of the right wall)");
  return err;
}

}  // namespace sph::test

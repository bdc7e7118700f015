#pragma once
// The Poiseuille channel of the mDBC checks (Morris et al. 1997 in fast units, Re = 1): 2D,
// periodic in x, walls below z = 0 and above z = L with mDBC normals, laminar viscosity, body
// force F along x. Shared by tests/mdbc_e2e (against the series solution) and tests/gpu
// (CPU against CUDA). The start-up Couette flow (build_couette) is the same channel with the
// upper plate a moving boundary sliding along the period and no body force.
#include "tank_builder.h"

namespace sph::test {

constexpr double kChannelL = 1.0, kChannelNu = 0.1, kChannelF = 0.08;

// `across` fluid particles between the walls; the case runs to `tmax` with snapshots every `tout`.
BuiltCase build_channel(int across, SlipMode slip, double tmax, double tout);

// Start-up Couette flow (issue 28): gap d = 0.1 m, upper plate moving along x at U = 0.01 m/s
// from t = 0 (an mvrect motion), lower plate fixed, nu = 1e-3 m^2/s (Re = U d / nu = 1, decay
// time d^2/(pi^2 nu) = 1.013 s), the fluid at rest at t = 0; h = sqrt(2) dp (coefh 1, as
// examples/07_couette), c0 = 100 U, period 10 dp (>= 6h), 3 wall layers with normals.
constexpr double kCouetteGap = 0.1, kCouetteU = 0.01, kCouetteNu = 1e-3;
BuiltCase build_couette(int across, SlipMode slip, double tmax, double tout);

}  // namespace sph::test

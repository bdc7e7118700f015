#pragma once
// The Poiseuille channel of the mDBC checks (Morris et al. 1997 in fast units, Re = 1): 2D,
// periodic in x, walls below z = 0 and above z = L with mDBC normals, laminar viscosity, body
// force F along x. Shared by tests/mdbc_e2e (against the series solution) and tests/gpu
// (CPU against CUDA). The start-up Couette flow (build_couette) is the same channel with the
// upper plate a moving boundary sliding along the period and no body force.
#include "tank_builder.h"

namespace sph::test {

constexpr double kChannelL = 1.0, kChannelNu = 0.1, kChannelF = 0.08;

// The period and the smoothing length, in dp.
struct ChannelShape {
  int length_dp = 8;  // the mDBC checks' channel: 3 cells of 2h
  double hdp = 1.3;
};

// `across` fluid particles between the walls; the case runs to `tmax` with snapshots every `tout`.
BuiltCase build_channel(int across, SlipMode slip, double tmax, double tout, const ChannelShape& shape = {});

// A 3D film on a floor, periodic in y (6 dp) and in x (8 dp, or 16 dp with `twice`), 8 dp
// deep, driven along x by a body force of 0.05 g (the gravity's x component), started at
// u = 0.5 + 0.1 sin(2 pi y / 6 dp) m/s along x, so that it shears and crosses the x seam within
// a few hundred steps (c0 = 6 m/s). With XPeriodicIncY = inc_y_dp dp the seam joins (x + L, y -
// inc) to (x, y); the plain periodic film twice as long (`twice`, no increment), whose second
// half starts with the field moved accordingly, u(x, y) = u(x - L, y + inc), is the same flow.
// DBC floor, or the new mDBC no-slip with normals to the interface z = 0.
BuiltCase build_film_3d(int inc_y_dp, bool new_mdbc, bool twice = false);

// Start-up Couette flow (issue 28): gap d = 0.1 m, upper plate moving along x at U = 0.01 m/s
// from t = 0 (an mvrect motion), lower plate fixed, nu = 1e-3 m^2/s (Re = U d / nu = 1, decay
// time d^2/(pi^2 nu) = 1.013 s), the fluid at rest at t = 0; h = sqrt(2) dp (coefh 1, as
// examples/07_couette), c0 = 100 U, period 10 dp, 3 wall layers with normals.
constexpr double kCouetteGap = 0.1, kCouetteU = 0.01, kCouetteNu = 1e-3;
BuiltCase build_couette(int across, SlipMode slip, double tmax, double tout);

}  // namespace sph::test

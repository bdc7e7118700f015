#pragma once
// Per-particle BoundMode byte (snapshot field `boundmode`): which wall treatment a boundary
// particle received in the last boundary-correction pass. The mDBC pass (physics/mdbc.h)
// writes the mDBC codes; DBC particles keep kBoundModeDbc. A particle marked Off takes no
// part in the fluid's equations (mass 0 in every fluid interaction, docs/DESIGN.md section 5.8).
#include <cstdint>

#include "common/hd.h"

namespace sph {

inline constexpr uint8_t kBoundModeDbc = 0;          // DBC (or mDBC particle without a normal)
inline constexpr uint8_t kBoundModeFirstOrder = 1;   // corrected first-order extrapolation
inline constexpr uint8_t kBoundModeShepardSum = 2;   // Shepard: kernel sum < 0.1
inline constexpr uint8_t kBoundModeShepardDet = 3;   // Shepard: |det A| < 1e-3
inline constexpr uint8_t kBoundModeShepardCond = 4;  // Shepard: condition number > 50
inline constexpr uint8_t kBoundModeRho0 = 5;         // no fluid: rho0 (SlipMode 1)
inline constexpr uint8_t kBoundModeOff = 6;          // switched off (not submerged): mass 0
inline constexpr int kBoundModeCount = 7;

SPH_HD SPH_INLINE bool boundmode_is_off(uint8_t m) { return m == kBoundModeOff; }

}  // namespace sph

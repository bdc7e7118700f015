#pragma once
// DualSPHysics's periodic increments (XPeriodicIncY/IncZ, YPeriodicIncX/IncZ) as the solver
// holds them: on one periodic axis, what a particle crossing its seam from the maximum to the
// minimum gets added to its other coordinates (cell_grid.h walks through such a seam).
#include "common/vec.h"

namespace sph {

struct PeriodicIncrements {
  int axis = -1;  // 0 x, 1 y; -1: none
  Vec3d inc{};    // inc[axis] = 0
};

}  // namespace sph

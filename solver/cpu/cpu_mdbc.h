#pragma once
// The CPU backend's mDBC pass (docs/DESIGN.md section 5.10): ghost-node sums over the cell list and
// the reconstruction of solver/physics/mdbc.h for every boundary particle with a normal.
#include <cstdint>

#include "solver/backend.h"

namespace sph {

class CpuBackend;

// Where the model corrects at `stage` (physics/walls.h, wall_corrects): writes the density, the
// BoundMode code (mdbc_boundmode of the branch; kBoundModeDbc for particles without a normal)
// and, for the new mDBC, the tangential velocity t_b of b's active boundary particles.
void cpu_mdbc_pass(CpuBackend& b, Stage stage, const MotionStep* motions, int motion_count);

}  // namespace sph

#pragma once
// The simulation domain of a generated case: its default ranges (a periodic axis padded by dp/2
// on each side, as in DualSPHysics) and the checks of the periodic seams.
#include "gencase/case_model.h"

namespace sph::gen {

// Resolves simulationdomain into p.domain_min/domain_max. `extent` is the bounding box of all
// particles (fluid and boundary). Throws sph::Error when a maximum lies below its minimum.
void resolve_simulation_domain(const GenCase& gc, const Bounds& extent, Parameters& p);

// For each periodic axis of p: refuses particles outside the period and particles closer than
// dp/2 to the image of another across the seam (the image of x across the x seam is
// x + (L, -XPeriodicIncY, -XPeriodicIncZ)); warns (gc.warnings) when the period is not a whole
// number of dp. Each message says which simulationdomain value to set.
void check_periodic_seams(GenCase& gc, const Parameters& p, const Bounds& extent);

}  // namespace sph::gen

#pragma once
// Scales a DualSPHysics-style case XML (the subset gencase reads, docs/GENCASE.md) by a length
// factor s with the velocities kept, so that every dimensionless group of the case is unchanged:
//   lengths            x s     (dp, points, sizes, seeds, hswl, domain numbers, periodic increments)
//   times              x s     (TimeMax, TimeOut, DtIni, DtMin, DtFixed, motion start/duration)
//   velocities         x 1     (speedsound, speedsystem, mvrect vel)      -> Mach, velocity scale
//   accelerations      x 1/s   (gravity, which also carries a body force) -> Froude, F L^2/nu
//   kinematic viscosity x s    (Visco with laminar viscosity)             -> Reynolds
//   dimensionless      x 1     (rhop0 and densities, gamma, coefsound, coefh, hdp, cflnumber,
//                               layers vdp (in dp), alpha = Visco with artificial viscosity,
//                               CoefDtMin, DensityDTvalue, the enumerations)
// The scaler is strict: an element, attribute or parameter key it does not know is an error, so
// a template cannot carry an unscaled length past it. Numbers are written with 17 digits (the
// double s * x read back exactly).
#include <map>
#include <string>

namespace sph::test {

// Reads `in`, writes `out` scaled by s. `overrides`: parameter key -> value written instead of
// the file's (e.g. Boundary, SlipMode). Throws sph::Error naming the element.
void scale_case_xml(const std::string& in, const std::string& out, double s,
                    const std::map<std::string, std::string>& overrides = {});

}  // namespace sph::test

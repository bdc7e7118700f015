// libFuzzer target: the point lists of gauges and forces: a points file, and the option values
// --point x,y,z, --line x0,y0,z0,x1,y1,z1,n and --level x,y[,zmin,zmax] (the input as text).
#include <string>

#include "common/cli_values.h"
#include "fuzz_input.h"
#include "postproc/gauges/gauge_points.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    sph::parse_point(text, "--point");
  } catch (const sph::Error&) {
  }
  try {
    sph::parse_line_points(text);
  } catch (const sph::Error&) {
  }
  try {
    sph::parse_level_line(text, -1, 1);
  } catch (const sph::Error&) {
  }
  return sph::fuzz::run_reader(data, size, ".txt", [](const std::string& p) { sph::read_points_file(p); });
}

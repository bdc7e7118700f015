#include "postproc/gauges/gauge_points.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "common/error.h"
#include "common/cli_values.h"

namespace sph {

std::vector<Vec3d> read_points_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail("--points ", path, ": cannot open the points file");
  std::vector<Vec3d> pts;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (auto c = line.find('#'); c != std::string::npos) line.resize(c);
    for (char& ch : line)
      if (ch == ',' || ch == ';' || ch == '\t' || ch == '\r') ch = ' ';
    std::istringstream ss(line);
    std::vector<double> v;
    std::string tok;
    while (ss >> tok) {
      try {
        size_t used = 0;
        v.push_back(std::stod(tok, &used));
        if (used != tok.size()) throw std::invalid_argument(tok);
      } catch (const std::exception&) {
        fail(path, ":", lineno, ": '", tok, "' is not a number (expected x,y,z per line)");
      }
    }
    if (v.empty()) continue;
    if (v.size() != 3) fail(path, ":", lineno, ": expected 3 numbers x,y,z, got ", v.size());
    pts.push_back({v[0], v[1], v[2]});
  }
  if (pts.empty()) fail(path, ": the points file lists no points");
  return pts;
}

std::vector<Vec3d> parse_line_points(const std::string& text) {
  auto v = parse_numbers(text, 7, "--line (x0,y0,z0,x1,y1,z1,n)");
  // Tested before the conversion: a double beyond int's range makes the cast undefined.
  if (!(v[6] >= 2 && v[6] <= kMaxLinePoints && v[6] == std::floor(v[6])))
    fail("--line '", text, "': n must be an integer from 2 to ", kMaxLinePoints, ", got ", v[6]);
  const int n = int(v[6]);
  const Vec3d a{v[0], v[1], v[2]}, b{v[3], v[4], v[5]};
  std::vector<Vec3d> pts;
  for (int i = 0; i < n; ++i) pts.push_back(a + (b - a) * (double(i) / double(n - 1)));
  return pts;
}

LevelLine parse_level_line(const std::string& text, double zmin_default, double zmax_default) {
  auto v = parse_numbers(text, 2, 4, "--level (x,y[,zmin,zmax])");
  if (v.size() == 3) fail("--level '", text, "': give x,y or x,y,zmin,zmax");
  LevelLine l{v[0], v[1], zmin_default, zmax_default};
  if (v.size() == 4) {
    l.zmin = v[2];
    l.zmax = v[3];
  }
  if (!(l.zmax > l.zmin)) fail("--level '", text, "': zmax must be above zmin");
  return l;
}

}  // namespace sph

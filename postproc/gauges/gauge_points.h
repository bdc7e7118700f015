#pragma once
// The gauge points and level lines given to `gauges`: --point, --points FILE, --line, --level.
#include <string>
#include <vector>

#include "common/vec.h"

namespace sph {

struct LevelLine {
  double x = 0, y = 0, zmin = 0, zmax = 0;
};

// A points file: one point per line, "x,y,z" or "x y z"; '#' starts a comment.
std::vector<Vec3d> read_points_file(const std::string& path);
// The most points one --line may ask for (each is interpolated in every snapshot).
inline constexpr int kMaxLinePoints = 100000;
// "x0,y0,z0,x1,y1,z1,n": n points (2 to kMaxLinePoints) evenly from the first to the last, both
// included.
std::vector<Vec3d> parse_line_points(const std::string& text);
// "x,y" or "x,y,zmin,zmax"; zmin/zmax default to the given range.
LevelLine parse_level_line(const std::string& text, double zmin_default, double zmax_default);

}  // namespace sph

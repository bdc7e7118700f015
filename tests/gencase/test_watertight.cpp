// Inclined walls at 30 and 45 degrees drawn with layers leave no lattice hole: every lattice line
// (rows, columns, both diagonals) crossing the wall meets a boundary particle within one node
// spacing of the crossing, and a flood fill from one side never reaches the other.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "common/xml_util.h"
#include "gencase_test_util.h"

using namespace sph;
using namespace sph::gen;
using namespace sph::gen::test;

namespace {

// `name`: the case's files, one per test (ctest runs the tests side by side).
void check_wall(const std::string& name, double deg, const std::string& vdp) {
  const double dp = 0.01, th = deg * M_PI / 180;
  const Vec3d c{0.5, 0, 0.5}, t{std::cos(th), 0, std::sin(th)};
  const Vec3d a = c - t * 2.0, b = c + t * 2.0;
  // Drawn a -> b with the extrusion along +y: the face normal cross(t, y) points to -t.x z... i.e. up-left.
  const Vec3d n = Vec3d{-t.z, 0, t.x};
  const Vec3d seed = c + n * 0.2;
  char buf[2048];
  std::snprintf(buf, sizeof buf,
                "<setmkbound mk=\"0\"/><drawextrude><point x=\"%.17g\" y=\"0\" z=\"%.17g\"/><point x=\"%.17g\" y=\"0\" z=\"%.17g\"/>"
                "<extrude x=\"0\" y=\"1\" z=\"0\"/><layers vdp=\"%s\"/></drawextrude>"
                "<setmkfluid mk=\"0\"/><fillbox x=\"%.17g\" y=\"0\" z=\"%.17g\"><modefill>void</modefill>"
                "<point x=\"0\" y=\"0\" z=\"0\"/><size x=\"1\" y=\"0\" z=\"1\"/></fillbox>",
                a.x, a.z, b.x, b.z, vdp.c_str(), seed.x, seed.z);
  auto r = generate_text(case_xml(dp, {0, 0, 0}, {1, 0, 1}, buf, "<parameter key=\"Boundary\" value=\"1\"/>"),
                         name);
  const auto& pa = r.g.file.particles;
  // The front of the wall: the drawn line moved to the layer nearest the fluid.
  double front = -1e9;
  for (double v : sph::parse_double_list(vdp, "vdp")) front = std::max(front, v);
  const Vec3d cf = c + n * (front * dp);
  std::set<std::pair<long, long>> bound;
  for (size_t i = 0; i < pa.size(); ++i) {
    long ix = std::lround(pa.pos[i].x / dp), iz = std::lround(pa.pos[i].z / dp);
    if (pa.type[i] != uint8_t(ParticleType::Fluid)) bound.insert({ix, iz});
    else EXPECT_GT(dot(pa.pos[i] - cf, n), 0.0) << "fluid leaked to " << pa.pos[i].x << "," << pa.pos[i].z;
  }
  ASSERT_FALSE(bound.empty());
  // Lattice lines: direction (dx, dz) in node steps, through the node (i0, k0).
  const int dirs[4][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
  int lines = 0;
  for (auto& d : dirs) {
    const Vec3d u{double(d[0]), 0, double(d[1])};
    const double spacing = norm(u) * dp;
    for (int off = -100; off <= 200; ++off) {
      // Line through node p0 = off * (perpendicular step) on the boundary of the unit square.
      Vec3d p0 = d[0] == 0 ? Vec3d{off * dp, 0, 0} : Vec3d{0, 0, off * dp};
      double den = u.x * t.z - u.z * t.x;  // crossing of p0 + s u with c + w t
      if (std::abs(den) < 1e-12) continue;
      double s = ((cf.x - p0.x) * t.z - (cf.z - p0.z) * t.x) / den;
      Vec3d x = p0 + u * s;
      if (norm(x - cf) > 0.35) continue;  // well inside the unit square
      ++lines;
      bool found = false;
      for (int k = -3; k <= 3 && !found; ++k) {
        double sk = (std::floor(s / dp) + k) * dp;  // nodes on the line: p0 + sk u
        Vec3d q = p0 + u * sk;
        if (norm(q - x) > spacing + 1e-9) continue;
        found = bound.count({std::lround(q.x / dp), std::lround(q.z / dp)}) > 0;
      }
      EXPECT_TRUE(found) << deg << " deg, vdp " << vdp << ": hole on line dir (" << d[0] << "," << d[1] << ") at "
                         << x.x << "," << x.z;
    }
  }
  EXPECT_GT(lines, 150);
}

}  // namespace

TEST(GencaseWatertight, Wall30DegWholeDpLayers) { check_wall("Wall30DegWholeDpLayers", 30, "0,-1"); }
TEST(GencaseWatertight, Wall45DegWholeDpLayers) { check_wall("Wall45DegWholeDpLayers", 45, "0,-1"); }
TEST(GencaseWatertight, Wall30DegHalfDpLayers) { check_wall("Wall30DegHalfDpLayers", 30, "0,-0.5,-1,-1.5"); }
TEST(GencaseWatertight, Wall45DegHalfDpLayers) { check_wall("Wall45DegHalfDpLayers", 45, "0,-0.5,-1,-1.5"); }
// A single layer is thickened on inclined faces: still no hole, diagonals included.
TEST(GencaseWatertight, Wall30DegSingleLayer) { check_wall("Wall30DegSingleLayer", 30, "0"); }
TEST(GencaseWatertight, Wall45DegSingleLayer) { check_wall("Wall45DegSingleLayer", 45, "0"); }
TEST(GencaseWatertight, Wall60DegSingleLayerBehind) { check_wall("Wall60DegSingleLayerBehind", 60, "-1"); }

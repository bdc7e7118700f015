// mDBC normals against analytic closest-point vectors (box tank, the mDBC talk's bump, cylinders),
// and ghost nodes of the shipped still-water cases inside the tank.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>

#include "gencase_test_util.h"

using namespace sph;
using namespace sph::gen;
using namespace sph::gen::test;

namespace {

Vec3d dv(const Vec3f& v) { return Vec3d(v); }

Vec3d closest_on_seg(const Vec3d& p, const Vec3d& a, const Vec3d& b) {
  Vec3d d = b - a;
  double s = std::clamp(dot(p - a, d) / norm2(d), 0.0, 1.0);
  return a + d * s;
}

}  // namespace

TEST(GencaseNormals, BoxTank2DWallsFloorCorners) {
  const double dp = 0.05;
  auto r = generate_text(case_xml(dp, {-0.5, 0, -0.5}, {1.5, 0, 0.9},
                                  "<setmkbound mk=\"0\"/><drawbox><boxfill>bottom|left|right</boxfill><point x=\"0\" y=\"0\" z=\"0\"/>"
                                  "<size x=\"1\" y=\"0\" z=\"0.6\"/><layers vdp=\"0,1,2\"/></drawbox>"
                                  "<setmkfluid mk=\"0\"/><fillbox x=\"0.5\" y=\"0\" z=\"0.2\"><modefill>void</modefill>"
                                  "<point x=\"0\" y=\"0\" z=\"0\"/><size x=\"1\" y=\"0\" z=\"0.4\"/></fillbox>"),
                         "boxtank2d");
  const auto& pa = r.g.file.particles;
  const double h = r.g.cd.constants.h, e = 0.5 * dp;
  ASSERT_TRUE(r.g.cd.has_normals);
  // Interface: the tank inset by dp/2 (bottom, left, right).
  const Vec3d segs[3][2] = {{{e, 0, e}, {1 - e, 0, e}}, {{e, 0, e}, {e, 0, 0.6 - e}}, {{1 - e, 0, e}, {1 - e, 0, 0.6 - e}}};
  int checked = 0, zero = 0;
  for (size_t i = 0; i < pa.size(); ++i) {
    if (pa.type[i] == uint8_t(ParticleType::Fluid)) continue;
    Vec3d x = pa.pos[i], best{};
    double bd = 1e300;
    for (auto& s : segs) {
      Vec3d c = closest_on_seg(x, s[0], s[1]);
      if (norm2(c - x) < bd) bd = norm2(c - x), best = c - x;
    }
    if (norm(best) > 2 * h) {
      EXPECT_EQ(norm(dv(pa.normal[i])), 0.0) << "beyond 2h at " << x.x << "," << x.z;
      ++zero;
      continue;
    }
    EXPECT_LT(norm(dv(pa.normal[i]) - best), 1e-6 * dp) << "at " << x.x << "," << x.z;
    ++checked;
  }
  EXPECT_GT(checked, 100);
  auto find = [&](double x, double z) {
    for (size_t i = 0; i < pa.size(); ++i)
      if (std::abs(pa.pos[i].x - x) < 1e-9 && std::abs(pa.pos[i].z - z) < 1e-9) return dv(pa.normal[i]);
    ADD_FAILURE() << "no particle at " << x << "," << z;
    return Vec3d{};
  };
  // Floor: 0.5, 1.5, 2.5 dp straight up; wall: straight in; corners: diagonal.
  for (int l = 0; l < 3; ++l) {
    Vec3d n = find(0.5, -l * dp);
    EXPECT_NEAR(n.z, (l + 0.5) * dp, 1e-6 * dp);
    EXPECT_NEAR(n.x, 0.0, 1e-6 * dp);
    Vec3d w = find(1 + l * dp, 0.3);
    EXPECT_NEAR(w.x, -(l + 0.5) * dp, 1e-6 * dp);
    EXPECT_NEAR(w.z, 0.0, 1e-6 * dp);
  }
  for (int l = 0; l < 2; ++l) {
    Vec3d c = find(-l * dp, -l * dp);
    EXPECT_NEAR(c.x, (l + 0.5) * dp, 1e-6 * dp);
    EXPECT_NEAR(c.z, (l + 0.5) * dp, 1e-6 * dp);
  }
  EXPECT_EQ(r.g.normals.missing_next_to_fluid(), 0u);
}

TEST(GencaseNormals, BoxTank3DCornerIsDiagonal) {
  const double dp = 0.05;
  auto r = generate_text(case_xml(dp, {-0.2, -0.2, -0.2}, {0.7, 0.6, 0.6},
                                  "<setmkbound mk=\"0\"/><drawbox><boxfill>bottom|left|right|front|back</boxfill>"
                                  "<point x=\"0\" y=\"0\" z=\"0\"/><size x=\"0.5\" y=\"0.4\" z=\"0.4\"/><layers vdp=\"0,1\"/></drawbox>"
                                  "<setmkfluid mk=\"0\"/><fillbox x=\"0.2\" y=\"0.2\" z=\"0.1\"><modefill>void</modefill>"
                                  "<point x=\"0\" y=\"0\" z=\"0\"/><size x=\"0.5\" y=\"0.4\" z=\"0.3\"/></fillbox>"),
                         "boxtank3d");
  const auto& pa = r.g.file.particles;
  int found = 0;
  for (size_t i = 0; i < pa.size(); ++i) {
    const Vec3d& x = pa.pos[i];
    for (int l = 0; l < 2; ++l)
      if (norm(x - Vec3d{-l * dp, -l * dp, -l * dp}) < 1e-9) {
        Vec3d n = dv(pa.normal[i]);
        for (int a = 0; a < 3; ++a) EXPECT_NEAR(n[a], (l + 0.5) * dp, 1e-6 * dp);
        ++found;
      }
    // Side wall mid-height: straight in.
    if (norm(x - Vec3d{0.25, -dp, 0.2}) < 1e-9) {
      Vec3d n = dv(pa.normal[i]);
      EXPECT_NEAR(n.y, 1.5 * dp, 1e-6 * dp);
      EXPECT_NEAR(n.x, 0, 1e-6 * dp);
      EXPECT_NEAR(n.z, 0, 1e-6 * dp);
      ++found;
    }
  }
  EXPECT_EQ(found, 3);
  EXPECT_EQ(r.g.normals.missing_next_to_fluid(), 0u);
}

namespace {
// The mDBC talk's spacing (docs/DESIGN.md section 9.1), for which these checks were written:
// StillWater_Def.xml itself says 0.02 (the example's run), StillWater3D_Def.xml 0.01.
const std::optional<double> kSeedDp = 0.01;

double bump_floor(double x) {
  if (x > 0.85 && x < 1.1) return x - 0.85;
  if (x >= 1.1 && x < 1.35) return 1.35 - x;
  return 0;
}
double dist_to_tank(const Vec3d& p) {
  const Vec3d v[7] = {{0, 0, 0.7}, {0, 0, 0}, {0.85, 0, 0}, {1.1, 0, 0.25}, {1.35, 0, 0}, {2.2, 0, 0}, {2.2, 0, 0.7}};
  Vec3d q{p.x, 0, p.z};
  double d = 1e300;
  for (int i = 0; i < 6; ++i) d = std::min(d, norm(q - closest_on_seg(q, v[i], v[i + 1])));
  return d;
}

void check_still_water(const std::string& file, bool three_d) {
  GenCase gc = load_case(std::string(SPH_SOURCE_DIR) + "/examples/01_still_water/" + file, kSeedDp);
  Generated g = generate(gc, three_d ? "StillWater3D" : "StillWater");
  const auto& pa = g.file.particles;
  const double dp = g.cd.constants.dp;
  ASSERT_TRUE(g.cd.has_normals);
  EXPECT_EQ(g.normals.missing_next_to_fluid(), 0u);
  uint64_t ghosts = 0;
  double zmax_fluid = -1;
  for (size_t i = 0; i < pa.size(); ++i)
    if (pa.type[i] == uint8_t(ParticleType::Fluid)) zmax_fluid = std::max(zmax_fluid, pa.pos[i].z);
  EXPECT_NEAR(zmax_fluid, 0.6, 1e-9);
  for (size_t i = 0; i < pa.size(); ++i) {
    if (pa.type[i] == uint8_t(ParticleType::Fluid)) continue;
    Vec3d n = dv(pa.normal[i]);
    if (n == Vec3d{}) continue;
    Vec3d gpos = pa.pos[i] + n * 2.0;
    ++ghosts;
    // Inside the tank: between the walls, above the floor and bump, at least dp/2 from the
    // drawn walls (the interface lies there), and in 3D between the side plates.
    bool inside = gpos.x > 0 && gpos.x < 2.2 && gpos.z > bump_floor(gpos.x) && gpos.z <= 0.8 + 1e-9 &&
                  dist_to_tank(gpos) >= 0.5 * dp - 1e-6 * dp;
    if (three_d) inside = inside && gpos.y >= 0.5 * dp - 1e-6 * dp && gpos.y <= 0.1 - 0.5 * dp + 1e-6 * dp;
    EXPECT_TRUE(inside) << "ghost of " << pa.pos[i].x << "," << pa.pos[i].y << "," << pa.pos[i].z << " at " << gpos.x
                        << "," << gpos.y << "," << gpos.z;
    if (!inside) return;
  }
  EXPECT_GT(ghosts, three_d ? 50000u : 1000u);
}
}  // namespace

TEST(GencaseNormals, SeedBumpInclinedPlaneMatchesAnalytic) {
  GenCase gc = load_case(std::string(SPH_SOURCE_DIR) + "/examples/01_still_water/StillWater_Def.xml", kSeedDp);
  Generated g = generate(gc, "StillWater");
  const auto& pa = g.file.particles;
  const double dp = g.cd.constants.dp, h = g.cd.constants.h;
  const Vec3d a{0.85, 0, 0}, nh = Vec3d{-1, 0, 1} / std::sqrt(2.0);
  int checked = 0;
  for (size_t i = 0; i < pa.size(); ++i) {
    if (pa.type[i] == uint8_t(ParticleType::Fluid)) continue;
    const Vec3d& x = pa.pos[i];
    double d = dot(x - a, nh);                            // signed distance to the drawn slope
    double s = dot(x - a, Vec3d{1, 0, 1} / std::sqrt(2.0));  // position along it
    if (s < 0.06 || s > 0.3 || d > 0) continue;          // away from the foot and the apex
    Vec3d ref = nh * (0.5 * dp - d);
    if (norm(ref) > 2 * h) continue;
    EXPECT_LT(norm(dv(pa.normal[i]) - ref), 1e-6 * dp) << "at " << x.x << "," << x.z;
    ++checked;
  }
  EXPECT_GT(checked, 40);
}

TEST(GencaseNormals, SeedTankGhostNodesInsideFluid2D) { check_still_water("StillWater_Def.xml", false); }
TEST(GencaseNormals, SeedTankGhostNodesInsideFluid3D) { check_still_water("StillWater3D_Def.xml", true); }

TEST(GencaseNormals, CylinderInFluid2DAnd3D) {
  for (int d3 = 0; d3 < 2; ++d3) {
    const double dp = d3 ? 0.04 : 0.02, R = d3 ? 0.16 : 0.2, W = d3 ? 0.32 : 0.0;
    const Vec3d c{0.6, 0, 0.5};
    std::string xml = case_xml(
        dp, {-0.1, d3 ? -0.12 : 0.0, -0.1}, {1.3, d3 ? W + 0.12 : 0.0, 1.1},
        "<setmkbound mk=\"0\"/><drawbox><boxfill>all</boxfill><point x=\"0\" y=\"0\" z=\"0\"/><size x=\"1.2\" y=\"" +
            std::to_string(W) + "\" z=\"1\"/><layers vdp=\"0,1\"/></drawbox>"
            "<setmkbound mk=\"1\"/><drawcylinder radius=\"" + std::to_string(R) +
            "\"><point x=\"0.6\" y=\"-1\" z=\"0.5\"/><point x=\"0.6\" y=\"1\" z=\"0.5\"/><layers vdp=\"0,-1,-2\"/></drawcylinder>"
            "<setmkfluid mk=\"0\"/><fillbox x=\"0.2\" y=\"" + std::to_string(W / 2) + "\" z=\"0.2\"><modefill>void</modefill>"
            "<point x=\"0\" y=\"0\" z=\"0\"/><size x=\"1.2\" y=\"" + std::to_string(W) + "\" z=\"1\"/></fillbox>");
    auto r = generate_text(xml, d3 ? "cyl3d" : "cyl2d");
    const auto& pa = r.g.file.particles;
    const double h = r.g.cd.constants.h;
    const unsigned mk_cyl = 1 + 1 + 10;
    int checked = 0;
    for (size_t i = 0; i < pa.size(); ++i) {
      if (pa.mk[i] != mk_cyl) continue;
      const Vec3d& x = pa.pos[i];
      if (d3 && (x.y < 3 * dp || x.y > W - 3 * dp)) continue;  // away from the seams with the tank walls
      Vec3d rv{x.x - c.x, 0, x.z - c.z};
      double rl = norm(rv);
      Vec3d ref = rv / rl * (R + 0.5 * dp - rl);
      if (norm(ref) > 2 * h) {
        EXPECT_EQ(norm(dv(pa.normal[i])), 0.0);
        continue;
      }
      EXPECT_LT(norm(dv(pa.normal[i]) - ref), 1e-6 * dp) << "at " << x.x << "," << x.y << "," << x.z;
      ++checked;
    }
    EXPECT_GT(checked, d3 ? 120 : 60);
    EXPECT_EQ(r.g.normals.missing_next_to_fluid(), 0u) << (d3 ? "3D" : "2D");
  }
}

TEST(GencaseNormals, LooseDomainGivesTheSameNormalsAsATightOne3D) {
  // Open-top tank with solid side plates in a domain larger than the tank: the empty space above
  // the water must not wrap around the walls and give their outer layers outward normals.
  std::string path = std::string(SPH_SOURCE_DIR) + "/examples/01_still_water/StillWater3D_Def.xml";
  std::ifstream in(path);
  std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto replace = [&](const std::string& a, const std::string& b) {
    auto at = xml.find(a);
    ASSERT_NE(at, std::string::npos) << a;
    xml.replace(at, a.size(), b);
  };
  replace("<pointmin x=\"-0.02\" y=\"-0.02\" z=\"-0.02\" />", "<pointmin x=\"-0.1\" y=\"-0.05\" z=\"-0.1\" />");
  replace("<pointmax x=\"2.22\" y=\"0.12\" z=\"0.7\" />", "<pointmax x=\"2.3\" y=\"0.15\" z=\"0.9\" />");
  GenCase tight_gc = load_case(path, std::nullopt);
  Generated tight = generate(tight_gc, "Tight");
  auto loose = generate_text(xml, "Loose");
  const auto& a = tight.file.particles;
  const auto& b = loose.g.file.particles;
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_LT(norm(a.pos[i] - b.pos[i]), 1e-9);
    // Lengths: on the bisector under the bump's apex two closest points tie, and rounding of the
    // shifted lattice may pick the other one.
    EXPECT_NEAR(norm(Vec3d(a.normal[i])), norm(Vec3d(b.normal[i])), 1e-6 * 0.01)
        << a.pos[i].x << "," << a.pos[i].y << "," << a.pos[i].z;
  }
}

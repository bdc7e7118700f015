// Floating bodies end to end on the CPU backend (gencase -> solve, one thread): a 2D box of
// density 500 in water of 1000 (data/floating_box.xml), released with too little draft, settles at
// the draft of Archimedes, with DBC and with the new mDBC; the box held in translation
// (translationDOF 0 0 0) spins rigidly about its fixed centre; a restart continues the body bit for
// bit.
//
// Draft: the free surface (the mean top fluid particle + dp/2 of the columns more than one body
// width from the box) minus the body's bottom (its centre minus half the height its particles
// occupy, H + dp), averaged over the snapshots of the last second. Reference: the body's mass over
// rho0 and its width W + dp, i.e. (rho_b / rho_w)(H + dp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "common/append_file.h"
#include "solver/run/output.h"
#include "tests/floating/floating_case.h"

namespace sph {
namespace {

namespace fs = std::filesystem;
using namespace floating_test;

struct Settled {
  double draft = 0, expected = 0, spread = 0;  // spread: max - min of the draft over the window
  double max_angle = 0;
};

Settled settle(const Case& c, const std::string& boundary, double tmax, double window) {
  const std::string out = c.dir + "/out_" + boundary;
  const RunSummary s = solve(c, boundary, tmax, out);
  const double dp = c.cd.constants.dp;
  const Extent e = body_extent(read_particle_file(c.casep + ".bin").particles, dp);
  const double height = e.height, width = e.width;
  const double rho_b = c.cd.floatings[0].mass / (height * width);
  Settled r;
  r.expected = rho_b / c.cd.constants.rho0 * height;
  const std::vector<Row> rows = read_bodies(out);
  double sum = 0, lo = 1e300, hi = -1e300;
  int n = 0;
  for (size_t k = 0; k < rows.size(); ++k) {
    Vec3d axis;
    double angle;
    quat_axis_angle(rows[k].q, axis, angle);
    r.max_angle = std::fmax(r.max_angle, angle);
    if (rows[k].t < tmax - window - 1e-9) continue;
    const ParticleFile pk = read_particle_file(snapshot_path(out, int(k)));
    const double zs = free_surface(pk.particles, dp, rows[k].c.x, width);
    const double d = zs - (rows[k].c.z - 0.5 * height);
    sum += d, lo = std::fmin(lo, d), hi = std::fmax(hi, d), ++n;
  }
  {
    const ParticleFile pl = read_particle_file(snapshot_path(out, int(rows.size()) - 1));
    double under = -1e300, body_bottom = 1e300;
    for (size_t i = 0; i < pl.particles.size(); ++i) {
      const Vec3d& x = pl.particles.pos[i];
      if (pl.particles.type[i] == uint8_t(ParticleType::Moving)) body_bottom = std::fmin(body_bottom, x.z);
      else if (pl.particles.type[i] == uint8_t(ParticleType::Fluid) && std::fabs(x.x - rows.back().c.x) < 0.3 * width &&
               x.z < rows.back().c.z)
        under = std::fmax(under, x.z);
    }
    std::printf("  last: surface %.5f, body bottom particle %.5f, fluid below it %.5f (gap %.3f dp)\n",
                free_surface(pl.particles, dp, rows.back().c.x, width), body_bottom, under, (body_bottom - under) / dp);
  }
  r.draft = sum / n;
  r.spread = hi - lo;
  std::printf("floating box (%s, dp %g): %llu steps, %.1f s wall; draft %.5f m over the last %.2f s (spread %.5f m), "
              "Archimedes %.5f m: %+.2f%%; largest tilt %.3g rad\n",
              boundary.c_str(), dp, (unsigned long long)s.steps, s.wall_time, r.draft, window, r.spread, r.expected,
              100 * (r.draft / r.expected - 1), r.max_angle);
  return r;
}

// At dp = 0.01 (H/dp = 10; a minute on one thread) the box floats high by less than one particle
// spacing, the resolution at which the wall model places a surface. Measured (draft error, in % of
// the draft and in dp): DBC -24.5 % (-0.73 dp) at dp 0.02, -10.4 % (-0.57 dp) at 0.01, -5.9 %
// (-0.62 dp) at 0.005: an offset of about 0.6 dp, first order in dp (the draft is H/2, so 2 % needs
// H/dp of 60-70 with DBC); the new mDBC -13.8 % (-0.76 dp, the box rocking) at 0.01 and -1.6 % at
// 0.005 (within 2 %; 14 min on one thread), and at dp 0.02 (H/dp = 5) it capsizes. On the GPU, to 4 s
// (examples/08_floating_box/README.md): DBC -5.0 % at 0.005 and -3.6 % at 0.0025, the new mDBC -1.6 %
// and -1.3 %.
class ArchimedesDraft : public ::testing::TestWithParam<const char*> {};

TEST_P(ArchimedesDraft, BoxSettlesAtTheDraftOfArchimedesWithinOneDp) {
  const double dp = 0.01;
  const Case c = make_case(data_file("floating_box.xml"), std::string("draft_") + GetParam(), dp);
  const Settled r = settle(c, GetParam(), 3.0, 1.0);
  EXPECT_LT(std::fabs(r.draft - r.expected), dp);
  EXPECT_LT(r.max_angle, 0.05);  // stays upright (W = 2H at half its density: stable)
}

// translationDOF 0 0 0: the box may only turn about its centre (a hinge through it). Held up in the
// air (redrawn 0.18 m higher, out of the water's reach as it turns) and released with w0 = 2 rad/s,
// it feels gravity, which the held DOFs cancel, and no fluid: its centre stays where it was, bit
// for bit, it turns at w0 for ever, and each of its particles is at c + R(w0 t)(x0 - c), moving at
// w0 x (x - c): the rigid motion, to the rounding of the steps' increments.
TEST(FloatingHinge, BoxHeldInTranslationSpinsRigidlyAboutItsFixedCentre) {
  const double dp = 0.02, w0 = 2.0;
  const Case c = make_case(data_file("floating_box.xml"), "hinge", dp,
                           {{"<floating mkbound=\"1\" rhopbody=\"500\" />",
                             "<floating mkbound=\"1\" rhopbody=\"500\"><angularvelini x=\"0\" y=\"2\" z=\"0\"/>"
                             "<translationDOF x=\"0\" y=\"0\" z=\"0\"/></floating>"},
                            {"<pointmax x=\"0.62\" y=\"0\" z=\"0.32\" />", "<pointmax x=\"0.62\" y=\"0\" z=\"0.5\" />"},
                            {"<point x=\"0.2\" y=\"0\" z=\"0.12\" />", "<point x=\"0.2\" y=\"0\" z=\"0.3\" />"}});
  const std::string out = c.dir + "/out";
  const RunSummary s = solve(c, "dbc", 0.5, out);
  const FloatingBody& b = c.cd.floatings[0];
  const ParticleFile p0 = read_particle_file(c.casep + ".bin");
  std::map<uint32_t, Vec3d> x0;
  for (size_t i = 0; i < p0.particles.size(); ++i)
    if (p0.particles.type[i] == uint8_t(ParticleType::Moving)) x0[p0.particles.id[i]] = p0.particles.pos[i];
  const std::vector<Row> rows = read_bodies(out);
  ASSERT_EQ(int(rows.size()), s.last_part + 1);
  double max_pos = 0, max_vel = 0, max_angle = 0;
  for (size_t k = 0; k < rows.size(); ++k) {
    const Row& r = rows[k];
    ASSERT_EQ(r.c.x, b.center.x);
    ASSERT_EQ(r.c.z, b.center.z);
    ASSERT_EQ(r.v.x, 0.0);
    ASSERT_EQ(r.v.z, 0.0);
    ASSERT_EQ(r.w.y, w0);
    const double angle = w0 * r.t;
    max_angle = std::fmax(max_angle, std::fabs(angle_about_y(r.q) - angle));
    const ParticleFile pk = read_particle_file(snapshot_path(out, int(k)));
    size_t seen = 0;
    for (size_t i = 0; i < pk.particles.size(); ++i) {
      if (pk.particles.type[i] != uint8_t(ParticleType::Moving)) continue;
      ++seen;
      // About +y by `angle`: (x, z) -> (x cos + z sin, -x sin + z cos).
      const Vec3d d = x0.at(pk.particles.id[i]) - b.center;
      const Vec3d e = b.center + Vec3d{d.x * std::cos(angle) + d.z * std::sin(angle), d.y,
                                       -d.x * std::sin(angle) + d.z * std::cos(angle)};
      max_pos = std::fmax(max_pos, norm(pk.particles.pos[i] - e));
      const Vec3d v = cross(Vec3d{0, w0, 0}, pk.particles.pos[i] - b.center);
      max_vel = std::fmax(max_vel, norm(Vec3d(pk.particles.vel[i]) - v));
    }
    ASSERT_EQ(seen, x0.size());
  }
  std::printf("hinged box in the air (dp %g): %llu steps to %.2f rad; particles off the rigid motion by at most "
              "%.3g m, %.3g m/s; angle %.3g rad\n",
              dp, (unsigned long long)s.steps, w0 * rows.back().t, max_pos, max_vel, max_angle);
  EXPECT_LT(max_angle, 1e-10);
  EXPECT_LT(max_pos, 1e-9);
  EXPECT_LT(max_vel, 1e-6 * w0 * 0.12);  // float velocities, |r| < 0.12 m
}

// A restart from a snapshot continues the bodies where the run left them: the rows of
// floating_bodies.csv after the snapshot are those of the uninterrupted run, character for
// character (the CPU backend is deterministic; the 2D body's state and load are read back exactly).
TEST(FloatingRestart, RestartContinuesTheBodiesBitForBit) {
  const Case c = make_case(data_file("floating_box.xml"), "restart", 0.02);
  const std::string full = c.dir + "/full", part = c.dir + "/part";
  solve(c, "dbc", 0.2, full);
  RunOptions r;
  r.restart = snapshot_path(full, 10);
  r.case_path = c.casep;
  r.out_dir = part;
  r.device = "cpu";
  r.quiet = true;
  r.threads = 1;
  r.boundary = "dbc";
  r.tmax = 0.2;
  run_simulation(r);
  const std::vector<std::string> a = complete_lines(fs::path(full) / "floating_bodies.csv");
  const std::vector<std::string> b = complete_lines(fs::path(part) / "floating_bodies.csv");
  ASSERT_EQ(a.size(), 22u);  // the header, t = 0, 0.01 ... 0.2
  ASSERT_EQ(b.size(), a.size());
  for (size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k], b[k]) << "row " << k;
}

INSTANTIATE_TEST_SUITE_P(Walls, ArchimedesDraft, ::testing::Values("dbc", "mdbc-noslip"),
                         [](const auto& i) { return std::string(i.param) == "dbc" ? "Dbc" : "NewMdbc"; });

}  // namespace
}  // namespace sph

// make_dambreak_case: the SPHERIC Test 2 dam break (Kleefsman et al. 2005; geometry in
// examples/06_dambreak3d/reference_kleefsman2005.md) on the dp lattice, without gencase, for the
// GPU benchmark (scripts/bench) on a machine without CGAL/VTK. Writes two cases into OUTDIR:
//   dbc.xml/.bin   walls without normals, Boundary=1
//   mdbc.xml/.bin  the same particles with analytic normals, Boundary=2, SlipMode=2 (new mDBC)
// and OUTDIR/stats.txt: the pair counts per interaction pass (the floor of issue 7).
//
// The tank and the column come from bench/tank_case.h (DBC layers, hydrostatic column,
// Symplectic, Wendland, artificial viscosity 0.01, Fourtakas DDT 0.1); it fills the column from
// x = 0, so the whole case is mirrored (x -> L - x) to put the column at x in [L - 1.228, L].
// The tank is rounded to whole dp so that lattice and interface agree (the interface lies dp/2
// in front of the first layer). The box obstacle is solid: the lattice points inside it, its
// interface dp/2 outside its outer layer.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "common/error.h"
#include "cluster_stats.h"
#include "neighbour_stats.h"
#include "list_stats.h"
#include "lockstep_stats.h"
#include "warp_stats.h"
#include "tank_case.h"

namespace {

using sph::Vec3d;
using sph::Vec3f;

// Spec of the experiment (m).
constexpr double kTankLength = 3.22, kTankWidth = 1.0, kTankHeight = 1.0;
constexpr double kColumnLength = 1.228, kColumnHeight = 0.55;
const Vec3d kBoxMin{0.6635, 0.2955, 0.0}, kBoxMax{0.8245, 0.6985, 0.161};

struct Box {
  Vec3d lo, hi;
};

// Appends the lattice points (i + 1/2) dp inside the obstacle to the tank's boundary block
// (before the fluid) and returns the obstacle's interface box; its particles are [*begin,
// *begin + *count).
Box add_obstacle(sph::bench::TankCase& bc, double dp, size_t* begin, size_t* count) {
  sph::ParticleArrays& p = bc.particles;
  sph::MkBlock& bound = bc.cd.mk_blocks.front();
  if (bound.type == sph::ParticleType::Fluid) sph::fail("the tank builder made no walls");
  sph::ParticleArrays box;
  Box ib{{1e30, 1e30, 1e30}, {-1e30, -1e30, -1e30}};
  const int i0 = int(std::floor(kBoxMin.x / dp)), i1 = int(std::ceil(kBoxMax.x / dp));
  const int j0 = int(std::floor(kBoxMin.y / dp)), j1 = int(std::ceil(kBoxMax.y / dp));
  const int k1 = int(std::ceil(kBoxMax.z / dp));
  for (int k = 0; k <= k1; ++k)
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const Vec3d x{(i + 0.5) * dp, (j + 0.5) * dp, (k + 0.5) * dp};
        if (!(x.x > kBoxMin.x && x.x < kBoxMax.x && x.y > kBoxMin.y && x.y < kBoxMax.y && x.z < kBoxMax.z)) continue;
        box.pos.push_back(x);
        for (int a = 0; a < 3; ++a) {
          ib.lo[a] = std::min(ib.lo[a], x[a] - 0.5 * dp);
          ib.hi[a] = std::max(ib.hi[a], x[a] + 0.5 * dp);
        }
      }
  const size_t nb = bound.count, nbox = box.pos.size();
  auto insert = [&](auto& v, const auto& value) { v.insert(v.begin() + nb, nbox, value); };
  insert(p.id, 0u);
  insert(p.vel, Vec3f{});
  insert(p.rho, float(bc.cd.constants.rho0));
  insert(p.type, uint8_t(sph::ParticleType::Fixed));
  insert(p.mk, uint16_t(bound.mk));
  p.pos.insert(p.pos.begin() + nb, box.pos.begin(), box.pos.end());
  for (size_t i = 0; i < p.size(); ++i) p.id[i] = uint32_t(i);
  bound.count += nbox;
  for (size_t b = 1; b < bc.cd.mk_blocks.size(); ++b) bc.cd.mk_blocks[b].begin += nbox;
  bc.cd.particle_count = p.size();
  *begin = nb;
  *count = nbox;
  return ib;
}

// --floating: the obstacle's particles [begin, begin + count) as a floating body (docs/DESIGN.md
// section 6.6): a block of their own (mk 12, moving) after the walls', a solid of density
// rho_body (the particles' volume dp^3 each), held vertically and in tilt (translationDOF 1 1 0,
// rotationDOF 0 0 1) so that, with no contact between bodies and walls, it slides and turns on
// the floor without sinking through it. For the benchmark's row of floating against fixed.
void make_obstacle_floating(sph::bench::TankCase& bc, size_t begin, size_t count, const Box& ib, double rho_body,
                            double dp) {
  sph::ParticleArrays& p = bc.particles;
  sph::FloatingBody body;
  body.mkbound = 1;
  for (size_t i = begin; i < begin + count; ++i) {
    p.type[i] = uint8_t(sph::ParticleType::Moving);
    p.mk[i] = 12;
    body.center += p.pos[i];
  }
  body.center = body.center / double(count);
  body.mass = rho_body * double(count) * dp * dp * dp;
  const Vec3d e = ib.hi - ib.lo;
  body.inertia[0][0] = body.mass * (e.y * e.y + e.z * e.z) / 12;
  body.inertia[1][1] = body.mass * (e.x * e.x + e.z * e.z) / 12;
  body.inertia[2][2] = body.mass * (e.x * e.x + e.y * e.y) / 12;
  body.translation_dof = {1, 1, 0};
  body.rotation_dof = {0, 0, 1};
  sph::MkBlock& walls = bc.cd.mk_blocks.front();
  walls.count -= count;
  sph::MkBlock b;
  b.mk = 12;
  b.type = sph::ParticleType::Moving;
  b.local = 1;
  b.begin = begin;
  b.count = count;
  b.floating = 0;
  bc.cd.mk_blocks.insert(bc.cd.mk_blocks.begin() + 1, b);
  bc.cd.floatings.assign(1, body);
}

// n = (closest point of the interface) - x for the tank's walls (inner box [0,L]x[0,W], floor
// z = 0, open top) and the obstacle (interface box `ob`, standing on the floor); particles
// deeper than 2h behind the interface, and the floor under the obstacle, keep n = 0 (DBC), as
// gencase leaves them.
Vec3f wall_normal(const Vec3d& x, double length, double width, const Box& ob, double support) {
  const bool in_obstacle = x.x > ob.lo.x && x.x < ob.hi.x && x.y > ob.lo.y && x.y < ob.hi.y && x.z > 0 && x.z < ob.hi.z;
  Vec3d n{};
  if (in_obstacle) {  // the nearest of the five faces met by fluid (not the bottom)
    const double d[5] = {x.x - ob.lo.x, ob.hi.x - x.x, x.y - ob.lo.y, ob.hi.y - x.y, ob.hi.z - x.z};
    const int k = int(std::min_element(d, d + 5) - d);
    const Vec3d dir[5] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, 1}};
    n = dir[k] * d[k];
  } else {
    const Vec3d c{std::clamp(x.x, 0.0, length), std::clamp(x.y, 0.0, width), std::max(x.z, 0.0)};
    // Floor under the obstacle: its closest interface point is covered by the obstacle.
    if (c.x > ob.lo.x && c.x < ob.hi.x && c.y > ob.lo.y && c.y < ob.hi.y && c.z < ob.hi.z) return Vec3f{};
    n = c - x;
  }
  if (norm(n) > support) return Vec3f{};
  return Vec3f(n);
}

}  // namespace

int main(int argc, char** argv) {
  double dp = 0.01, coefh = 1.0, coefsound = 20;
  int layers = 3;
  bool stats = true, warp_stats = false, cluster_stats = false, lockstep_stats = false, list_stats = false;
  double floating_density = 0;
  std::string out;
  CLI::App app{"make_dambreak_case: SPHERIC Test 2 dam break (tank 3.22 x 1 x 1 m, column 1.228 x 1 x 0.55 m, box\n"
               "obstacle) on the dp lattice; writes OUTDIR/dbc and OUTDIR/mdbc (new mDBC, SlipMode 2) and\n"
               "OUTDIR/stats.txt (pair counts per interaction pass)"};
  app.add_option("outdir", out, "output folder (created)")->required();
  app.add_option("--dp", dp, "particle spacing (m); 0.0089, 0.0055, 0.0035 give about 1.4, 5.3, 19 million")
      ->check(CLI::PositiveNumber);
  app.add_option("--coefh", coefh, "h = coefh sqrt(3) dp (DualSPHysics's default 1.0: h = 1.73 dp)")
      ->check(CLI::PositiveNumber);
  app.add_option("--coefsound", coefsound, "c0 = coefsound sqrt(g 0.55)")->check(CLI::PositiveNumber);
  app.add_option("--layers", layers, "wall layers (3 cover 2h = 3.46 dp)")->check(CLI::Range(1, 20));
  app.add_option("--floating", floating_density,
                 "also write OUTDIR/dbc_floating and OUTDIR/mdbc_floating: the obstacle a floating body of this "
                 "density (kg/m^3), held vertically (translationDOF 1 1 0, rotationDOF 0 0 1)")
      ->check(CLI::PositiveNumber);
  app.add_flag("!--no-stats", stats, "skip the neighbour count (stats.txt)");
  app.add_flag("--lockstep-stats", lockstep_stats,
               "also count the DBC pass's plain walk in warp lockstep, cells of 2h and of h (bench/lockstep_stats.h)");
  app.add_flag("--warp-stats", warp_stats,
               "also count the DBC pass's pair-body runs per warp, plain and tiled walk (bench/warp_stats.h; "
               "about as long again as the neighbour count)");
  app.add_flag("--list-stats", list_stats,
               "also count the GPU neighbour lists' entries per particle at skins 0.1, 0.15, 0.2 of 2h "
               "(bench/list_stats.h)");
  app.add_flag("--cluster-stats", cluster_stats,
               "also count the DBC pass as cluster pairs of 8 x 4 particles (bench/cluster_stats.h)");
  CLI11_PARSE(app, argc, argv);
  try {
    sph::bench::TankCaseSpec s;
    s.dim = 3;
    s.dp = dp;
    s.length = dp * std::round(kTankLength / dp);
    s.width = dp * std::round(kTankWidth / dp);
    s.height = kTankHeight;
    s.fluid_length = kColumnLength;
    s.fluid_width = s.width;
    s.fluid_height = kColumnHeight;
    s.layers = layers;
    s.coefh = coefh;
    s.coefsound = coefsound;
    s.cfl = 0.2;
    sph::bench::TankCase bc = sph::bench::build_tank_case(s);
    for (Vec3d& x : bc.particles.pos) x.x = s.length - x.x;  // the column to the far end
    sph::Parameters& par = bc.cd.parameters;
    const double lay = layers * dp;
    par.domain_min.x = -lay - dp;
    par.domain_max.x = s.length + lay + dp;
    bc.cd.point_min = par.domain_min;
    bc.cd.point_max = par.domain_max;
    par.rhop_out_min = 700;
    par.rhop_out_max = 1300;
    size_t box_begin = 0, box_count = 0;
    const Box ob = add_obstacle(bc, dp, &box_begin, &box_count);

    bc.cd.has_normals = false;
    par.boundary = sph::BoundaryMethod::DBC;
    sph::bench::write_tank_case(bc, out, "dbc");

    const double support = 2 * bc.cd.constants.h;
    sph::ParticleArrays& p = bc.particles;
    p.normal.assign(p.size(), Vec3f{});
    size_t with_normal = 0;
    for (size_t i = 0; i < p.size(); ++i) {
      if (p.type[i] == uint8_t(sph::ParticleType::Fluid)) continue;
      p.normal[i] = wall_normal(p.pos[i], s.length, s.width, ob, support);
      with_normal += norm2(p.normal[i]) > 0.f;
    }
    bc.cd.has_normals = true;
    par.boundary = sph::BoundaryMethod::MDBC;
    par.slip_mode = sph::SlipMode::NoSlip;
    sph::bench::write_tank_case(bc, out, "mdbc");
    if (floating_density > 0) {
      sph::bench::TankCase fc = bc;
      make_obstacle_floating(fc, box_begin, box_count, ob, floating_density, dp);
      sph::bench::write_tank_case(fc, out, "mdbc_floating");
      fc.particles.normal.clear();
      fc.cd.has_normals = false;
      fc.cd.parameters.boundary = sph::BoundaryMethod::DBC;
      sph::bench::write_tank_case(fc, out, "dbc_floating");
    }

    const uint64_t fluid = bc.cd.count_of(sph::ParticleType::Fluid);
    std::printf("make_dambreak_case: %s: %zu particles (%llu fluid, %zu boundary, %zu with a normal), dp = %g m, "
                "h = %g m\n",
                out.c_str(), p.size(), (unsigned long long)fluid, p.size() - fluid, with_normal, dp,
                bc.cd.constants.h);
    std::ofstream st(std::filesystem::path(out) / "stats.txt");
    st << "particles " << p.size() << "\nfluid " << fluid << "\nboundary " << p.size() - fluid << "\nwith_normal "
       << with_normal << "\ndp " << dp << "\nh " << bc.cd.constants.h << "\n";
    if (stats) {
      const sph::bench::NeighbourStats ns = sph::bench::count_neighbours(bc.cd, p);
      sph::bench::write_stats(st, ns);
      sph::bench::write_stats(std::cout, ns);
    }
    if (warp_stats) {
      const sph::bench::WarpStats ws = sph::bench::count_warp_bodies(bc.cd, p);
      sph::bench::write_warp_stats(st, ws);
      sph::bench::write_warp_stats(std::cout, ws);
    }
    if (lockstep_stats)
      for (int m : {1, 2}) {
        const sph::bench::LockstepStats ls = sph::bench::count_lockstep(bc.cd, p, m);
        sph::bench::write_lockstep_stats(st, ls);
        sph::bench::write_lockstep_stats(std::cout, ls);
      }
    if (list_stats)
      for (double skin : {0.1, 0.15, 0.2}) {
        const sph::bench::ListStats ls = sph::bench::count_list_entries(bc.cd, p, skin);
        sph::bench::write_list_stats(st, ls);
        sph::bench::write_list_stats(std::cout, ls);
      }
    if (cluster_stats) {
      const sph::bench::ClusterStats cs = sph::bench::count_cluster_pairs(bc.cd, p);
      sph::bench::write_cluster_stats(st, cs);
      sph::bench::write_cluster_stats(std::cout, cs);
    }
    if (!st) sph::fail(out, "/stats.txt: write failed");
  } catch (const sph::Error& e) {
    std::fprintf(stderr, "make_dambreak_case: error: %s\n", e.what());
    return 1;
  }
  return 0;
}

#include "gencase/simulation_domain.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "common/error.h"

namespace sph::gen {

namespace {

constexpr const char* kAxis = "xyz";

bool is_periodic(const Parameters& p, int a) { return (a == 0 && p.periodic_x) || (a == 1 && p.periodic_y); }

// Lengths in messages: enough digits to be copied into the case XML.
std::string len(double v) {
  std::ostringstream os;
  os << std::setprecision(10) << v;
  return os.str();
}

std::string point(const Vec3d& v) {
  std::ostringstream os;
  os << std::setprecision(10) << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return os.str();
}

double resolve(const DomainBound& b, double lo, double hi, bool is_max) {
  if (!b.is_default) return b.value;
  const double base = is_max ? hi : lo;
  return base + (b.percent ? b.value / 100.0 * (hi - lo) : b.value);
}

// The image of a particle across the seam of periodic axis a is the particle + this.
Vec3d seam_shift(const Parameters& p, int a) {
  const double L = p.domain_max[a] - p.domain_min[a];
  return a == 0 ? Vec3d{L, -p.periodic_x_inc.y, -p.periodic_x_inc.z} : Vec3d{-p.periodic_y_inc.x, L, -p.periodic_y_inc.z};
}

struct Coincident {
  uint64_t count = 0;
  Vec3d particle{}, other{};  // the first pair found: particle ~ other + shift, the image of other
};

// Particles closer than dp/2 to the image other + shift of another particle. Every particle sits
// on a lattice node and nodes are dp apart, so the only candidate for `other` is the node
// nearest to particle - shift; only nodes whose shifted position can land on the lattice are
// visited (a column or a row per seam when the period is right).
Coincident coincident_images(const Lattice& lat, const Vec3d& shift) {
  Coincident c;
  const double dp = lat.dp;
  const Vec3d half{0.5 * dp, 0.5 * dp, 0.5 * dp};
  const Bounds reach{lat.pos(0, 0, 0) + shift - half, lat.pos(lat.n[0] - 1, lat.n[1] - 1, lat.n[2] - 1) + shift + half};
  int lo[3], hi[3];
  lat.range(reach, lo, hi);
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int i = lo[0]; i <= hi[0]; ++i) {
        if (!lat.tag[lat.index(i, j, k)]) continue;
        const Vec3d q = lat.pos(i, j, k), back = q - shift;
        int oi, oj, ok;
        if (!lat.nearest(back, &oi, &oj, &ok) || !lat.tag[lat.index(oi, oj, ok)]) continue;
        if (norm(lat.pos(oi, oj, ok) - back) >= 0.5 * dp) continue;
        if (c.count++ == 0) c.particle = q, c.other = lat.pos(oi, oj, ok);
      }
  return c;
}

// What to set so that the period of axis a is the particles' extent + dp.
std::string period_advice(const Lattice& lat, const Parameters& p, const Bounds& extent, int a) {
  const double dp = lat.dp, want = extent.hi[a] - extent.lo[a] + dp;
  const std::string x(1, kAxis[a]);
  return "set simulationdomain posmax." + x + " to " + len(p.domain_min[a] + want) + " (posmin." + x +
         " + the particles' extent + dp: a period of " + len(want) + " = " + len(std::round(want / dp)) +
         " dp), or leave posmin." + x + " and posmax." + x + " at default (" + len(extent.lo[a] - 0.5 * dp) + " .. " +
         len(extent.hi[a] + 0.5 * dp) + ": the particles' extent + dp/2 on each side)";
}

}  // namespace

void resolve_simulation_domain(const GenCase& gc, const Bounds& extent, Parameters& p) {
  for (int a = 0; a < 3; ++a) {
    // DualSPHysics's map limits are the particles' extent with a border of Dp/2 on a periodic
    // axis (JSphCpuSingle::LoadCaseParticles -> JPartsLoad4::CalculeLimits): the period is then
    // a whole number of dp and the last column lies dp from the image of the first.
    const double pad = is_periodic(p, a) ? 0.5 * gc.lat.dp : 0.0;
    const double lo = extent.lo[a] - pad, hi = extent.hi[a] + pad;
    p.domain_min[a] = resolve(gc.dom_min[a], lo, hi, false);
    p.domain_max[a] = resolve(gc.dom_max[a], lo, hi, true);
    if (p.domain_max[a] < p.domain_min[a])
      fail(gc.dom_max[a].where.empty() ? gc.path : gc.dom_max[a].where, ": simulationdomain posmax.", kAxis[a], " (",
           p.domain_max[a], ") is below posmin (", p.domain_min[a], ")");
  }
}

void check_periodic_seams(GenCase& gc, const Parameters& p, const Bounds& extent) {
  const Lattice& lat = gc.lat;
  const double dp = lat.dp, tol = 1e-6 * dp;
  for (int a = 0; a < 2; ++a) {
    if (!is_periodic(p, a)) continue;
    const char x = kAxis[a];
    const std::string where = gc.dom_max[a].where.empty() ? gc.path : gc.dom_max[a].where;
    const std::string advice = period_advice(lat, p, extent, a);
    const double L = p.domain_max[a] - p.domain_min[a];
    if (extent.lo[a] < p.domain_min[a] - tol || extent.hi[a] > p.domain_max[a] + tol)
      fail(where, ": periodic axis ", x, ": the particles reach ", x, " = ", len(extent.lo[a]), " .. ",
           len(extent.hi[a]), ", outside the simulation domain ", len(p.domain_min[a]), " .. ", len(p.domain_max[a]),
           " (on a periodic axis every particle must lie in the period); ", advice);
    const Coincident c = coincident_images(lat, seam_shift(p, a));
    if (c.count > 0)
      fail(where, ": periodic axis ", x, ": ", c.count, " particles lie closer than dp/2 to the image of another ",
           "across the seam (period ", len(L), " = ", len(L / dp), " dp), e.g. ", point(c.particle), " and ",
           point(c.other + seam_shift(p, a)), ", the image of ", point(c.other), "; ", advice);
    const double n = L / dp;
    if (std::abs(n - std::round(n)) > 1e-6)
      gc.warnings.push_back(where + ": periodic axis " + x + ": the period " + len(L) + " is " + len(n) +
                            " dp, not a whole number: the lattice does not tile it and the particles across the seam "
                            "are not dp apart; " + advice);
  }
  if (p.periodic_x && p.periodic_y) {
    for (double sign : {1.0, -1.0}) {
      const Coincident c = coincident_images(lat, seam_shift(p, 0) + seam_shift(p, 1) * sign);
      if (c.count > 0)
        fail(gc.path, ": periodic axes x and y: ", c.count, " particles lie closer than dp/2 to the image of another ",
             "across the corner where the x and y seams meet, e.g. ", point(c.particle), " and the image of ",
             point(c.other), " across both; x: ", period_advice(lat, p, extent, 0), "; y: ", period_advice(lat, p, extent, 1));
    }
  }
}

}  // namespace sph::gen

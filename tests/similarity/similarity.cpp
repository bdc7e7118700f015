#include "similarity.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>

#include "common/error.h"
#include "gencase/case_model.h"
#include "gencase/generate.h"
#include "scale_xml.h"
#include "solver/run/output.h"
#include "solver/run/simulation.h"

namespace sph::test {

namespace fs = std::filesystem;

const std::vector<WallModel>& wall_models() {
  static const std::vector<WallModel> m = {{"dbc", "1", "1"}, {"mdbc1", "2", "1"}, {"mdbc2", "2", "2"}};
  return m;
}

namespace {

// The arrays reordered by id (the solver may reorder particles; gencase's ids are 0..n-1).
ParticleArrays by_id(const ParticleArrays& p) {
  std::vector<size_t> k(p.size());
  std::iota(k.begin(), k.end(), size_t(0));
  std::sort(k.begin(), k.end(), [&](size_t a, size_t b) { return p.id[a] < p.id[b]; });
  ParticleArrays q;
  q.resize(p.size(), !p.normal.empty());
  for (size_t i = 0; i < k.size(); ++i) {
    q.id[i] = p.id[k[i]];
    q.pos[i] = p.pos[k[i]];
    q.vel[i] = p.vel[k[i]];
    q.rho[i] = p.rho[k[i]];
    q.type[i] = p.type[k[i]];
    q.mk[i] = p.mk[k[i]];
    if (!p.normal.empty()) q.normal[i] = p.normal[k[i]];
  }
  return q;
}

// dt of every step from runlog.csv's time column (17 digits; the dt column has 9, whose
// quantisation, ~6e-9 relative, would hide the rounding differences measured here).
std::vector<double> runlog_dt(const std::string& out_dir, double t0) {
  std::ifstream in(out_dir + "/runlog.csv");
  if (!in) fail("no runlog.csv in ", out_dir);
  std::string line;
  std::getline(in, line);  // header: step,time,dt,...
  std::vector<double> dt;
  double prev = t0;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string step, time;
    std::getline(ss, step, ',');
    std::getline(ss, time, ',');
    const double t = std::stod(time);
    dt.push_back(t - prev);
    prev = t;
  }
  return dt;
}

}  // namespace

ScaledRun prepare_scaled(const std::string& case_name, const WallModel& m, double s, const std::string& dir) {
  ScaledRun r;
  r.case_name = case_name;
  r.model = m.name;
  r.s = s;
  fs::create_directories(dir + "/case");
  const std::string def = dir + "/case/" + case_name + "_Def.xml";
  scale_case_xml(std::string(SPH_SIMILARITY_DATA) + "/" + case_name + ".xml", def, s,
                 {{"Boundary", m.boundary}, {"SlipMode", m.slip}});
  // gencase in-process, as the gencase program does (gencase/main.cpp).
  gen::GenCase gc = gen::load_case(def, std::nullopt);
  gen::Generated g = gen::generate(gc, case_name);
  if (g.with_normals && g.normals.missing_next_to_fluid() > 0)
    fail(def, ": ", g.normals.missing_next_to_fluid(), " wall particles next to the fluid have no normal");
  write_particle_file(dir + "/case/" + case_name + ".bin", g.file);
  write_case_xml(dir + "/case/" + case_name + ".xml", g.cd);
  r.cd = g.cd;
  r.initial.info = g.file.info;
  r.initial.particles = by_id(g.file.particles);
  for (const Vec3f& n : r.initial.particles.normal) r.normals += (n.x != 0 || n.y != 0 || n.z != 0);
  return r;
}

void solve_scaled(ScaledRun& r, uint64_t steps, const std::string& dir) {
  RunOptions o;
  o.case_path = dir + "/case/" + r.case_name;
  o.out_dir = dir + "/out";
  o.device = "cpu";
  o.threads = 1;
  o.quiet = true;
  o.max_steps = steps;  // TimeMax and TimeOut of the templates lie beyond the run
  const RunSummary sum = run_simulation(o);
  r.steps = sum.steps;
  r.excluded = sum.excluded;
  r.last = read_particle_file(snapshot_path(o.out_dir, sum.last_part));
  r.last.particles = by_id(r.last.particles);
  r.dt = runlog_dt(o.out_dir, r.initial.info.time);
}

Similarity compare(const ScaledRun& a, const ScaledRun& b, double U) {
  Similarity d;
  const ParticleArrays &pa = a.last.particles, &pb = b.last.particles;
  const ParticleArrays &ia = a.initial.particles, &ib = b.initial.particles;
  d.same_particles = pa.size() == pb.size() && ia.size() == ib.size() && pa.size() == ia.size() &&
                     pa.id == pb.id && pa.type == pb.type && pa.mk == pb.mk && ia.id == ib.id &&
                     ia.type == ib.type && ia.mk == ib.mk;
  if (!d.same_particles) return d;
  const double dp = a.cd.constants.dp / a.s, c0 = a.cd.constants.c0, rho0 = a.cd.constants.rho0;
  // Periodic x: the same particle may sit either side of the seam in the two runs.
  const double period = a.cd.parameters.periodic_x
                            ? (a.cd.parameters.domain_max.x - a.cd.parameters.domain_min.x) / a.s
                            : 0.0;
  auto pos_diff = [&](const Vec3d& xa, const Vec3d& xb) {
    Vec3d e = xb / b.s - xa / a.s;
    if (period > 0) e.x -= period * std::round(e.x / period);
    return norm(e) / dp;
  };
  for (size_t i = 0; i < pa.size(); ++i) {
    d.pos_dp = std::max(d.pos_dp, pos_diff(pa.pos[i], pb.pos[i]));
    d.init_pos_dp = std::max(d.init_pos_dp, pos_diff(ia.pos[i], ib.pos[i]));
    const double dv = norm(Vec3d(pb.vel[i]) - Vec3d(pa.vel[i]));
    d.vel_c0 = std::max(d.vel_c0, dv / c0);
    d.vel_u = std::max(d.vel_u, dv / U);
    if (pa.type[i] == uint8_t(ParticleType::Fluid)) d.vmax_u = std::max(d.vmax_u, norm(Vec3d(pa.vel[i])) / U);
    d.x_max_dp = std::max(d.x_max_dp, norm(ia.pos[i] / a.s) / dp);
    if (!ia.normal.empty()) d.n_max_dp = std::max(d.n_max_dp, norm(Vec3d(ia.normal[i]) / a.s) / dp);
    d.rho = std::max(d.rho, std::fabs(double(pb.rho[i]) - double(pa.rho[i])) / rho0);
    d.init_rho = std::max(d.init_rho, std::fabs(double(ib.rho[i]) - double(ia.rho[i])) / rho0);
    if (!ia.normal.empty() && !ib.normal.empty())
      d.init_normal_dp = std::max(d.init_normal_dp, norm(Vec3d(ib.normal[i]) / b.s - Vec3d(ia.normal[i]) / a.s) / dp);
  }
  if (ia.normal.empty() != ib.normal.empty()) d.init_normal_dp = HUGE_VAL;
  const size_t n = std::min(a.dt.size(), b.dt.size());
  for (size_t k = 0; k < n; ++k)
    d.dt_rel = std::max(d.dt_rel, std::fabs(b.dt[k] / b.s - a.dt[k] / a.s) / (a.dt[k] / a.s));
  if (a.dt.size() != b.dt.size()) d.dt_rel = HUGE_VAL;
  const double ta = a.last.info.time / a.s, tb = b.last.info.time / b.s;
  d.time_rel = std::fabs(tb - ta) / ta;
  d.c0_rel = std::fabs(b.cd.constants.c0 - c0) / c0;
  d.h_rel = std::fabs(b.cd.constants.h / b.s - a.cd.constants.h / a.s) / (a.cd.constants.h / a.s);
  return d;
}

}  // namespace sph::test

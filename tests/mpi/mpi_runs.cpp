#include "mpi_runs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <string>

#include "solver/mpi/particle_record.h"

namespace sph::mpi_test {

namespace fs = std::filesystem;

const std::string& solve_exe() {
  static const std::string exe = [] {
    std::error_code ec;
    const fs::path beside = fs::read_symlink("/proc/self/exe", ec).parent_path() / "solve";
    return !ec && fs::exists(beside) ? beside.string() : std::string(SPH_SOLVE_EXE);
  }();
  return exe;
}

const std::string& mpiexec() {
  static const std::string exe = std::getenv("SPH_MPIEXEC") ? std::getenv("SPH_MPIEXEC") : SPH_MPIEXEC;
  return exe;
}

Difference compare(const ParticleArrays& a, const ParticleArrays& b) {
  Difference d;
  std::map<uint32_t, size_t> at;
  for (size_t i = 0; i < b.size(); ++i) at[b.id[i]] = i;
  d.same_ids = a.size() == b.size() && at.size() == b.size();
  for (size_t i = 0; i < a.size(); ++i) {
    const auto it = at.find(a.id[i]);
    if (it == at.end()) {
      d.same_ids = false;
      continue;
    }
    const size_t j = it->second;
    d.dx = std::max(d.dx, norm(a.pos[i] - b.pos[j]));
    d.dv = std::max(d.dv, double(norm(a.vel[i] - b.vel[j])));
    d.drho = std::max(d.drho, double(std::fabs(a.rho[i] - b.rho[j])));
  }
  return d;
}

std::string work(const std::string& name) {
  const fs::path dir = fs::path(SPH_MPI_WORK) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

std::string last_part_path(const std::string& out) {
  std::string last;
  for (const auto& e : fs::directory_iterator(out))
    if (e.path().filename().string().rfind("Part_", 0) == 0) last = std::max(last, e.path().string());
  if (last.empty()) ADD_FAILURE() << out << ": no snapshot";
  return last;
}

ParticleFile last_part(const std::string& out) {
  const std::string last = last_part_path(out);
  return last.empty() ? ParticleFile{} : read_particle_file(last);
}

std::string summary_line(const std::string& out, const std::string& prefix) {
  std::ifstream log(out + ".log");
  std::string found;
  for (std::string line; std::getline(log, line);)
    if (const size_t at = line.find(prefix); at != std::string::npos) found = line.substr(at);
  if (found.empty()) ADD_FAILURE() << out << ".log: no line '" << prefix << "...'";
  return found;
}

int solve(const std::string& case_path, const std::string& out, int ranks, const std::string& extra,
          const std::string& device, int steps, bool quiet) {
  std::string cmd = ranks == 1 ? std::string()
                               : mpiexec() + " --oversubscribe -np " + std::to_string(ranks) + " ";
  cmd += solve_exe() + " " + case_path + " " + out + " " + device + (quiet ? " --quiet" : "") + " --steps " +
         std::to_string(steps) + " " + extra + " > " + out + ".log 2>&1";
  return std::system(cmd.c_str());
}


std::string make_case(const std::string& dir, bench::TankCaseSpec s, const CaseOptions& o, bool reversed) {
  bench::TankCase c = bench::build_tank_case(s);
  if (o.verlet) c.cd.parameters.step_algorithm = StepAlgorithm::Verlet;
  c.cd.parameters.shifting = o.shifting;
  if (o.rhop_out_min > 0) c.cd.parameters.rhop_out_min = o.rhop_out_min;
  c.cd.parameters.periodic_x_inc.z = o.periodic_x_inc_z;
  ParticleArrays& p = c.particles;
  if (o.mdbc) bench::use_new_mdbc(c, s);
  if (reversed) {
    const mpi::RecordLayout layout = mpi::layout_of(p);
    ParticleArrays r = mpi::empty_arrays(layout, p.size());
    for (size_t k = p.size(); k-- > 0;) mpi::append(r, mpi::pack(p, k), layout);
    p = std::move(r);
  }
  return bench::write_tank_case(c, dir, reversed ? "reversed" : "case");
}

bench::TankCaseSpec tank3d() {
  return {.dim = 3, .dp = 0.025, .length = 0.6, .width = 0.15, .height = 0.35, .fluid_length = 0.2,
          .fluid_width = 0.15, .fluid_height = 0.3, .layers = 2};
}

bench::TankCaseSpec tank2d(double fluid_length) {
  return {.dim = 2, .dp = 0.02, .length = 1.0, .height = 0.6, .fluid_length = fluid_length, .fluid_height = 0.5};
}

std::pair<ParticleFile, ParticleFile> expect_ranks_match(const std::string& name, const bench::TankCaseSpec& s,
                                                         const CaseOptions& o, const std::vector<int>& rank_counts,
                                                         const std::string& extra_for,
                                                         const std::vector<std::string>& extras,
                                                         const std::string& device) {
  const std::string dir = work(name);
  const std::string plain = make_case(dir, s, o, false), reversed = make_case(dir, s, o, true);
  EXPECT_EQ(solve(plain, dir + "/np1", 1, extra_for, device), 0) << dir << "/np1.log";
  EXPECT_EQ(solve(reversed, dir + "/rev", 1, extra_for, device), 0) << dir << "/rev.log";
  const ParticleFile one = last_part(dir + "/np1"), rev = last_part(dir + "/rev");
  const ParticleFile initial = read_particle_file(plain + ".bin");
  EXPECT_EQ(one.info.step, uint64_t(kSteps));
  const Difference order = compare(rev.particles, one.particles);
  EXPECT_TRUE(order.same_ids);
  std::printf("%s: reordered file on 1 rank: max |dx| = %.3g m (%.3g dp), |dv| = %.3g m/s, |drho| = %.3g kg/m^3, "
              "t - t_1 = %.3g s\n",
              name.c_str(), order.dx, order.dx / s.dp, order.dv, order.drho, rev.info.time - one.info.time);
  for (size_t k = 0; k < rank_counts.size(); ++k) {
    const int n = rank_counts[k];
    const std::string out = dir + "/np" + std::to_string(n) + (extras.empty() ? "" : "_" + std::to_string(k));
    EXPECT_EQ(solve(plain, out, n, extras.empty() ? extra_for : extras[k], device), 0) << out << ".log";
    const ParticleFile many = last_part(out);
    EXPECT_EQ(many.info.step, uint64_t(kSteps));
    // dt is chosen from the reductions of every rank (Allreduce): it follows the same rounding.
    const double dt_order = std::fabs(rev.info.time - one.info.time);
    EXPECT_LE(std::fabs(many.info.time - one.info.time), kOrderFactor * dt_order + 1e-15 * one.info.time);
    const Difference d = compare(many.particles, one.particles);
    EXPECT_TRUE(d.same_ids) << n << " ranks: ids or count not conserved";
    // One rank's format: the same optional fields (normals, BoundMode, Verlet's state, pressure).
    const ParticleArrays &pm = many.particles, &p1 = one.particles;
    EXPECT_EQ(pm.normal.size(), p1.normal.size());
    EXPECT_EQ(pm.boundmode.size(), p1.boundmode.size());
    EXPECT_EQ(pm.vel_prev.size(), p1.vel_prev.size());
    EXPECT_EQ(pm.press.size(), p1.press.size());
    EXPECT_EQ(many.info.excluded, one.info.excluded);
    EXPECT_EQ(many.particles.size() + many.info.excluded, initial.particles.size());
    std::printf("%s: %d ranks: max |dx| = %.3g m (%.3g dp; %.2f of the reordering's), |dv| = %.3g m/s, |drho| = "
                "%.3g kg/m^3, t - t_1 = %.3g s\n",
                name.c_str(), n, d.dx, d.dx / s.dp, order.dx > 0 ? d.dx / order.dx : 0.0, d.dv, d.drho,
                many.info.time - one.info.time);
    expect_within_order(d, order, s.dp, std::to_string(n) + " ranks");
  }
  return {initial, one};
}

void expect_within_order(const Difference& d, const Difference& order, double dp, const std::string& what) {
  EXPECT_LE(d.dx, kOrderFactor * order.dx + kFloorDp * dp) << what;
  // The same rule for velocities and densities (boundary densities included: where a wall's
  // ghost-node sums miss fluid, they show it first).
  EXPECT_LE(d.dv, kOrderFactor * order.dv + kFloorDp * dp) << what;
  EXPECT_LE(d.drho, kOrderFactor * order.drho + 1e-9 * 1000) << what;
}

const std::string& mpi_launch_failure() {
  static const std::string failure = [] {
    const std::string log = work("launch_probe") + "/probe.log";
    const std::string cmd = mpiexec() + " --oversubscribe -np 2 true > " + log + " 2>&1";
    if (std::system(cmd.c_str()) == 0) return std::string();
    std::ifstream in(log);
    return "mpirun cannot start 2 processes here: " + std::string(std::istreambuf_iterator<char>(in), {});
  }();
  return failure;
}

Exchanges exchanges_of(const std::string& out) {
  const std::string line = summary_line(out, "solve: exchanges: ");
  Exchanges e;
  e.found = std::sscanf(line.c_str(), "solve: exchanges: %llu incremental, %llu full (%llu rebalancing); %llu "
                                      "particles migrated; %llu steps kept the halo lists",
                        &e.incremental, &e.full, &e.rebalancing, &e.migrated, &e.kept) == 5;
  if (!e.found) ADD_FAILURE() << out << ".log: cannot read '" << line << "'";
  // Where the time went: the two parts of the steps' exchanges lie inside it (each figure printed
  // to 0.1 ms, hence the 0.2 ms of rounding).
  const std::string times = summary_line(out, "solve: exchange time ");
  double exchange = -1, backend = -1, all_to_all = -1, id_map = -1, refresh = -1, counts = -1, gathers = -1;
  const int read = std::sscanf(times.c_str(),
                               "solve: exchange time (means over the ranks): %lf s in the steps' exchanges (%lf s of "
                               "it in the backend's calls, %lf s in the all-to-alls), %lf s rebuilding the id map, "
                               "%lf s in the halo refreshes, %lf s in counts and drift checks, %lf s gathering",
                               &exchange, &backend, &all_to_all, &id_map, &refresh, &counts, &gathers);
  if (read != 7) {
    ADD_FAILURE() << out << ".log: cannot read '" << times << "'";
  } else {
    for (double t : {exchange, backend, all_to_all, id_map, refresh, counts, gathers}) EXPECT_GE(t, 0) << times;
    EXPECT_LE(backend + all_to_all, exchange + 2e-4) << times;
  }
  return e;
}

ExchangeRuns in_place_and_full(const std::string& name, const bench::TankCaseSpec& s, const CaseOptions& o, int ranks,
                               const std::string& extra, const std::string& device, double cut) {
  const std::string dir = work(name);
  const std::string plain = make_case(dir, s, o, false), reversed = make_case(dir, s, o, true);
  EXPECT_EQ(solve(plain, dir + "/np1", 1, "", device), 0);
  EXPECT_EQ(solve(reversed, dir + "/rev", 1, "", device), 0);
  const std::string in_place = dir + "/in_place", full = dir + "/full";
  EXPECT_EQ(solve(plain, in_place, ranks, extra, device, kSteps, false), 0) << in_place << ".log";
  EXPECT_EQ(solve(plain, full, ranks, extra + " --mpi-full-exchange", device, kSteps, false), 0) << full << ".log";
  const ParticleFile one = last_part(dir + "/np1"), rev = last_part(dir + "/rev");
  const ParticleFile a = last_part(in_place), b = last_part(full);
  const Difference order = compare(rev.particles, one.particles);
  const Difference d_in_place = compare(a.particles, one.particles), d_full = compare(b.particles, one.particles);
  const Difference d_paths = compare(a.particles, b.particles);
  EXPECT_TRUE(d_in_place.same_ids && d_full.same_ids && d_paths.same_ids);
  std::printf("%s: %d ranks %s: max |dx| in place - 1 rank %.3g m, full - 1 rank %.3g m, in place - full %.3g m "
              "(%.2f, %.2f, %.2f of the reordering's %.3g m)\n",
              name.c_str(), ranks, extra.c_str(), d_in_place.dx, d_full.dx, d_paths.dx, d_in_place.dx / order.dx,
              d_full.dx / order.dx, d_paths.dx / order.dx, order.dx);
  expect_within_order(d_in_place, order, s.dp, "in place against 1 rank");
  expect_within_order(d_full, order, s.dp, "full exchange against 1 rank");
  expect_within_order(d_paths, order, s.dp, "in place against the full exchange");
  const ParticleFile initial = read_particle_file(plain + ".bin");
  std::map<uint32_t, double> z0;
  for (size_t i = 0; i < initial.particles.size(); ++i) z0[initial.particles.id[i]] = initial.particles.pos[i].z;
  size_t crossed = 0;
  for (size_t i = 0; i < one.particles.size(); ++i)
    crossed += (z0[one.particles.id[i]] < cut) != (one.particles.pos[i].z < cut);
  return {exchanges_of(in_place), exchanges_of(full), crossed, d_paths};
}


void expect_in_place_equals_full_at_cut(const std::string& name, const std::string& device) {
  const double cut = 0.489;
  const auto [in_place, full, crossed, paths] =
      in_place_and_full(name, tank2d(0.4), {}, 2, "--slab-cuts 0.489 --mpi-exchange-every-step", device, cut);
  EXPECT_EQ(paths.dx, 0.0);
  EXPECT_EQ(paths.dv, 0.0);
  EXPECT_EQ(paths.drho, 0.0);
  EXPECT_EQ(in_place.incremental, unsigned(kSteps));
  EXPECT_EQ(in_place.full, 0u);
  EXPECT_EQ(full.incremental, 0u);
  EXPECT_EQ(full.full, unsigned(kSteps));
  EXPECT_EQ(in_place.rebalancing + full.rebalancing, 0u);
  std::printf("%s: %zu particles crossed z = %g m on 1 rank; migrated: %llu in place, %llu full\n", name.c_str(),
              crossed, cut, in_place.migrated, full.migrated);
  EXPECT_GT(crossed, 0u);
  EXPECT_GE(in_place.migrated, crossed);
  EXPECT_GE(full.migrated, crossed);
}

void expect_full_only_when_rebalancing(const std::string& name, const bench::TankCaseSpec& s, const CaseOptions& o,
                                       int ranks, const std::string& device) {
  // Every step exchanges (with the halo lists kept no particle changes ranks in these 200 steps).
  const auto [in_place, full, crossed, paths] = in_place_and_full(name, s, o, ranks, "--mpi-exchange-every-step", device);
  EXPECT_GE(in_place.rebalancing, 1u);
  EXPECT_EQ(in_place.full, in_place.rebalancing);
  EXPECT_EQ(in_place.incremental + in_place.full, unsigned(kSteps));
  EXPECT_EQ(in_place.kept, 0u);
  EXPECT_EQ(full.full, unsigned(kSteps));
  EXPECT_EQ(full.kept, 0u);
  EXPECT_GE(full.rebalancing, 1u);
  std::printf("%s: in place %llu incremental, %llu full (%llu rebalancing), %llu kept, %llu migrated; full "
              "path %llu rebalancing, %llu migrated\n",
              name.c_str(), in_place.incremental, in_place.full, in_place.rebalancing, in_place.kept,
              in_place.migrated, full.rebalancing, full.migrated);
}

}  // namespace sph::mpi_test

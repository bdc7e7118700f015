#pragma once
// The similarity runs (issue 28 item 5): a case template of data/ scaled by s (scale_xml.h),
// gencase in-process on the scaled XML, `solve` in-process (CPU, one thread) for a fixed number
// of steps, and the dimensionless comparison of two runs particle by particle (by id).
#include <cstdint>
#include <string>
#include <vector>

#include "common/case_description.h"
#include "common/particle_file.h"

namespace sph::test {

// The wall models compared: DBC (Boundary 1), mDBC SlipMode 1 (original), new mDBC (SlipMode 2).
struct WallModel {
  const char* name;      // dbc, mdbc1, mdbc2
  const char* boundary;  // the XML's Boundary
  const char* slip;      // the XML's SlipMode
};
const std::vector<WallModel>& wall_models();

struct ScaledRun {
  std::string case_name, model;
  double s = 1;
  CaseDescription cd;          // the resolved case gencase wrote (scaled)
  ParticleFile initial, last;  // gencase's particles and the last snapshot, both sorted by id
  std::vector<double> dt;      // dt of every step (runlog.csv, 9 digits)
  uint64_t steps = 0, excluded = 0;
  uint64_t normals = 0;        // boundary particles with a normal
};

// Scales data/CASE.xml by s with the wall model's Boundary/SlipMode, runs gencase into
// DIR/case and solve into DIR/out for `steps` steps. The gencase stage only: prepare_scaled;
// then solve_scaled (thread-safe: the solve stages of several runs may go in parallel).
ScaledRun prepare_scaled(const std::string& case_name, const WallModel& m, double s, const std::string& dir);
void solve_scaled(ScaledRun& r, uint64_t steps, const std::string& dir);

// Dimensionless differences of run b against the reference a (both of one case and model).
struct Similarity {
  double pos_dp = 0;      // max |x_b / s_b - x_a / s_a| / (dp_a / s_a), all particles (periodic: wrapped)
  double init_pos_dp = 0; // the same for gencase's particles
  double init_normal_dp = 0;  // max |n_b / s_b - n_a / s_a| / (dp_a / s_a)
  double vel_c0 = 0;      // max |v_b - v_a| / c0
  double vel_u = 0;       // max |v_b - v_a| / U (the case's velocity scale)
  double rho = 0;         // max |rho_b - rho_a| / rho0
  double init_rho = 0;    // the same for gencase's densities
  double dt_rel = 0;      // max over the steps |dt_b / s_b - dt_a / s_a| / (dt_a / s_a)
  double time_rel = 0;    // |t_b / s_b - t_a / s_a| / (t_a / s_a) at the end (double)
  double c0_rel = 0, h_rel = 0;  // |c0_b - c0_a| / c0_a, |h_b / s_b - h_a / s_a| / (h_a / s_a)
  double vmax_u = 0;      // max |v_a| / U over the fluid: how far the flow got
  double x_max_dp = 0;    // max |x_a| / dp_a over gencase's particles (their rounding scale)
  double n_max_dp = 0;    // max |n_a| / dp_a over gencase's normals
  bool same_particles = false;   // same count, ids, types and mk
};
// U: the case's velocity scale (m/s, the same at every s).
Similarity compare(const ScaledRun& a, const ScaledRun& b, double U);

}  // namespace sph::test

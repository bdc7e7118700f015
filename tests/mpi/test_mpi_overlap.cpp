// The halo refresh overlapped with the interaction on several MPI ranks (issue 27, docs/DESIGN.md
// section 7.8): a refresh that precedes an interaction stays in flight while the rank's backend
// computes the owned particles no halo copy can reach (the interior), then the rest. Every
// particle's pair sums are those of the unsplit pass, in the same order, and the reductions are
// maxima over both parts, so the run must be bitwise the one with --mpi-no-overlap (every refresh
// finished before the next pass): the last snapshots are compared byte for byte. The summary line
// "halo refreshes: N a rank, B before an interaction, D deferred into it (S % of the owned
// particles computed meanwhile); ..." says which refreshes were deferred: on the CPU those after
// the new mDBC's correction (it corrects in both stages: wall_corrects), not the one before the
// corrector's re-sort (refresh_neighbours reads the halo's positions).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

#include "mpi_runs.h"

namespace sph {
namespace {

using namespace mpi_test;

using MpiOverlap = CpuRanksTest;

struct Refreshes {
  unsigned long long refreshes = 0, before_interaction = 0, deferred = 0;
  unsigned long long kept = 0;  // steps that kept the halo lists: one refresh more each, before the sort
  double interior_percent = 0, wait = 0;  // wait: for those before an interaction
};

Refreshes refreshes_of(const std::string& out) {
  const std::string line = summary_line(out, "solve: halo refreshes: ");
  Refreshes r;
  const int read = std::sscanf(line.c_str(),
                               "solve: halo refreshes: %llu a rank, %llu before an interaction, %llu deferred into it "
                               "(%lf %% of the owned particles computed meanwhile); waits (means over the ranks): "
                               "%lf s",
                               &r.refreshes, &r.before_interaction, &r.deferred, &r.interior_percent, &r.wait);
  if (read != 5) ADD_FAILURE() << out << ".log: cannot read '" << line << "'";
  r.kept = exchanges_of(out).kept;
  return r;
}

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// `case_path` on `ranks` ranks with `extra`, deferred (the default) and with --mpi-no-overlap: the
// last snapshots byte for byte equal; returns the two runs' refreshes.
std::pair<Refreshes, Refreshes> expect_overlap_bitwise(const std::string& case_path, const std::string& dir, int ranks,
                                                       const std::string& extra) {
  const std::string tag = std::to_string(ranks) + (extra.empty() ? "" : "_cuts");
  const std::string deferred = dir + "/deferred_" + tag, blocking = dir + "/blocking_" + tag;
  EXPECT_EQ(solve(case_path, deferred, ranks, extra, kCpuRun, kSteps, false), 0) << deferred << ".log";
  EXPECT_EQ(solve(case_path, blocking, ranks, extra + " --mpi-no-overlap", kCpuRun, kSteps, false), 0)
      << blocking << ".log";
  const std::string a = last_part_path(deferred), b = last_part_path(blocking);
  EXPECT_EQ(a.substr(deferred.size()), b.substr(blocking.size()));  // the same snapshot
  const Difference d = compare(last_part(deferred).particles, last_part(blocking).particles);
  EXPECT_TRUE(d.same_ids);
  EXPECT_TRUE(bytes_of(a) == bytes_of(b)) << a << " and " << b << " differ: max |dx| " << d.dx << " m, |dv| " << d.dv
                                          << " m/s, |drho| " << d.drho << " kg/m^3";
  const Refreshes on = refreshes_of(deferred), off = refreshes_of(blocking);
  std::printf("%s: %d ranks %s: deferred - blocking: max |dx| %.3g m, |dv| %.3g m/s, |drho| %.3g kg/m^3; %llu "
              "refreshes, %llu deferred, %.1f %% interior; waits for those before an interaction %.4f s deferred, "
              "%.4f s blocking\n",
              dir.c_str(), ranks, extra.c_str(), d.dx, d.dv, d.drho, on.refreshes, on.deferred, on.interior_percent,
              on.wait, off.wait);
  return {on, off};
}

// The 2D dam break with the new mDBC: 3 refreshes a step (after each stage's correction and before
// the corrector's re-sort), 2 of them deferred; on 2 and 4 balanced ranks (the 4-rank run
// rebalances, i.e. exchanges in full once) and on 2 ranks cut at the floor's face, z = 0 (rank 0
// then holds the floor's particles only, none farther than 2h + h/4 from its face: no interior).
TEST_F(MpiOverlap, DeferredRefreshIsBitwiseTheBlockingOne) {
  const std::string dir = work("overlap_2d_mdbc");
  const std::string plain = make_case(dir, tank2d(0.4), {.mdbc = true}, false);
  for (const auto& [ranks, extra] : {std::pair{2, ""}, std::pair{4, ""}, std::pair{2, "--slab-cuts 0"}}) {
    const auto [on, off] = expect_overlap_bitwise(plain, dir, ranks, extra);
    EXPECT_EQ(on.refreshes, 3u * kSteps + on.kept);
    EXPECT_EQ(on.before_interaction, 2u * kSteps);
    EXPECT_EQ(on.deferred, 2u * kSteps);
    EXPECT_EQ(off.kept, on.kept);
    EXPECT_EQ(off.refreshes, 3u * kSteps + off.kept);
    EXPECT_EQ(off.before_interaction, 2u * kSteps);
    EXPECT_EQ(off.deferred, 0u);
    // Both parts of the split did work: some owned particles lie in the interior, some not.
    EXPECT_GT(on.interior_percent, 0.0);
    EXPECT_LT(on.interior_percent, 100.0);
  }
}

// DBC corrects nothing: the one refresh a step precedes the CPU's re-sort, so nothing is deferred.
TEST_F(MpiOverlap, DbcDefersNothingOnTheCpu) {
  const std::string dir = work("overlap_2d_dbc");
  const std::string plain = make_case(dir, tank2d(0.4), {}, false);
  const std::string out = dir + "/np2";
  ASSERT_EQ(solve(plain, out, 2, "", kCpuRun, kSteps, false), 0) << out << ".log";
  const Refreshes r = refreshes_of(out);
  EXPECT_EQ(r.refreshes, kSteps + r.kept);
  EXPECT_EQ(r.before_interaction, 0u);
  EXPECT_EQ(r.deferred, 0u);
}

// One rank has no refresh to defer: the option is refused there, naming itself.
TEST_F(MpiOverlap, NoOverlapRefusedOnOneRank) {
  const std::string dir = work("overlap_one_rank");
  const std::string plain = make_case(dir, tank2d(0.4), {}, false);
  const std::string out = dir + "/np1";
  EXPECT_NE(solve(plain, out, 1, "--mpi-no-overlap", kCpuRun, kSteps, false), 0);
  EXPECT_NE(bytes_of(out + ".log").find("--mpi-no-overlap: only for a run on several MPI ranks"), std::string::npos)
      << out << ".log";
}

}  // namespace
}  // namespace sph

// Several MPI ranks on the GPU (issue 27, docs/DESIGN.md section 7.8): `mpirun -np 2 solve --device
// gpu`, both ranks on one card where the machine has one (rank r takes device r mod count), for 200
// steps of the 2D dam break (DBC and the new mDBC) and the 3D dam break with the new mDBC equals the
// one-rank GPU run within the bound of the CPU tests (mpi_runs.h): 10 times the difference that the
// reversed particle file makes on one rank, on the GPU. Skipped where there is no GPU or mpirun
// cannot start 2 processes.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "mpi_runs.h"
#include "solver/backend.h"

namespace sph {
namespace {

using namespace mpi_test;

class MpiGpuRanks : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!gpu_backend_available()) GTEST_SKIP() << "no CUDA device (or no CUDA backend in this build)";
    if (!mpi_launch_failure().empty()) GTEST_SKIP() << mpi_launch_failure();
  }
};

TEST_F(MpiGpuRanks, DamBreak2dDbc) { expect_ranks_match("gpu_dam_break_2d_dbc", tank2d(0.4), {}, {2}, "", {}, kGpuRun); }

TEST_F(MpiGpuRanks, DamBreak2dNewMdbc) {
  expect_ranks_match("gpu_dam_break_2d_mdbc", tank2d(0.4), {.mdbc = true}, {2}, "", {}, kGpuRun);
}

TEST_F(MpiGpuRanks, DamBreak3dNewMdbc) {
  expect_ranks_match("gpu_dam_break_3d_mdbc", tank3d(), {.mdbc = true}, {2}, "", {}, kGpuRun);
}

// The GPU's in-place exchange (cuda_backend_exchange.cu: a stable partition drops the halo copies
// and the migrants, the arrivals are set up behind the particles that stay) against its full one
// (download, upload anew): bitwise equal where the orders coincide, as on the CPU.
TEST_F(MpiGpuRanks, InPlaceEqualsFullAtAFixedCut) { expect_in_place_equals_full_at_cut("gpu_exchange_cut_2d", kGpuRun); }

// Balanced cuts on 4 ranks sharing the card: the steps that rebalance take the full path (a fresh
// upload after in-place steps), the others the in-place one.
TEST_F(MpiGpuRanks, FullOnlyWhenRebalancing) {
  expect_full_only_when_rebalancing("gpu_exchange_balanced_2d", tank2d(0.4), {}, 4, kGpuRun);
}

// The 3D dam break with the new mDBC on 2 balanced ranks: the walls keep their normals through the
// partitions (bound-list slots renumbered), every step in place (an exchange at every step, so that
// particles migrate: no rebalancing in these 200 steps, 48 migrants on the CPU; with the halo lists
// kept, the default, none changes ranks here), within the bound of the full path and of one rank.
TEST_F(MpiGpuRanks, InPlace3dNewMdbc) {
  const auto [in_place, full, crossed, paths] =
      in_place_and_full("gpu_exchange_3d_mdbc", tank3d(), {.mdbc = true}, 2, "--mpi-exchange-every-step", kGpuRun);
  EXPECT_EQ(in_place.incremental + in_place.full, unsigned(kSteps));
  EXPECT_EQ(in_place.full, in_place.rebalancing);
  EXPECT_GT(in_place.migrated, 0u);
  std::printf("gpu_exchange_3d_mdbc: in place %llu incremental, %llu full, %llu migrated\n", in_place.incremental,
              in_place.full, in_place.migrated);
}

// Each rank names its device in the header; the neighbour lists, which every step's exchange would
// rebuild, are refused when asked for (auto falls back to the cell walk).
TEST_F(MpiGpuRanks, DeviceLinesAndListRefusal) {
  const std::string dir = work("gpu_header");
  const std::string plain = make_case(dir, tank2d(0.4), {}, false);
  const std::string cmd = mpiexec() + " --oversubscribe -np 2 " + solve_exe() + " " + plain + " " +
                          dir + "/out --device gpu --steps 2 > " + dir + "/out.log 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << dir << "/out.log";
  std::ifstream log(dir + "/out.log");
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  for (const char* rank : {"solve: rank 0 of 2 (node-local rank 0): GPU ", "solve: rank 1 of 2 (node-local rank 1): GPU "})
    EXPECT_NE(text.find(rank), std::string::npos) << dir << "/out.log:\n" << text;
  EXPECT_NE(text.find("CUDA-aware MPI: "), std::string::npos) << text;

  EXPECT_NE(solve(plain, dir + "/lists", 2, "--neighbour-list on", "--device gpu"), 0);
  std::ifstream refused(dir + "/lists.log");
  const std::string why((std::istreambuf_iterator<char>(refused)), std::istreambuf_iterator<char>());
  EXPECT_NE(why.find("--neighbour-list on: not supported on several MPI ranks"), std::string::npos) << why;
  EXPECT_FALSE(std::filesystem::exists(dir + "/lists/Part_0001.bin"));
}

}  // namespace
}  // namespace sph

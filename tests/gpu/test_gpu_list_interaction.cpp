// The CUDA backend's interaction from its neighbour lists (solver/cuda/neighbour_list.cuh) on a
// rebuild step, right after the sort: the lists hold the walk's pairs in the walk's order
// (tests/gpu/test_neighbour_list.cpp checks that on the host), so dv/dt and drho/dt of every
// particle and the dt reductions equal those of the cell walk to the bit. The 3D DBC and new
// mDBC free-slip variants (the latter walks warp by warp), the 2D DBC variant and the generic
// path on a periodic channel. Skips without a GPU.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "backend_steps.h"
#include "comparison_cases.h"
#include "solver/cuda/cuda_backend.h"
#include "solver/run/first_stage.h"

namespace sph::test {
namespace {

struct FirstInteraction {
  std::vector<float4> acedrho;
  StepReductions reductions;
  NeighbourListStats lists;
};

// The first stage of a step (solver/run/first_stage.h: sort, mDBC correction, interaction) of
// `bc` on a fresh GPU backend.
FirstInteraction first_interaction(const BuiltCase& bc, NeighbourListMode lists) {
  FirstInteraction out;
  std::unique_ptr<Backend> b = make_gpu_backend();
  auto* gpu = dynamic_cast<CudaBackend*>(b.get());
  EXPECT_NE(gpu, nullptr);
  if (!gpu) return out;
  gpu->setup(backend_setup_for(bc.cd, lists));
  gpu->upload(bc.particles);
  std::vector<ExcludedParticle> excluded;
  gpu->collect_excluded(excluded);
  MotionDriver motion(bc.cd);
  const IntegratorSetup is = integrator_setup(bc.cd, wall_corrects(bound_model_of(bc.cd.parameters), Stage::Corrector));
  const FirstStage f = first_stage(*gpu, motion, is.dt, 0.0, StepHooks{});
  out.acedrho = gpu->download_acedrho();
  out.reductions = f.interaction.reductions;
  out.lists = gpu->neighbour_list_stats();
  return out;
}

void expect_bit_identical(const BuiltCase& bc) {
  if (!gpu_backend_available()) GTEST_SKIP() << "no CUDA device (or no CUDA backend in this build)";
  const FirstInteraction walk = first_interaction(bc, NeighbourListMode::Off);
  const FirstInteraction list = first_interaction(bc, NeighbourListMode::On);
  EXPECT_FALSE(walk.lists.used);
  ASSERT_TRUE(list.lists.used);
  EXPECT_EQ(list.lists.rebuilds, 1u);
  EXPECT_GT(list.lists.mean_entries, 10.0);
  ASSERT_EQ(walk.acedrho.size(), bc.particles.size());
  ASSERT_EQ(list.acedrho.size(), walk.acedrho.size());
  size_t differing = 0, moving = 0;
  for (size_t i = 0; i < walk.acedrho.size(); ++i) {
    const float4 &a = walk.acedrho[i], &b = list.acedrho[i];
    if (std::memcmp(&a, &b, sizeof a) != 0 && differing++ < 5)
      ADD_FAILURE() << "particle " << i << " (sorted): walk (" << a.x << ", " << a.y << ", " << a.z << ", " << a.w
                    << "), list (" << b.x << ", " << b.y << ", " << b.z << ", " << b.w << ")";
    moving += a.x != 0.f || a.z != 0.f || a.w != 0.f;
  }
  EXPECT_EQ(differing, 0u);
  EXPECT_GT(moving, walk.acedrho.size() / 2);  // the sums are not trivially zero
  EXPECT_EQ(std::memcmp(&walk.reductions, &list.reductions, sizeof walk.reductions), 0)
      << "max_ace " << walk.reductions.max_ace << " / " << list.reductions.max_ace;
}

TEST(GpuListInteraction, DamBreak3DDbcBitIdenticalToTheWalk) { expect_bit_identical(dam_break_3d_case()); }
TEST(GpuListInteraction, DamBreak3DNewMdbcFreeSlipBitIdenticalToTheWalk) {
  expect_bit_identical(with_box_mdbc_normals(dam_break_3d_case(), 0.3, SlipMode::FreeSlip, 0.1));
}
TEST(GpuListInteraction, DamBreak2DDbcBitIdenticalToTheWalk) { expect_bit_identical(dam_break_case()); }
TEST(GpuListInteraction, PeriodicGenericBitIdenticalToTheWalk) { expect_bit_identical(periodic_generic_case()); }

}  // namespace
}  // namespace sph::test

// The CUDA backend's interaction from its neighbour lists (solver/cuda/neighbour_list.cuh) on a
// rebuild step, right after the sort: the lists hold the walk's pairs in the walk's order
// (tests/gpu/test_neighbour_list.cpp checks that on the host, to the bit), so dv/dt and drho/dt of
// every particle and the dt reductions equal those of the cell walk to float rounding. Not to the
// bit: nvcc contracts the float expressions of the two kernels into fused multiply-adds as it
// sees fit (measured on an H100 and an H200, 2026-12-24: the DBC and periodic cases agree to the
// bit; the 3D new mDBC, whose walk goes warp by warp, differs in 720 of 10 628 particles by at most
// 1.8 ulp of the largest dv/dt and 22 ulp of the largest drho/dt). The bound: each component is a
// float sum of some 80 pair terms of up to about 10 times the net value, rounded once per term:
// sqrt(80) x 10 ulp of the largest value, about 100 ulp; a pair missing or extra would show as a
// whole pair term, orders above it. The 3D DBC and new mDBC free-slip variants (the latter walks
// warp by warp), the 2D DBC variant and the generic path on a periodic channel. Skips without a GPU.
#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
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

// Float rounding of a pair sum (the header's argument): 100 ulp of the largest |value| of its kind.
constexpr float kRoundingUlps = 100.f;

void expect_same_sums(const BuiltCase& bc) {
  if (!gpu_backend_available()) GTEST_SKIP() << "no CUDA device (or no CUDA backend in this build)";
  const FirstInteraction walk = first_interaction(bc, NeighbourListMode::Off);
  const FirstInteraction list = first_interaction(bc, NeighbourListMode::On);
  EXPECT_FALSE(walk.lists.used);
  ASSERT_TRUE(list.lists.used);
  EXPECT_EQ(list.lists.rebuilds, 1u);
  EXPECT_GT(list.lists.mean_entries, 10.0);
  ASSERT_EQ(walk.acedrho.size(), bc.particles.size());
  ASSERT_EQ(list.acedrho.size(), walk.acedrho.size());
  float max_acc = 0.f, max_drho = 0.f;
  for (const float4& a : walk.acedrho) {
    max_acc = std::fmax(max_acc, std::fmax(std::fabs(a.x), std::fmax(std::fabs(a.y), std::fabs(a.z))));
    max_drho = std::fmax(max_drho, std::fabs(a.w));
  }
  const float tol_acc = kRoundingUlps * FLT_EPSILON * max_acc, tol_drho = kRoundingUlps * FLT_EPSILON * max_drho;
  size_t differing = 0, beyond = 0, moving = 0;
  float worst_acc = 0.f, worst_drho = 0.f;
  for (size_t i = 0; i < walk.acedrho.size(); ++i) {
    const float4 &a = walk.acedrho[i], &b = list.acedrho[i];
    differing += std::memcmp(&a, &b, sizeof a) != 0;
    const float da = std::fmax(std::fabs(a.x - b.x), std::fmax(std::fabs(a.y - b.y), std::fabs(a.z - b.z)));
    const float dd = std::fabs(a.w - b.w);
    worst_acc = std::fmax(worst_acc, da);
    worst_drho = std::fmax(worst_drho, dd);
    if ((da > tol_acc || dd > tol_drho) && beyond++ < 5)
      ADD_FAILURE() << "particle " << i << " (sorted): walk (" << a.x << ", " << a.y << ", " << a.z << ", " << a.w
                    << "), list (" << b.x << ", " << b.y << ", " << b.z << ", " << b.w << ")";
    moving += a.x != 0.f || a.z != 0.f || a.w != 0.f;
  }
  std::printf("list vs walk: %zu of %zu particles differ in some bit; largest difference %.3g in dv/dt (%.1f ulp of "
              "%.3g), %.3g in drho/dt (%.1f ulp of %.3g)\n",
              differing, walk.acedrho.size(), double(worst_acc), double(worst_acc / (FLT_EPSILON * max_acc)),
              double(max_acc), double(worst_drho), max_drho > 0 ? double(worst_drho / (FLT_EPSILON * max_drho)) : 0.0,
              double(max_drho));
  EXPECT_EQ(beyond, 0u);
  // The sums are not trivially zero: at least half as many particles move as there are fluid ones
  // (the walls' drho is 0 at rest, so most of a 3D case's particles read 0).
  const size_t fluid = size_t(std::count(bc.particles.type.begin(), bc.particles.type.end(), uint8_t(ParticleType::Fluid)));
  EXPECT_GT(fluid, 0u);
  EXPECT_GE(moving, fluid / 2);
  EXPECT_NEAR(walk.reductions.max_ace, list.reductions.max_ace, kRoundingUlps * FLT_EPSILON * walk.reductions.max_ace);
  EXPECT_EQ(walk.reductions.max_vel, list.reductions.max_vel);  // the velocities, not a sum
  EXPECT_NEAR(walk.reductions.max_visc, list.reductions.max_visc, kRoundingUlps * FLT_EPSILON * walk.reductions.max_visc);
}

TEST(GpuListInteraction, DamBreak3DDbcSumsAsTheWalk) { expect_same_sums(dam_break_3d_case()); }
TEST(GpuListInteraction, DamBreak3DNewMdbcFreeSlipSumsAsTheWalk) {
  expect_same_sums(with_box_mdbc_normals(dam_break_3d_case(), 0.3, SlipMode::FreeSlip, 0.1));
}
TEST(GpuListInteraction, DamBreak2DDbcSumsAsTheWalk) { expect_same_sums(dam_break_case()); }
TEST(GpuListInteraction, PeriodicGenericSumsAsTheWalk) { expect_same_sums(periodic_generic_case()); }

}  // namespace
}  // namespace sph::test

// Backend::begin_download (the snapshot's download in two halves): the particles it delivers
// are those of the moment it began, even when the backend steps on before they are unpacked
// (solve unpacks them on its writer thread). Skips without a GPU.
#include <gtest/gtest.h>

#include "backend_steps.h"
#include "comparison_cases.h"

namespace sph::test {
namespace {

// Symplectic steps at a fixed dt (no motions, DBC walls).
void step_on(Backend& b, int steps, double dt) {
  for (int k = 0; k < steps; ++k) {
    b.build_neighbours();
    b.interact();
    b.symplectic_predictor(dt, nullptr, 0);
    b.build_neighbours();
    b.interact();
    b.symplectic_corrector(dt, nullptr, 0);
  }
}

TEST(GpuDownload, APendingDownloadKeepsTheStateItWasBegunAt) {
  if (!gpu_backend_available()) GTEST_SKIP() << "no CUDA device (or no CUDA backend in this build)";
  const BuiltCase bc = dam_break_case();
  auto gpu = make_gpu_backend();
  const SteppedRun begun = run_steps(*gpu, bc.cd, bc.particles, 20);  // ends with download()
  Backend::PendingDownload finish = gpu->begin_download();
  step_on(*gpu, 40, begun.dt.back());  // sorts, permutes and moves every array
  ParticleArrays pending;
  finish(pending);
  ParticleArrays later;
  gpu->download(later);

  const FieldDiff same = compare_fields(pending, begun.particles, bc.particles);
  ASSERT_TRUE(same.same_ids);
  EXPECT_EQ(same.pos, 0.0);
  EXPECT_EQ(same.vel, 0.0);
  EXPECT_EQ(same.rho, 0.0);
  // The steps in between changed the state, so the comparison above can fail.
  const FieldDiff moved = compare_fields(later, begun.particles, bc.particles);
  ASSERT_TRUE(moved.same_ids);
  EXPECT_GT(moved.pos, 1e-4 * bc.cd.constants.dp);
}

}  // namespace
}  // namespace sph::test

// The CUDA backend takes the CPU backend's wall decisions (solver/physics/walls.h): for every
// Boundary x SlipMode x --boundary, the observation of tests/solver/wall_decisions.h on the GPU
// matches the model's documented row, as the CPU's does (tests/solver/test_walls.cpp), and the
// two backends give every wall particle the same BoundMode code. Skips without a GPU.
#include <gtest/gtest.h>

#include "wall_decisions.h"
#include "wall_model_table.h"

namespace sph::test {
namespace {

TEST(WallDecisions, GpuBackendTakesTheCpuBackendsDecisions) {
  if (!gpu_backend_available()) GTEST_SKIP() << "no CUDA device (or no CUDA backend in this build)";
  const BuiltCase bc = wall_decisions_case();
  for (BoundaryMethod b : kAllBoundaries)
    for (SlipMode s : kAllSlipModes)
      for (const char* o : kAllOverrides) {
        SCOPED_TRACE(std::string("Boundary ") + std::to_string(int(b)) + ", SlipMode " + std::to_string(int(s)) +
                     ", --boundary '" + o + "'");
        CaseDescription cd = bc.cd;
        cd.parameters.boundary = b;
        cd.parameters.slip_mode = s;
        resolve_wall_model(cd.parameters, o);
        const DocumentedWallModel& d = documented(documented_resolution(b, s, o));
        const WallDecisions cpu = observe_wall_decisions(*make_cpu_backend(), cd, bc.particles);
        const WallDecisions gpu = observe_wall_decisions(*make_gpu_backend(), cd, bc.particles);
        EXPECT_EQ(wall_decisions_mismatch(gpu, d), "") << "GPU, " << d.option;
        EXPECT_EQ(wall_decisions_mismatch(cpu, d), "") << "CPU, " << d.option;
        EXPECT_EQ(gpu.boundmode, cpu.boundmode);
        EXPECT_EQ(gpu.normal, cpu.normal);
      }
}

}  // namespace
}  // namespace sph::test

// The rules of solver/physics/walls.h on the device: a kernel evaluates every rule for every
// documented wall model (tests/solver/wall_model_table.h), every stage and every BoundMode code,
// and the correction of a few ghost nodes; the host evaluates the same functions, and both must
// match each other and the documented rows. The CUDA backend's kernels call these functions;
// the CPU backend calls them on the host. Skips without a GPU.
#include <gtest/gtest.h>
#include <cuda_runtime.h>

#include <cmath>
#include <vector>

#include "solver/physics/walls.h"
#include "wall_model_table.h"

namespace sph::test {
namespace {

struct Decisions {
  bool corrects[2];
  bool has_boundmode, has_tangential, uses_acceleration, keeps_corrected_density;
  bool integrates[kBoundModeCount];
  float neighbour_mass[kBoundModeCount];
  float mass[kBoundModeCount];
  float neighbour_mass_without_codes;
  uint8_t branch_code[kMdbcBranchCount];
  bool has_normal[3];
  double ghost[3];
  float rho[2];  // mdbc_correct: a wet and a dry ghost
  float tangential_x[2];
  uint8_t code[2];
};

constexpr float kMassBound = 0.37f;

SPH_HD void decide(BoundModel m, const uint8_t* codes, Decisions& o) {
  o.corrects[0] = wall_corrects(m, Stage::Predictor);
  o.corrects[1] = wall_corrects(m, Stage::Corrector);
  o.has_boundmode = wall_has_boundmode(m);
  o.has_tangential = wall_has_tangential(m);
  o.uses_acceleration = wall_uses_acceleration(m);
  o.keeps_corrected_density = wall_keeps_corrected_density(m);
  for (int k = 0; k < kBoundModeCount; ++k) {
    o.integrates[k] = wall_integrates_density(m, codes, k);
    o.neighbour_mass[k] = wall_neighbour_mass(m, codes, k, kMassBound);
    o.mass[k] = wall_mass(codes[k], kMassBound);
  }
  o.neighbour_mass_without_codes = wall_neighbour_mass(m, nullptr, 3, kMassBound);
  for (int b = 0; b < kMdbcBranchCount; ++b) o.branch_code[b] = mdbc_boundmode(MdbcBranch(b));
  o.has_normal[0] = wall_has_normal(Vec3f{});
  o.has_normal[1] = wall_has_normal(Vec3f(0.f, 0.f, 1e-30f));
  o.has_normal[2] = wall_has_normal(Vec3f(0.005f, 0.f, -0.01f));
  const Vec3d g = mdbc_ghost_node(Vec3d(1.0, 2.0, 3.0), Vec3f(0.005f, 0.f, -0.01f));
  o.ghost[0] = g.x;
  o.ghost[1] = g.y;
  o.ghost[2] = g.z;
  if (!wall_has_boundmode(m)) return;  // DBC corrects nothing
  // Ghost sums as the device's correction takes them (float, about rho0) over a sheared layer
  // with a density gradient above a floor; a ghost far above it has none.
  const float dp = 0.01f, rho0 = 1000.f;
  const KernelCoeffs<float> kc = make_kernel_coeffs<float>(KernelType::Wendland, 2, 1.3 * 0.01);
  MdbcNewParams<float> np;
  np.rho0 = rho0;
  np.c0 = 30.f;
  np.dp = dp;
  np.gravity = Vec3f(0.f, 0.f, -9.81f);
  np.no_slip = true;
  const Vec3f normal(0.f, 0.f, 0.5f * dp);
  for (int g2 = 0; g2 < 2; ++g2) {
    const Vec3f xg(0.f, 0.f, g2 == 0 ? 0.5f * dp : 1.f);
    MdbcGhostSums<2, float> s(rho0);
    for (int i = -5; i <= 5; ++i)
      for (int k = 0; k < 5; ++k) {
        const Vec3f xj(i * dp, 0.f, (k + 0.5f) * dp);
        s.add_neighbour<KernelType::Wendland>(kc, Vec3f(xg.x - xj.x, 0.f, xg.z - xj.z), rho0 * dp * dp,
                                              rho0 + 3.f - 40.f * xj.z, Vec3f(5.f * xj.z, 0.f, 0.f));
      }
    const WallCorrection<float> c = mdbc_correct(m, s, normal, Vec3f(0.1f, 0.f, 0.f), Vec3f{}, np);
    o.rho[g2] = c.rho;
    o.tangential_x[g2] = wall_has_tangential(m) ? c.tangential.x : 0.f;
    o.code[g2] = c.boundmode;
  }
}

__global__ void decide_kernel(const BoundModel* models, int count, const uint8_t* codes, Decisions* out) {
  const int k = blockIdx.x * blockDim.x + threadIdx.x;
  if (k < count) decide(models[k], codes, out[k]);
}

TEST(WallsKernel, DeviceTakesTheHostsDecisions) {
  int devices = 0;
  if (cudaGetDeviceCount(&devices) != cudaSuccess || devices == 0) {
    cudaGetLastError();
    GTEST_SKIP() << "no CUDA device";
  }
  const int n = kDocumentedWallModelCount;
  std::vector<BoundModel> models(n);
  for (int r = 0; r < n; ++r) models[r] = kDocumentedWallModels[r].bound;
  uint8_t codes[kBoundModeCount];
  for (int k = 0; k < kBoundModeCount; ++k) codes[k] = uint8_t(k);
  std::vector<Decisions> host(n), dev(n);
  for (int r = 0; r < n; ++r) {
    host[r] = Decisions{};
    decide(models[r], codes, host[r]);
  }

  BoundModel* d_models = nullptr;
  uint8_t* d_codes = nullptr;
  Decisions* d_out = nullptr;
  ASSERT_EQ(cudaMalloc(&d_models, n * sizeof(BoundModel)), cudaSuccess);
  ASSERT_EQ(cudaMalloc(&d_codes, sizeof codes), cudaSuccess);
  ASSERT_EQ(cudaMalloc(&d_out, n * sizeof(Decisions)), cudaSuccess);
  cudaMemcpy(d_models, models.data(), n * sizeof(BoundModel), cudaMemcpyHostToDevice);
  cudaMemcpy(d_codes, codes, sizeof codes, cudaMemcpyHostToDevice);
  cudaMemset(d_out, 0, n * sizeof(Decisions));
  decide_kernel<<<1, 32>>>(d_models, n, d_codes, d_out);
  ASSERT_EQ(cudaDeviceSynchronize(), cudaSuccess);
  cudaMemcpy(dev.data(), d_out, n * sizeof(Decisions), cudaMemcpyDeviceToHost);
  cudaFree(d_models);
  cudaFree(d_codes);
  cudaFree(d_out);

  for (int r = 0; r < n; ++r) {
    const DocumentedWallModel& d = kDocumentedWallModels[r];
    SCOPED_TRACE(d.option);
    const Decisions &h = host[r], &g = dev[r];
    EXPECT_EQ(g.corrects[0], d.corrects_before_predictor);
    EXPECT_EQ(g.corrects[1], d.corrects_before_corrector);
    EXPECT_EQ(g.has_boundmode, d.keeps_boundmode);
    EXPECT_EQ(g.has_tangential, d.keeps_tangential);
    EXPECT_EQ(g.uses_acceleration, d.keeps_tangential);
    EXPECT_EQ(g.keeps_corrected_density, !d.corrected_integrate);
    for (int k = 0; k < kBoundModeCount; ++k) {
      EXPECT_EQ(g.integrates[k], documented_integrates(d, uint8_t(k))) << "BoundMode " << k;
      EXPECT_EQ(g.neighbour_mass[k], documented_mass(d, uint8_t(k), kMassBound)) << "BoundMode " << k;
      EXPECT_EQ(g.mass[k], h.mass[k]) << "BoundMode " << k;
      EXPECT_EQ(g.integrates[k], h.integrates[k]);
      EXPECT_EQ(g.neighbour_mass[k], h.neighbour_mass[k]);
    }
    EXPECT_EQ(g.neighbour_mass_without_codes, kMassBound);
    for (int b = 0; b < kMdbcBranchCount; ++b) EXPECT_EQ(g.branch_code[b], h.branch_code[b]);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(g.has_normal[k], h.has_normal[k]);
      EXPECT_EQ(g.ghost[k], h.ghost[k]);
    }
    if (!d.keeps_boundmode) continue;
    for (int k = 0; k < 2; ++k) {
      EXPECT_EQ(g.code[k], h.code[k]) << (k ? "dry ghost" : "wet ghost");
      EXPECT_NEAR(g.rho[k], h.rho[k], 1e-3f) << (k ? "dry ghost" : "wet ghost");  // FMA contraction
      EXPECT_NEAR(g.tangential_x[k], h.tangential_x[k], 1e-5f);
    }
    EXPECT_EQ(g.code[0], kBoundModeFirstOrder);
    EXPECT_EQ(g.code[1], d.can_switch_off ? kBoundModeOff : kBoundModeRho0);
  }
}

}  // namespace
}  // namespace sph::test

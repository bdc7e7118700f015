#pragma once
// The Verlet scheme (DualSPHysics's StepAlgorithm = 1): one interaction, one update, an Euler
// step every VerletSteps-th step (integrator.h has the sequence).
#include "solver/run/integrator.h"

namespace sph {

class VerletIntegrator final : public Integrator {
 public:
  VerletIntegrator(const IntegratorSetup& s, Backend& backend, MotionDriver& motion)
      : setup_(s), backend_(backend), motion_(motion) {}
  StepResult step(double time, uint64_t step, const StepHooks& hooks) override;

  // Whether step number `step` (steps taken before it) is an Euler step.
  static bool euler_step(int verlet_steps, uint64_t step) {
    return verlet_steps <= 0 || (step + 1) % uint64_t(verlet_steps) == 0;
  }

 private:
  IntegratorSetup setup_;
  Backend& backend_;
  MotionDriver& motion_;
};

}  // namespace sph

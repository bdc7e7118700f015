#pragma once
// The Symplectic scheme (DualSPHysics's StepAlgorithm = 2): predictor to t + dt/2, a second
// interaction, corrector to t + dt (integrator.h has the sequence).
#include "solver/run/integrator.h"

namespace sph {

class SymplecticIntegrator final : public Integrator {
 public:
  SymplecticIntegrator(const IntegratorSetup& s, Backend& backend, MotionDriver& motion)
      : setup_(s), backend_(backend), motion_(motion) {}
  StepResult step(double time, uint64_t step, const StepHooks& hooks) override;

 private:
  IntegratorSetup setup_;
  Backend& backend_;
  MotionDriver& motion_;
};

}  // namespace sph

// The integrators (solver/run/integrator.h): each step's sequence of backend calls, the
// motions' interval at each stage, the loop's hooks with their stage times, Verlet's Euler
// steps, and dt from the case's rule.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "recording_backend.h"
#include "solver/run/integrator.h"
#include "solver/run/verlet.h"

namespace sph::test {
namespace {

// A case with one moving body at 1 m/s along x: a stage's translation is its interval.
CaseDescription moving_case(StepAlgorithm algorithm, double dt_fixed) {
  CaseDescription cd;
  cd.constants.dim = 2;
  cd.constants.dp = 0.01;
  derive_constants(cd.constants, cd.parameters, 0.1, -1, -1, -1);
  cd.parameters.step_algorithm = algorithm;
  cd.parameters.dt_fixed = dt_fixed;
  cd.parameters.verlet_steps = 3;
  MotionSegment s;
  s.kind = MotionKind::Rect;
  s.velocity = {1, 0, 0};
  cd.motions.push_back(Motion{0, {s}});
  MkBlock b;
  b.mk = 11;
  b.type = ParticleType::Moving;
  b.count = 1;
  b.motion = 0;
  cd.mk_blocks.push_back(b);
  return cd;
}

struct Stepper {
  RecordingBackend backend;
  MotionDriver motion;
  std::unique_ptr<Integrator> integrator;
  StepHooks hooks;

  Stepper(const CaseDescription& cd, bool correct_in_corrector) : motion(cd) {
    integrator = make_integrator(integrator_setup(cd, correct_in_corrector), backend, motion);
    hooks.at_start = [this](double t) { backend.calls.push_back("at_start " + RecordingBackend::num(t)); };
    hooks.flagged = [this](double t) { backend.calls.push_back("flagged " + RecordingBackend::num(t)); };
  }
};

TEST(Integrators, SymplecticStepSequence) {
  for (bool correct : {false, true}) {
    Stepper s(moving_case(StepAlgorithm::Symplectic, 0.01), correct);
    s.backend.flag_on_interaction = {1, 2};
    const StepResult r = s.integrator->step(0.5, 7, s.hooks);
    EXPECT_EQ(r.dt, 0.01);
    EXPECT_EQ(r.limiter, DtLimiter::Fixed);
    EXPECT_EQ(r.reductions.max_ace, 1);
    std::vector<std::string> expected = {"build_neighbours",
                                         "at_start 0.5",
                                         "boundary_correction(predictor, move 0)",
                                         "interact",
                                         "flagged 0.5",
                                         "symplectic_predictor(0.01, move 0.005)",
                                         "build_neighbours"};
    // The new mDBC corrects before the corrector's interaction too, at t + dt/2.
    if (correct) expected.push_back("boundary_correction(corrector, move 0)");
    for (const char* c : {"interact", "flagged 0.505", "symplectic_corrector(0.01, move 0.005)"}) expected.push_back(c);
    EXPECT_EQ(s.backend.calls, expected) << "correct_in_corrector " << correct;
  }
}

TEST(Integrators, VerletStepSequenceAndEulerSteps) {
  Stepper s(moving_case(StepAlgorithm::Verlet, 0.01), true);  // Verlet has no corrector stage
  double t = 0;
  for (uint64_t step = 0; step < 3; ++step) t += s.integrator->step(t, step, s.hooks).dt;
  const std::vector<std::string> one = {"build_neighbours", "at_start ", "boundary_correction(predictor, move 0)",
                                        "interact"};
  std::vector<std::string> expected;
  const char* updates[] = {"verlet_update(0.01, move 0.01)", "verlet_update(0.01, move 0.01)",
                           "verlet_update(0.01, euler, move 0.01)"};  // VerletSteps = 3: every third
  for (int k = 0; k < 3; ++k) {
    for (const std::string& c : one) expected.push_back(c == "at_start " ? c + RecordingBackend::num(0.01 * k) : c);
    expected.push_back(updates[k]);
  }
  EXPECT_EQ(s.backend.calls, expected);
  EXPECT_FALSE(VerletIntegrator::euler_step(40, 0));
  EXPECT_TRUE(VerletIntegrator::euler_step(40, 39));
  EXPECT_TRUE(VerletIntegrator::euler_step(0, 5));  // VerletSteps 0: every step
}

// Without DtFixed, dt is the case's rule (physics/timestep.h) on the first stage's reductions;
// the hooks may be left empty.
TEST(Integrators, VariableDtFromTheFirstStage) {
  const CaseDescription cd = moving_case(StepAlgorithm::Symplectic, 0);
  RecordingBackend b;
  MotionDriver motion(cd);
  const auto integrator = make_integrator(integrator_setup(cd, false), b, motion);
  b.flag_on_interaction = {1};
  const StepResult r = integrator->step(0, 0, StepHooks{});
  StepReductions red;
  red.max_ace = 1;
  const DtChoice expected = compute_dt(make_dt_params(cd), red);
  EXPECT_EQ(r.dt, expected.dt);
  EXPECT_EQ(r.limiter, expected.limiter);
  EXPECT_EQ(b.interactions, 2);
}

}  // namespace
}  // namespace sph::test

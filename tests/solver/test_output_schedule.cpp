// When the run writes snapshots (solver/run/output_schedule.h): every TimeOut, plus every DT
// inside a --tout-window, each time the first one beyond the given time; bad windows fail.
#include <gtest/gtest.h>

#include <vector>

#include "common/error.h"
#include "solver/run/output_schedule.h"

namespace sph {
namespace {

std::vector<double> times_up_to(const OutputSchedule& s, double tmax) {
  std::vector<double> out;
  for (double t = 0; (t = s.next_after(t)) <= tmax + s.eps();) out.push_back(t);
  return out;
}

TEST(OutputSchedule, EveryTimeOutAndEveryDtInsideTheWindow) {
  const std::vector<double> plain = times_up_to(OutputSchedule(0.1, std::nullopt), 0.5);
  ASSERT_EQ(plain.size(), 5u);
  for (size_t k = 0; k < plain.size(); ++k) EXPECT_NEAR(plain[k], 0.1 * double(k + 1), 1e-12);

  // 0.1 s outside, 0.025 s from 0.21 to 0.3: 0.1, 0.2, 0.21, 0.235, 0.26, 0.285, 0.3, 0.4.
  const OutputSchedule w(0.1, OutputWindow{0.21, 0.3, 0.025});
  const std::vector<double> expected = {0.1, 0.2, 0.21, 0.235, 0.26, 0.285, 0.3, 0.4};
  const std::vector<double> got = times_up_to(w, 0.4);
  ASSERT_EQ(got.size(), expected.size());
  for (size_t k = 0; k < got.size(); ++k) EXPECT_NEAR(got[k], expected[k], 1e-12) << k;
  // From a time between outputs (a step past one, or a restart): the next one.
  EXPECT_NEAR(w.next_after(0.2213), 0.235, 1e-12);
  EXPECT_NEAR(w.next_after(0.2999999999999), 0.4, 1e-9);  // 0.3 counts as reached
  EXPECT_NEAR(w.next_after(0.05), 0.1, 1e-12);
}

TEST(OutputSchedule, BadIntervalsFail) {
  EXPECT_THROW(OutputSchedule(0.0, std::nullopt), Error);
  EXPECT_THROW(OutputSchedule(0.1, OutputWindow{0.3, 0.2, 0.01}), Error);   // T1 before T0
  EXPECT_THROW(OutputSchedule(0.1, OutputWindow{0.1, 0.2, 0.0}), Error);    // DT 0
  EXPECT_THROW(OutputSchedule(0.1, OutputWindow{-0.1, 0.2, 0.01}), Error);  // T0 < 0
}

}  // namespace
}  // namespace sph

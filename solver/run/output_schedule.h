#pragma once
// When the run writes snapshots: every TimeOut, and optionally every `dt` inside one window
// [t0, t1] (solve --tout-window), e.g. to sample an impact finely without filling the disk with
// the rest of the run.
#include <optional>

namespace sph {

struct OutputWindow {
  double t0 = 0, t1 = 0, dt = 0;
};

class OutputSchedule {
 public:
  // Fails (sph::Error) unless tout > 0 and, with a window, 0 <= t0 < t1 and dt > 0.
  OutputSchedule(double tout, std::optional<OutputWindow> window);
  // The first output time after t: the smallest k tout or t0 + k dt (<= t1) beyond t + eps.
  double next_after(double t) const;
  // Times closer than this count as equal (1e-9 of the finest interval).
  double eps() const { return eps_; }

 private:
  double tout_;
  std::optional<OutputWindow> window_;
  double eps_;
};

}  // namespace sph

#include "solver/run/output_schedule.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace sph {

OutputSchedule::OutputSchedule(double tout, std::optional<OutputWindow> window) : tout_(tout), window_(window) {
  if (!(tout > 0)) fail("TimeOut must be > 0, got ", tout);
  if (window && !(window->t0 >= 0 && window->t1 > window->t0 && window->dt > 0))
    fail("--tout-window ", window->t0, ",", window->t1, ",", window->dt,
         ": expected T0,T1,DT with 0 <= T0 < T1 and DT > 0 (s)");
  eps_ = 1e-9 * (window ? std::min(tout, window->dt) : tout);
}

double OutputSchedule::next_after(double t) const {
  double next = tout_ * (std::floor((t + eps_) / tout_) + 1);
  if (window_ && t + eps_ < window_->t1) {
    const OutputWindow& w = *window_;
    const double k = t + eps_ < w.t0 ? 0 : std::floor((t + eps_ - w.t0) / w.dt) + 1;
    const double in_window = std::min(w.t0 + k * w.dt, w.t1);
    next = std::min(next, in_window);
  }
  return next;
}

}  // namespace sph

// The two-wheel motor interface every backend implements (TB6612 on
// libgpiod, the simulated motors, the trace recorder). Duty is signed in
// [−1, 1], positive = forward; stop() and the destructor leave both motors off.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

namespace alphanav::hardware {

class HardwareError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class MotorDriver {
 public:
  virtual ~MotorDriver() = default;
  /// Signed duties; NaN counts as 0 and values are clamped to [−1, 1], so no
  /// caller mistake drives a motor harder than full.
  virtual void set(double left, double right) = 0;
  virtual void stop() = 0;
};

/// NaN/inf → 0, else clamped to [−1, 1].
inline double safe_duty(double d) {
  if (!std::isfinite(d)) return 0.0;
  return d < -1.0 ? -1.0 : d > 1.0 ? 1.0 : d;
}

}  // namespace alphanav::hardware

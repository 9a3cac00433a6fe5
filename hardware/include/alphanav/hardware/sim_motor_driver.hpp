// Simulated motors: commanded duty → wheel surface speed [m/s] through a
// motor model with a deadband, a first-order time constant and a per-wheel
// gain error (so the controller's open-loop calibration is really tested).
// The simulator calls advance(dt) from its clock.
#pragma once

#include <mutex>
#include <vector>

#include "alphanav/hardware/motor_driver.hpp"

namespace alphanav::hardware {

struct SimMotorParams {
  double max_wheel_speed = 0.5;  ///< [m/s] at full duty, after the deadband
  double deadband = 0.2;         ///< duties below this do not turn the wheel
  double time_constant = 0.03;   ///< [s]
  double gain_left = 1.0;        ///< real/ideal speed (e.g. 0.95: a weaker left motor)
  double gain_right = 1.0;
};

/// The fields of `a` and `b` that differ, by name ("gain_left", ...), with both values.
struct SimMotorParamDifference {
  const char* field;
  double a, b;
};
inline std::vector<SimMotorParamDifference> differences(const SimMotorParams& a, const SimMotorParams& b) {
  std::vector<SimMotorParamDifference> d;
  auto check = [&](const char* field, double SimMotorParams::*m) {
    if (a.*m != b.*m) d.push_back({field, a.*m, b.*m});
  };
  check("max_wheel_speed", &SimMotorParams::max_wheel_speed);
  check("deadband", &SimMotorParams::deadband);
  check("time_constant", &SimMotorParams::time_constant);
  check("gain_left", &SimMotorParams::gain_left);
  check("gain_right", &SimMotorParams::gain_right);
  return d;
}

class SimMotorDriver : public MotorDriver {
 public:
  explicit SimMotorDriver(SimMotorParams p = {}) : p_(p) {}
  /// Replaces the motor model (the motors may already be shared: see sim_hardware.hpp).
  void configure(const SimMotorParams& p) {
    std::lock_guard<std::mutex> lock(m_);
    p_ = p;
  }
  SimMotorParams params() const {
    std::lock_guard<std::mutex> lock(m_);
    return p_;
  }
  void set(double left, double right) override {
    std::lock_guard<std::mutex> lock(m_);
    duty_l_ = safe_duty(left);
    duty_r_ = safe_duty(right);
  }
  void stop() override { set(0, 0); }
  /// Integrates the wheel speeds over dt [s].
  void advance(double dt) {
    std::lock_guard<std::mutex> lock(m_);
    const double a = 1.0 - std::exp(-dt / p_.time_constant);
    v_l_ += (target(duty_l_, p_.gain_left) - v_l_) * a;
    v_r_ += (target(duty_r_, p_.gain_right) - v_r_) * a;
  }
  /// Wheel surface speeds [m/s], positive forward.
  void wheel_speeds(double& left, double& right) const {
    std::lock_guard<std::mutex> lock(m_);
    left = v_l_;
    right = v_r_;
  }
  void duties(double& left, double& right) const {
    std::lock_guard<std::mutex> lock(m_);
    left = duty_l_;
    right = duty_r_;
  }

 private:
  double target(double d, double gain) const {
    const double mag = std::abs(d);
    if (mag <= p_.deadband) return 0.0;
    return std::copysign((mag - p_.deadband) / (1.0 - p_.deadband) * p_.max_wheel_speed * gain, d);
  }
  SimMotorParams p_;
  mutable std::mutex m_;
  double duty_l_ = 0, duty_r_ = 0, v_l_ = 0, v_r_ = 0;
};

}  // namespace alphanav::hardware

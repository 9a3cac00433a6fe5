#include "step_controller.hpp"

#include <algorithm>

namespace alphanav::components {

namespace {
double clamp(double x, double lo, double hi) {
  return std::max(lo, std::min(hi, x));
}
}  // namespace

double StepController::duty_for(double speed, double trim) const {
  if (std::abs(speed) < 1e-9) return 0.0;
  const double mag = p_.min_duty + (1.0 - p_.min_duty) * std::min(1.0, std::abs(speed) / p_.max_wheel_speed);
  return std::copysign(std::min(1.0, mag * trim), speed);
}

double StepController::speed_for(double duty, double trim) const {
  const double mag = std::abs(duty) / trim;
  if (mag <= p_.min_duty) return 0.0;
  return std::copysign((mag - p_.min_duty) / (1.0 - p_.min_duty) * p_.max_wheel_speed, duty);
}

bool StepController::command(double v, double w, double now) {
  if (!std::isfinite(v) || !std::isfinite(w)) {
    stop();
    return false;
  }
  cmd_v_ = clamp(v, -p_.max_linear, p_.max_linear);
  cmd_w_ = clamp(w, -p_.max_angular, p_.max_angular);
  cmd_time_ = now;
  if (cmd_v_ == 0 && cmd_w_ == 0) stop();
  return true;
}

void StepController::stop() {
  driver_.stop();
  if (phase_ == Phase::kPulse) phase_ = Phase::kIdle;
  cmd_v_ = cmd_w_ = 0;
  last_v_ = last_w_ = 0;
}

void StepController::start_pulse(double now) {
  // The acceleration limit holds from pulse to pulse (a pulse is one velocity).
  const double dt = p_.step_duration + p_.step_pause;
  const double v = clamp(cmd_v_, last_v_ - p_.max_linear_accel * dt, last_v_ + p_.max_linear_accel * dt);
  const double w = clamp(cmd_w_, last_w_ - p_.max_angular_accel * dt, last_w_ + p_.max_angular_accel * dt);
  // Pure rotations run slower: the scale applies to the wheel speeds, above
  // the deadband, so a slow spin still turns the wheels.
  const double spin = (std::abs(v) < 1e-9 && std::abs(w) > 1e-9) ? p_.rotation_duty_scale : 1.0;
  const double left = duty_for(spin * (v - w * p_.wheel_separation / 2), p_.trim_left);
  const double right = duty_for(spin * (v + w * p_.wheel_separation / 2), p_.trim_right);
  driver_.set(left, right);
  // What the calibration says these duties do (rotation scaling, deadband, saturation included).
  const double vl = speed_for(left, p_.trim_left), vr = speed_for(right, p_.trim_right);
  current_ = {(vl + vr) / 2, (vr - vl) / p_.wheel_separation, 0};
  last_v_ = v;
  last_w_ = w;
  phase_ = Phase::kPulse;
  pulse_start_ = now;
  phase_end_ = now + p_.step_duration;
}

bool StepController::tick(double now, ExecutedStep& finished) {
  const bool fresh = now - cmd_time_ <= p_.cmd_timeout;
  bool ended = false;
  if (phase_ == Phase::kPulse && (!fresh || now >= phase_end_)) {
    driver_.stop();
    finished = current_;
    finished.duration = std::min(now, phase_end_) - pulse_start_;
    ended = true;
    if (!fresh) {  // watchdog: no command lately
      phase_ = Phase::kIdle;
      last_v_ = last_w_ = 0;
    } else {
      phase_ = Phase::kPause;
      phase_end_ += p_.step_pause;
    }
  }
  if (phase_ == Phase::kPause && now >= phase_end_) phase_ = Phase::kIdle;
  if (phase_ == Phase::kIdle && fresh && (cmd_v_ != 0 || cmd_w_ != 0)) start_pulse(now);
  if (phase_ == Phase::kIdle && !fresh) last_v_ = last_w_ = 0;
  return ended;
}

}  // namespace alphanav::components

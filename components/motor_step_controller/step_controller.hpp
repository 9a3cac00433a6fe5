// Velocity commands → calibrated open-loop step movements (the seed paper's
// motion_driver). AlphaBot2 has no encoders: a command becomes a pulse of
// `step_duration` at the duty the calibration says gives that wheel speed,
// then `step_pause` with the motors off, and again while commands keep coming.
//
//   cmd (v [m/s], w [rad/s]) → clamp to max_linear/max_angular → acceleration
//   limit → wheel speeds v ∓ w·L/2 → duty = sign·(min_duty + (1 − min_duty)·|s|/max_wheel_speed)·trim
//   (pure rotations: wheel speeds × rotation_duty_scale) → pulse, pause, pulse, …
//
// Safety: no command for cmd_timeout → motors off within one tick; a zero
// command stops at once; NaN/inf commands are rejected; the newest command
// wins (no queue). Time is passed in, so tests run without sleeping.
#pragma once

#include <cmath>
#include <string>

#include "alphanav/hardware/motor_driver.hpp"

namespace alphanav::components {

struct StepParams {
  double max_linear = 0.3;                   ///< [m/s]
  double max_angular = 2.0;                  ///< [rad/s]
  double max_linear_accel = 1.0;             ///< [m/s²]
  double max_angular_accel = 6.0;            ///< [rad/s²]
  double step_duration = 0.1;                ///< [s] pulse
  double step_pause = 0.05;                  ///< [s] motors off between pulses
  double wheel_separation = 0.088;           ///< [m] track width L
  double max_wheel_speed = 0.5;              ///< [m/s] at full duty (calibrate)
  double min_duty = 0.2;                     ///< deadband: the smallest duty that turns a wheel
  double trim_left = 1.0, trim_right = 1.0;  ///< per-wheel duty factors (calibrate)
  double rotation_duty_scale = 0.6;          ///< pure rotations run slower (visual odometry keeps up)
  double cmd_timeout = 0.5;                  ///< [s]
};

/// What the robot did during one pulse, by the calibration (dead reckoning).
struct ExecutedStep {
  double v = 0, w = 0;  ///< [m/s], [rad/s]
  double duration = 0;  ///< [s]
};

class StepController {
 public:
  StepController(StepParams p, hardware::MotorDriver& driver) : p_(p), driver_(driver) {}
  ~StepController() { driver_.stop(); }

  /// Latest command at time `now` [s]. Returns false (and stops) for a
  /// non-finite one. A zero command stops the motors at once.
  bool command(double v, double w, double now);
  /// Advances the step machine to `now`; returns the step that just ended, if any.
  bool tick(double now, ExecutedStep& finished);
  /// Motors off now (shutdown, e-stop); a new command is needed to move.
  void stop();
  bool moving() const { return phase_ == Phase::kPulse; }
  /// The latest command is at most cmd_timeout old at `now` [s].
  bool fresh(double now) const { return now - cmd_time_ <= p_.cmd_timeout; }
  /// The latest command asks for motion (not a zero Twist, not a stop()).
  bool commanded_motion() const { return cmd_v_ != 0 || cmd_w_ != 0; }
  /// [s] when the latest command was given (its `now`).
  double command_time() const { return cmd_time_; }
  /// Duty for a wheel speed [m/s] on one side (trim included), and back.
  double duty_for(double speed, double trim) const;
  double speed_for(double duty, double trim) const;

 private:
  enum class Phase { kIdle, kPulse, kPause };
  void start_pulse(double now);
  StepParams p_;
  hardware::MotorDriver& driver_;
  Phase phase_ = Phase::kIdle;
  double phase_end_ = 0;
  double cmd_v_ = 0, cmd_w_ = 0, cmd_time_ = -1e9;
  double last_v_ = 0, last_w_ = 0;  // of the last pulse, for the acceleration limit
  ExecutedStep current_;
  double pulse_start_ = 0;
};

}  // namespace alphanav::components

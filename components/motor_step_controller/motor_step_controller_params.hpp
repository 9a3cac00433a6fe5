// The motor_step_controller's parameters, declared in one function per struct
// (as Nav2's ParameterHandler). The step model's StepParams is the pure core's
// (step_controller.hpp knows nothing of the runtime); declaring it is the
// adapter's job. The backends' parameters (tb6612.*, sim.*, estop_*) are
// declared only for the backend chosen, so each has its own function.
#pragma once

#include <cstdint>
#include <string>

#include "alphanav/hardware/sim_hardware.hpp"
#include "alphanav/hardware/tb6612.hpp"
#include "alphanav/runtime/parameters.hpp"
#include "step_controller.hpp"

namespace alphanav::components {

inline StepParams declare_step_params(const runtime::ParameterScope& p) {
  using runtime::describe;
  StepParams out;
  out.max_linear = p.declare("max_linear", out.max_linear, describe("[m/s]").range(0.0, 5.0));
  out.max_angular = p.declare("max_angular", out.max_angular, describe("[rad/s]").range(0.0, 20.0));
  out.max_linear_accel = p.declare("max_linear_accel", out.max_linear_accel, describe("[m/s^2]").range(0.01, 100.0));
  out.max_angular_accel =
      p.declare("max_angular_accel", out.max_angular_accel, describe("[rad/s^2]").range(0.01, 500.0));
  out.step_duration = p.declare("step_duration", out.step_duration, describe("pulse [s]").range(0.005, 5.0));
  out.step_pause = p.declare("step_pause", out.step_pause, describe("pause between pulses [s]").range(0.0, 5.0));
  out.wheel_separation =
      p.declare("wheel_separation", out.wheel_separation, describe("track width [m]").range(0.01, 2.0));
  out.max_wheel_speed =
      p.declare("max_wheel_speed", out.max_wheel_speed, describe("at full duty [m/s]").range(0.01, 10.0));
  out.min_duty = p.declare("min_duty", out.min_duty,
                           describe("deadband: the smallest duty that turns a wheel [0-1]").range(0.0, 0.95));
  out.trim_left = p.declare("trim_left", out.trim_left, describe("left duty factor").range(0.5, 1.5));
  out.trim_right = p.declare("trim_right", out.trim_right, describe("right duty factor").range(0.5, 1.5));
  out.rotation_duty_scale = p.declare("rotation_duty_scale", out.rotation_duty_scale,
                                      describe("wheel speed factor of pure rotations").range(0.05, 1.0));
  out.cmd_timeout = p.declare("cmd_timeout", out.cmd_timeout,
                              describe("motors off without a cmd_vel this long [s]").range(0.01, 10.0));
  return out;
}

/// The TB6612 on libgpiod (driver tb6612), under "tb6612".
inline hardware::Tb6612Config declare_tb6612_params(const runtime::ParameterScope& p) {
  using runtime::describe;
  hardware::Tb6612Config out;
  out.chip = p.declare("chip", out.chip, describe("gpiochip0 on a Pi 4, gpiochip4 on a Pi 5"));
  auto pin = [&](const char* name, unsigned def) {
    return static_cast<unsigned>(p.declare<std::int64_t>(name, def, describe("BCM line").range(0.0, 511.0)));
  };
  out.ain1 = pin("ain1", out.ain1);
  out.ain2 = pin("ain2", out.ain2);
  out.pwma = pin("pwma", out.pwma);
  out.bin1 = pin("bin1", out.bin1);
  out.bin2 = pin("bin2", out.bin2);
  out.pwmb = pin("pwmb", out.pwmb);
  out.left_is_channel_a =
      p.declare("left_is_channel_a", out.left_is_channel_a, describe("the left motor is on AIN1/AIN2/PWMA"));
  out.invert_left = p.declare("invert_left", out.invert_left, describe("reverse the left motor"));
  out.invert_right = p.declare("invert_right", out.invert_right, describe("reverse the right motor"));
  out.pwm_frequency = p.declare("pwm_frequency", out.pwm_frequency, describe("[Hz]").range(10.0, 20000.0));
  out.hw_pwm_chip = static_cast<int>(p.declare<std::int64_t>(
      "hw_pwm_chip", -1, describe("sysfs pwmchip for PWMA/PWMB (-1: software PWM)").range(-1.0, 64.0)));
  out.hw_pwm_channel_a = static_cast<int>(
      p.declare<std::int64_t>("hw_pwm_channel_a", 0, describe("sysfs pwm channel of PWMA").range(0.0, 64.0)));
  out.hw_pwm_channel_b = static_cast<int>(
      p.declare<std::int64_t>("hw_pwm_channel_b", 1, describe("sysfs pwm channel of PWMB").range(0.0, 64.0)));
  return out;
}

/// The simulated motors (driver sim), under "sim": the robot they belong to
/// (the simulator's sim.robot) and their true model, which the calibration
/// (max_wheel_speed, min_duty, trims) tries to match; defaults are the calibration's.
struct SimMotorsParams {
  std::string robot = "alphabot2";
  hardware::SimMotorParams model;
};

inline SimMotorsParams declare_sim_motors_params(const runtime::ParameterScope& p, const StepParams& calibration) {
  using runtime::describe;
  SimMotorsParams out;
  out.model.max_wheel_speed = p.declare("max_wheel_speed", calibration.max_wheel_speed,
                                        describe("true speed at full duty [m/s]").range(0.01, 10.0));
  out.model.deadband = p.declare("deadband", calibration.min_duty, describe("true deadband (duty)").range(0.0, 0.95));
  out.model.time_constant =
      p.declare("time_constant", out.model.time_constant, describe("motor lag [s]").range(1e-4, 5.0));
  out.model.gain_left = p.declare("gain_left", out.model.gain_left, describe("true/ideal left speed").range(0.1, 2.0));
  out.model.gain_right =
      p.declare("gain_right", out.model.gain_right, describe("true/ideal right speed").range(0.1, 2.0));
  out.robot = p.declare("robot", out.robot, describe("the simulated robot to drive (the simulator's sim.robot)"));
  return out;
}

/// Every parameter of the node but the backends' own (declared once the backend is known).
struct MotorStepControllerParams {
  StepParams step;
  double tick_period = 0.005;  ///< [s] step machine period
  std::string driver = "sim";  ///< "sim" or "tb6612"
  std::string estop = "none";  ///< "none", "ir_gpio" or "sim"
  bool publish_tf = false;
  double cmd_max_age = 0.5;  ///< [s] a cmd_vel written longer ago than this (DDS source time) is dropped; 0: no check
  std::string odom_frame = "odom";
  std::string robot_base_frame = "base_link";
};

inline MotorStepControllerParams declare_motor_step_controller_params(const runtime::ParameterScope& p) {
  using runtime::describe;
  p.renamed("base_frame", "robot_base_frame");
  MotorStepControllerParams out;
  out.step = declare_step_params(p);
  out.tick_period = p.declare("tick_period", out.tick_period, describe("step machine period [s]").range(0.001, 0.1));
  out.driver = p.declare("driver", out.driver, describe("motor backend").choices({"sim", "tb6612"}));
  out.publish_tf = p.declare("publish_tf", out.publish_tf, describe("also publish odom -> base_link on /tf"));
  out.cmd_max_age = p.declare(
      "cmd_max_age", out.cmd_max_age,
      describe("[s] drop a cmd_vel written longer ago than this (the writer's source timestamp: the hosts' clocks "
               "must agree to better than this; 0: no check)")
          .range(0.0, 10.0));
  out.odom_frame = p.declare("odom_frame", out.odom_frame, describe("frame of the odometry"));
  out.robot_base_frame =
      p.declare("robot_base_frame", out.robot_base_frame, describe("the robot's base frame (the odometry's child)"));
  out.estop = p.declare("estop", out.estop,
                        describe("emergency stop input: the front IR sensors").choices({"none", "ir_gpio", "sim"}));
  return out;
}

/// The front IR sensors on GPIO (estop ir_gpio).
struct IrGpioParams {
  std::string chip = "gpiochip0";
  unsigned left_line = 19, right_line = 16;  ///< BCM
};

inline IrGpioParams declare_ir_gpio_params(const runtime::ParameterScope& p) {
  using runtime::describe;
  IrGpioParams out;
  out.chip = p.declare("estop_chip", out.chip, describe("gpiochip of the IR sensors"));
  out.left_line = static_cast<unsigned>(
      p.declare<std::int64_t>("estop_left_line", out.left_line, describe("BCM line").range(0.0, 511.0)));
  out.right_line = static_cast<unsigned>(
      p.declare<std::int64_t>("estop_right_line", out.right_line, describe("BCM line").range(0.0, 511.0)));
  return out;
}

}  // namespace alphanav::components

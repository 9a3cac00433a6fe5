// The simulated robot's devices, shared by name inside one process: the
// motor controller drives `motors`, the simulator advances them and reads the
// wheel speeds, and sets `ir` from its world. (Components run composed in
// one container, so this is how the sim twins meet without DDS.)
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "alphanav/hardware/ir_sensors.hpp"
#include "alphanav/hardware/sim_motor_driver.hpp"

namespace alphanav::hardware {

struct SimRobot {
  std::shared_ptr<SimMotorDriver> motors;
  std::shared_ptr<SimObstacleSensors> ir = std::make_shared<SimObstacleSensors>();
};

/// The robot named `name`; its motors are created with `params` the first time.
inline SimRobot& sim_robot(const std::string& name, const SimMotorParams& params = {}) {
  static std::mutex m;
  static std::map<std::string, SimRobot> robots;
  std::lock_guard<std::mutex> lock(m);
  SimRobot& r = robots[name];
  if (!r.motors) r.motors = std::make_shared<SimMotorDriver>(params);
  return r;
}

}  // namespace alphanav::hardware

// The simulated robot's devices, shared by name inside one process: the
// motor controller drives `motors`, the simulator advances them and reads the
// wheel speeds, and sets `ir` from its world. (Components run composed in
// one container, so this is how the sim twins meet without DDS.)
//
// The motor model has one owner: whoever drives the motors (the motor
// controller's `sim.*` parameters) sets it with own_sim_motors(); everyone
// else only attaches by name with sim_robot(), in any order, and sees the
// owner's model. A second owner of the same robot with a different model is
// an error naming both (two launch entries that disagree about one robot).
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "alphanav/hardware/ir_sensors.hpp"
#include "alphanav/hardware/sim_motor_driver.hpp"

namespace alphanav::hardware {

struct SimRobot {
  std::shared_ptr<SimMotorDriver> motors = std::make_shared<SimMotorDriver>();
  std::shared_ptr<SimObstacleSensors> ir = std::make_shared<SimObstacleSensors>();
};

/// The robot named `name`, created (motors with the default model) if nobody
/// has asked for it yet. Attaching never changes the motor model.
SimRobot& sim_robot(const std::string& name);

/// Another owner set a different motor model for the same robot.
class SimMotorsConflict : public HardwareError {
 public:
  SimMotorsConflict(std::string robot, std::string other_owner, std::vector<SimMotorParamDifference> differences);
  const std::string& robot() const { return robot_; }
  const std::string& other_owner() const { return other_owner_; }
  /// a = this owner's value, b = the other owner's.
  const std::vector<SimMotorParamDifference>& differences() const { return differences_; }

 private:
  std::string robot_, other_owner_;
  std::vector<SimMotorParamDifference> differences_;
};

/// Ownership of one robot's motor model, held for as long as the owner lives;
/// the destructor releases it (a later owner may then set another model).
class SimMotorsOwnership {
 public:
  SimMotorsOwnership(const SimMotorsOwnership&) = delete;
  SimMotorsOwnership& operator=(const SimMotorsOwnership&) = delete;
  ~SimMotorsOwnership();
  SimRobot& robot() const { return robot_; }

 private:
  friend std::unique_ptr<SimMotorsOwnership> own_sim_motors(const std::string&, const SimMotorParams&,
                                                            const std::string&);
  SimMotorsOwnership(std::string name, std::string owner, SimRobot& robot)
      : name_(std::move(name)), owner_(std::move(owner)), robot_(robot) {}
  std::string name_, owner_;
  SimRobot& robot_;
};

/// Sets the motor model of robot `name` on behalf of `owner` (a description
/// for messages, e.g. "node /motor_step_controller"). Several owners with the
/// same model share it; a different model while another owner lives throws
/// SimMotorsConflict (and changes nothing).
std::unique_ptr<SimMotorsOwnership> own_sim_motors(const std::string& name, const SimMotorParams& params,
                                                   const std::string& owner);

}  // namespace alphanav::hardware

#include "alphanav/hardware/sim_hardware.hpp"

#include <algorithm>
#include <map>
#include <mutex>

namespace alphanav::hardware {

namespace {
struct Entry {
  SimRobot robot;
  std::vector<std::string> owners;  // living owners, first one named in conflicts
  SimMotorParams params;            // valid while owners is not empty
};

struct Registry {
  std::mutex mutex;
  std::map<std::string, Entry> robots;  // node-based: references stay valid
};

Registry& registry() {
  static Registry r;
  return r;
}
}  // namespace

SimRobot& sim_robot(const std::string& name) {
  auto& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  return r.robots[name].robot;
}

SimMotorsConflict::SimMotorsConflict(std::string robot, std::string other_owner,
                                     std::vector<SimMotorParamDifference> differences)
    : HardwareError("the simulated robot '" + robot + "' already has a different motor model, set by " + other_owner),
      robot_(std::move(robot)),
      other_owner_(std::move(other_owner)),
      differences_(std::move(differences)) {}

std::unique_ptr<SimMotorsOwnership> own_sim_motors(const std::string& name, const SimMotorParams& params,
                                                   const std::string& owner) {
  auto& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  Entry& e = r.robots[name];
  if (!e.owners.empty()) {
    auto d = differences(params, e.params);
    if (!d.empty()) throw SimMotorsConflict(name, e.owners.front(), std::move(d));
  } else {
    e.params = params;
    e.robot.motors->configure(params);
  }
  e.owners.push_back(owner);
  return std::unique_ptr<SimMotorsOwnership>(new SimMotorsOwnership(name, owner, e.robot));
}

SimMotorsOwnership::~SimMotorsOwnership() {
  auto& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  auto& owners = r.robots[name_].owners;
  const auto it = std::find(owners.begin(), owners.end(), owner_);
  if (it != owners.end()) owners.erase(it);
}

}  // namespace alphanav::hardware

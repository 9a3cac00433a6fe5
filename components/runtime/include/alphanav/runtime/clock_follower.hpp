// use_sim_time: a process that does not run the simulator takes its node time
// from /clock (rosgraph_msgs/Clock), so its stamps, timers and timeouts agree
// with the simulator's process. Between /clock messages the node clock runs on
// at its own time_scale, so give every process of a run the same time_scale.
// As in ROS 2, time is not valid before the first /clock message: the
// container starts its components only once one has arrived (wait_first), so
// a process started before the simulator does not stamp or judge ages on a
// clock of its own.
#pragma once

#include <atomic>
#include <chrono>
#include <memory>

#include "alphanav/runtime/node.hpp"

namespace rosgraph_msgs::msg {
class Clock;
}

namespace alphanav::runtime {

class ClockFollower : public Node {
 public:
  explicit ClockFollower(std::shared_ptr<Context> context = nullptr);
  /// Blocks until the first /clock message has been followed (true), or a
  /// shutdown is requested (false); logs every `remind` while it waits.
  bool wait_first(std::chrono::steady_clock::duration remind = std::chrono::seconds(5));

 private:
  void on_clock(const rosgraph_msgs::msg::Clock& m);
  std::shared_ptr<SubscriptionBase> sub_;
  std::atomic<bool> followed_{false};
};

}  // namespace alphanav::runtime

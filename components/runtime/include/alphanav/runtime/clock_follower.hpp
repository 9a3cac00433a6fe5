// use_sim_time: a process that does not run the simulator takes its node time
// from /clock (rosgraph_msgs/Clock), so its stamps, timers and timeouts agree
// with the simulator's process. Between /clock messages the node clock runs on
// at its own time_scale, so give every process of a run the same time_scale.
#pragma once

#include <memory>

#include "alphanav/runtime/node.hpp"

namespace rosgraph_msgs::msg {
class Clock;
}

namespace alphanav::runtime {

class ClockFollower : public Node {
 public:
  explicit ClockFollower(std::shared_ptr<Context> context = nullptr);

 private:
  void on_clock(const rosgraph_msgs::msg::Clock& m);
  std::shared_ptr<SubscriptionBase> sub_;
  bool first_ = true;
};

}  // namespace alphanav::runtime

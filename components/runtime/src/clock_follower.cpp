#include "alphanav/runtime/clock_follower.hpp"

#include <rosgraph_msgs/msg/Clock.h>

#include <thread>

#include "alphanav/runtime/clock.hpp"

namespace alphanav::runtime {

namespace {
NodeOptions follower_options(std::shared_ptr<Context> context) {
  NodeOptions o;
  o.name = "alphanav_clock_follower";
  o.context = std::move(context);
  return o;
}
}  // namespace

ClockFollower::ClockFollower(std::shared_ptr<Context> context) : Node(follower_options(std::move(context))) {
  sub_ = create_subscription<rosgraph_msgs::msg::Clock>("/clock", QoS::clock(),
                                                        [this](const rosgraph_msgs::msg::Clock& m) { on_clock(m); });
}

void ClockFollower::on_clock(const rosgraph_msgs::msg::Clock& m) {
  const std::int64_t ns = static_cast<std::int64_t>(m.clock().sec()) * 1000000000 + m.clock().nanosec();
  node_clock::follow(ns);
  if (!followed_.exchange(true))
    logger().info("following /clock (use_sim_time), time_scale " + std::to_string(node_clock::time_scale()));
}

bool ClockFollower::wait_first(std::chrono::steady_clock::duration remind) {
  auto next = std::chrono::steady_clock::now() + remind;
  while (!followed_.load()) {
    if (shutdown_requested()) return false;
    if (std::chrono::steady_clock::now() >= next) {
      logger().info("use_sim_time: waiting for /clock (is the simulator running, on this ROS_DOMAIN_ID?)");
      next += remind;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

}  // namespace alphanav::runtime

// talker: publishes std_msgs/String "Hello World: N" on `chatter`, like the
// ROS 2 demo_nodes_cpp talker. The first component, and the smallest example
// of how one is written.
#include <std_msgs/msg/String.h>

#include "alphanav/runtime/component.hpp"

namespace alphanav::components {

class Talker : public runtime::Node {
 public:
  explicit Talker(runtime::NodeOptions options) : Node(std::move(options)) {
    const double period = declare_parameter("period", 1.0, {"seconds between messages [s]", 0.001, 3600.0, {}});
    text_ = declare_parameter<std::string>("message", "Hello World", {"text before the counter", {}, {}, {}});
    max_count_ = declare_parameter<std::int64_t>("max_count", 0, {"stop after this many (0: never)", 0.0, {}, {}});
    publisher_ = create_publisher<std_msgs::msg::String>("chatter", runtime::QoS::default_profile());
    timer_ = create_timer(std::chrono::duration<double>(period), [this] { tick(); });
  }

 private:
  void tick() {
    std_msgs::msg::String msg;
    msg.data(text_ + ": " + std::to_string(++count_));
    logger().info("Publishing: '" + msg.data() + "'");
    publisher_->publish(msg);
    if (max_count_ > 0 && count_ >= max_count_) {
      timer_->cancel();
      runtime::request_shutdown("talker published max_count messages");
    }
  }

  std::string text_;
  std::int64_t max_count_ = 0;
  std::int64_t count_ = 0;
  std::shared_ptr<runtime::Publisher<std_msgs::msg::String>> publisher_;
  std::unique_ptr<runtime::Timer> timer_;
};

}  // namespace alphanav::components

ALPHANAV_REGISTER_COMPONENT(alphanav::components::Talker, "talker")

// listener: logs every std_msgs/String heard on `chatter`, like the ROS 2
// demo_nodes_cpp listener.
#include <std_msgs/msg/String.h>

#include "alphanav/runtime/component.hpp"

namespace alphanav::components {
namespace {

struct ListenerParams {
  std::int64_t expected_count = 0;  ///< shut the process down after hearing this many (0: never)
};

ListenerParams declare_listener_params(const runtime::ParameterScope& p) {
  ListenerParams out;
  out.expected_count =
      p.declare("expected_count", out.expected_count,
                runtime::describe("shut the process down after hearing this many (0: never)").at_least(0));
  return out;
}

}  // namespace

class Listener : public runtime::Node {
 public:
  explicit Listener(runtime::NodeOptions options)
      : Node(std::move(options)), expected_(declare_listener_params(parameters().scope()).expected_count) {
    subscription_ = create_subscription<std_msgs::msg::String>(
        "chatter", runtime::QoS::default_profile(), [this](const std_msgs::msg::String& msg) {
          logger().info("I heard: [" + msg.data() + "]");
          if (expected_ > 0 && ++heard_ == expected_) runtime::request_shutdown("listener heard expected_count");
        });
  }

 private:
  std::int64_t expected_ = 0;
  std::int64_t heard_ = 0;
  std::shared_ptr<runtime::Subscription<std_msgs::msg::String>> subscription_;
};

}  // namespace alphanav::components

ALPHANAV_REGISTER_COMPONENT(alphanav::components::Listener, "listener")

// talker: publishes std_msgs/String "Hello World: N" on `chatter`, like the
// ROS 2 demo_nodes_cpp talker. The first component, and the smallest example
// of how one is written: its parameters declared in one function, and two
// of them dynamic (`ros2 param set /talker message Hi` takes effect at the
// next message, a new period at once).
#include <std_msgs/msg/String.h>

#include "alphanav/runtime/component.hpp"

namespace alphanav::components {
namespace {

struct TalkerParams {
  double period = 1.0;                  ///< [s] between messages
  std::string message = "Hello World";  ///< text before the counter
  std::int64_t max_count = 0;           ///< stop after this many (0: never)
};

// Every parameter of the struct in one place, with its default (the struct's)
// and range, as Nav2's ParameterHandler declares a plugin's parameters.
TalkerParams declare_talker_params(const runtime::ParameterScope& p) {
  TalkerParams out;
  out.period =
      p.declare("period", out.period, runtime::describe("[s] between messages").range(0.001, 3600.0).dynamic());
  out.message = p.declare("message", out.message, runtime::describe("text before the counter").dynamic());
  out.max_count =
      p.declare("max_count", out.max_count, runtime::describe("stop after this many (0: never)").at_least(0));
  return out;
}

}  // namespace

class Talker : public runtime::Node {
 public:
  explicit Talker(runtime::NodeOptions options)
      : Node(std::move(options)), params_(declare_talker_params(parameters().scope())) {
    publisher_ = create_publisher<std_msgs::msg::String>("chatter", runtime::QoS::default_profile());
    timer_ = create_timer(std::chrono::duration<double>(params_.period), [this] { tick(); });
    on_set_ = on_set_parameters([this](const std::vector<runtime::ParameterChange>& changes) {
      for (const auto& c : changes) {
        if (c.name == "message") params_.message = std::get<std::string>(c.value);
        if (c.name == "period") {
          params_.period = std::get<double>(c.value);
          timer_ = create_timer(std::chrono::duration<double>(params_.period), [this] { tick(); });
        }
      }
      return std::string();  // both are valid whenever the declared checks pass
    });
  }

 private:
  void tick() {
    std_msgs::msg::String msg;
    msg.data(params_.message + ": " + std::to_string(++count_));
    logger().info("Publishing: '" + msg.data() + "'");
    publisher_->publish(msg);
    if (params_.max_count > 0 && count_ >= params_.max_count) {
      timer_->cancel();
      runtime::request_shutdown("talker published max_count messages");
    }
  }

  TalkerParams params_;
  std::int64_t count_ = 0;
  std::shared_ptr<runtime::Publisher<std_msgs::msg::String>> publisher_;
  std::unique_ptr<runtime::Timer> timer_;
  runtime::SetParametersHandle on_set_;  // last: no set reaches the members after they are gone
};

}  // namespace alphanav::components

ALPHANAV_REGISTER_COMPONENT(alphanav::components::Talker, "talker")

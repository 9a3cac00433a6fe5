// /tf and /tf_static into a node's TransformBuffer, as tf2_ros' TransformListener
// feeds tf2: what tf2 would refuse is dropped with one throttled warning naming
// the topic, the publisher and the transform; a frame that two publishers set
// (two simulators or localizers on one ROS_DOMAIN_ID) is said once, naming both
// nodes (it waits up to kNameWait for the graph to know them, then names the
// writers).
#pragma once

#include <algorithm>
#include <chrono>
#include <map>
#include <string>
#include <tuple>

#include <tf2_msgs/msg/TFMessage.h>

#include "alphanav/runtime/node.hpp"
#include "alphanav/tf_buffer/transform_buffer.hpp"

namespace alphanav::components {

class TfIntake {
 public:
  /// How long [wall] a conflict waits for ros_discovery_info to name both nodes.
  static constexpr std::chrono::seconds kNameWait{3};

  TfIntake(runtime::Node& node, tf_buffer::TransformBuffer& buffer) : node_(node), buffer_(buffer) {}

  /// Subscribes the node to /tf and /tf_static (latched), each message add()ed
  /// here: tf2_ros::TransformListener's two subscriptions.
  void subscribe() {
    tf_ = node_.create_subscription<tf2_msgs::msg::TFMessage>(
        "/tf", runtime::QoS::default_profile(),
        [this](const tf2_msgs::msg::TFMessage& m, const runtime::MessageInfo& i) { add(tf_->topic(), m, i, false); });
    tf_static_ = node_.create_subscription<tf2_msgs::msg::TFMessage>(
        "/tf_static", runtime::QoS::latched(),
        [this](const tf2_msgs::msg::TFMessage& m, const runtime::MessageInfo& i) {
          add(tf_static_->topic(), m, i, true);
        });
  }

  /// Takes `m`, received on `topic` (/tf, or /tf_static when `is_static`).
  void add(const std::string& topic, const tf2_msgs::msg::TFMessage& m, const runtime::MessageInfo& info,
           bool is_static) {
    const auto report = buffer_.set(m, is_static, info.publisher);
    if (report.rejected > 0)
      node_.warn_dropped(
          topic, info,
          report.rejected_why + (report.rejected > 1 ? " (and " + std::to_string(report.rejected - 1) + " more)" : ""));
    for (const auto& c : report.conflicts) {
      const auto key = std::make_tuple(c.child, std::min(c.other, info.publisher), std::max(c.other, info.publisher));
      const auto now = std::chrono::steady_clock::now();
      const auto it = conflicts_.try_emplace(key, Conflict{now, false}).first;
      if (it->second.warned) continue;
      const bool named = !node_.publisher_node(c.other).empty() && !node_.publisher_node(info.publisher).empty();
      if (!named && now - it->second.first_seen < kNameWait) continue;
      it->second.warned = true;
      node_.logger().warn("two publishers set '" + c.parent + "' -> '" + c.child + "' on " + topic + ": " +
                          node_.describe_publisher(c.other) + " and " + node_.describe_publisher(info.publisher) +
                          "; is another robot or simulator on this ROS_DOMAIN_ID?");
    }
  }

 private:
  runtime::Node& node_;
  tf_buffer::TransformBuffer& buffer_;
  struct Conflict {
    std::chrono::steady_clock::time_point first_seen;
    bool warned;
  };
  std::map<std::tuple<std::string, runtime::Gid, runtime::Gid>, Conflict> conflicts_;  // each pair once per frame
  std::shared_ptr<runtime::Subscription<tf2_msgs::msg::TFMessage>> tf_, tf_static_;
};

}  // namespace alphanav::components

// ROS 2 names: validation, expansion and the DDS mangling rmw_fastrtps uses.
//   topic  /ns/x          -> DDS topic rt/ns/x
//   service /s            -> rq/sRequest and rr/sReply
#pragma once

#include <string>
#include <string_view>

namespace alphanav::runtime {

/// Throws InvalidName unless `name` is a valid ROS 2 node name ([A-Za-z_][A-Za-z0-9_]*).
void validate_node_name(std::string_view name);

/// Throws InvalidName unless `ns` is a valid absolute namespace ("/" or "/a/b").
void validate_namespace(std::string_view ns);

/// Throws InvalidName unless `name` is a valid (possibly relative or ~) topic name.
void validate_topic_name(std::string_view name);

/// Normalises a user-given namespace: "" -> "/", "a" -> "/a", strips a trailing "/".
std::string normalize_namespace(std::string_view ns);

/// Fully qualified node name: "/" + name or ns + "/" + name.
std::string node_fqn(std::string_view ns, std::string_view node_name);

/// Expands a topic/service name against a node as rcl does: "~" -> node FQN,
/// relative -> namespace-prefixed, {node} and {ns} substitutions. The result is
/// validated and absolute.
std::string expand_topic_name(std::string_view name, std::string_view node_name, std::string_view node_namespace);

/// DDS topic of ROS topic `fqn` (absolute): "rt" + fqn.
std::string dds_topic_name(std::string_view fqn);
/// DDS request topic of ROS service `fqn`: "rq" + fqn + "Request".
std::string dds_request_topic(std::string_view fqn);
/// DDS reply topic of ROS service `fqn`: "rr" + fqn + "Reply".
std::string dds_reply_topic(std::string_view fqn);

/// "pkg/msg/T" -> "pkg::msg::dds_::T_" (what fastddsgen -typeros2 registers).
std::string dds_type_name(std::string_view ros_type);
/// Inverse of dds_type_name; returns the input unchanged when it is not mangled.
std::string ros_type_name(std::string_view dds_type);

/// True when `s` ends with `tail` ("/planner/get_parameters", "/get_parameters").
bool has_suffix(std::string_view s, std::string_view tail);

/// A node's logger name as rclcpp makes it: the namespace without its leading
/// '/', '/' as '.', then the name ("/nav/planner_server" → "nav.planner_server").
std::string node_logger_name(const std::string& ns, const std::string& name);

}  // namespace alphanav::runtime

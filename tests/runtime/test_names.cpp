#include <catch2/catch.hpp>

#include "alphanav/runtime/errors.hpp"
#include "alphanav/runtime/names.hpp"

using namespace alphanav::runtime;

TEST_CASE("node names follow the ROS 2 rules") {
  CHECK_NOTHROW(validate_node_name("talker"));
  CHECK_NOTHROW(validate_node_name("_private2"));
  CHECK_THROWS_AS(validate_node_name(""), InvalidName);
  CHECK_THROWS_AS(validate_node_name("2fast"), InvalidName);
  CHECK_THROWS_AS(validate_node_name("has space"), InvalidName);
  CHECK_THROWS_AS(validate_node_name("a/b"), InvalidName);
  CHECK_THROWS_WITH(validate_node_name("bad-name"), Catch::Contains("bad-name"));
}

TEST_CASE("namespaces are normalised and validated") {
  CHECK(normalize_namespace("") == "/");
  CHECK(normalize_namespace("/") == "/");
  CHECK(normalize_namespace("robot1") == "/robot1");
  CHECK(normalize_namespace("/robot1/") == "/robot1");
  CHECK_THROWS_AS(normalize_namespace("/a//b"), InvalidName);
  CHECK_THROWS_AS(normalize_namespace("/1a"), InvalidName);
  CHECK(node_fqn("/", "talker") == "/talker");
  CHECK(node_fqn("/robot1", "talker") == "/robot1/talker");
}

TEST_CASE("topic names expand like rcl") {
  CHECK(expand_topic_name("chatter", "talker", "/") == "/chatter");
  CHECK(expand_topic_name("chatter", "talker", "/robot1") == "/robot1/chatter");
  CHECK(expand_topic_name("/chatter", "talker", "/robot1") == "/chatter");
  CHECK(expand_topic_name("~/stats", "planner", "/robot1") == "/robot1/planner/stats");
  CHECK(expand_topic_name("~", "planner", "/") == "/planner");
  CHECK(expand_topic_name("{node}/x", "planner", "/ns") == "/ns/planner/x");
  CHECK_THROWS_AS(expand_topic_name("a//b", "n", "/"), InvalidName);
  CHECK_THROWS_AS(expand_topic_name("9lives", "n", "/"), InvalidName);
  CHECK_THROWS_AS(expand_topic_name("trailing/", "n", "/"), InvalidName);
  CHECK_THROWS_AS(expand_topic_name("", "n", "/"), InvalidName);
}

TEST_CASE("DDS names are mangled as rmw_fastrtps does") {
  CHECK(dds_topic_name("/chatter") == "rt/chatter");
  CHECK(dds_topic_name("/robot1/costmap") == "rt/robot1/costmap");
  CHECK(dds_request_topic("/plan") == "rq/planRequest");
  CHECK(dds_reply_topic("/plan") == "rr/planReply");
  CHECK(dds_type_name("std_msgs/msg/String") == "std_msgs::msg::dds_::String_");
  CHECK(dds_type_name("nav_msgs/srv/GetPlan_Request") == "nav_msgs::srv::dds_::GetPlan_Request_");
  CHECK(ros_type_name("geometry_msgs::msg::dds_::PoseStamped_") == "geometry_msgs/msg/PoseStamped");
}

TEST_CASE("a node's logger name is rclcpp's: the namespace dotted, then the name") {
  CHECK(node_logger_name("/", "talker") == "talker");
  CHECK(node_logger_name("/nav", "planner_server") == "nav.planner_server");
  CHECK(node_logger_name("/robot1/nav", "planner_server") == "robot1.nav.planner_server");
}

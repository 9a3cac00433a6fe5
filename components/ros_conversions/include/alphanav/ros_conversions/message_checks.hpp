// Which field of an incoming message is NaN or infinite: a subscriber drops
// such a message (with Node::warn_dropped) instead of using it. Each returns
// the first bad field's name as in the message ("position.x",
// "twist.twist.angular.z", "k[4]"), or "" when every checked field is finite.
#pragma once

#include <geometry_msgs/msg/Pose.h>
#include <geometry_msgs/msg/Twist.h>
#include <nav_msgs/msg/Odometry.h>
#include <sensor_msgs/msg/CameraInfo.h>

#include <string>

namespace alphanav::ros_conversions {

std::string non_finite_field(const geometry_msgs::msg::Pose& pose);
std::string non_finite_field(const geometry_msgs::msg::Twist& twist);
/// pose.pose and twist.twist (not the covariances).
std::string non_finite_field(const nav_msgs::msg::Odometry& odom);
/// d, k, r and p.
std::string non_finite_field(const sensor_msgs::msg::CameraInfo& info);

}  // namespace alphanav::ros_conversions

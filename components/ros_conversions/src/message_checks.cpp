#include "alphanav/ros_conversions/message_checks.hpp"

#include <cmath>

namespace alphanav::ros_conversions {
namespace {

std::string vector3(const std::string& name, double x, double y, double z) {
  if (!std::isfinite(x)) return name + ".x";
  if (!std::isfinite(y)) return name + ".y";
  if (!std::isfinite(z)) return name + ".z";
  return {};
}

template <class Array>
std::string array(const std::string& name, const Array& a) {
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!std::isfinite(a[i])) return name + "[" + std::to_string(i) + "]";
  return {};
}

std::string prefixed(const std::string& prefix, std::string field) {
  return field.empty() ? field : prefix + field;
}

}  // namespace

std::string non_finite_field(const geometry_msgs::msg::Pose& pose) {
  const auto& p = pose.position();
  const auto& q = pose.orientation();
  if (auto bad = vector3("position", p.x(), p.y(), p.z()); !bad.empty()) return bad;
  if (auto bad = vector3("orientation", q.x(), q.y(), q.z()); !bad.empty()) return bad;
  if (!std::isfinite(q.w())) return "orientation.w";
  return {};
}

std::string non_finite_field(const geometry_msgs::msg::Twist& twist) {
  const auto& l = twist.linear();
  const auto& a = twist.angular();
  if (auto bad = vector3("linear", l.x(), l.y(), l.z()); !bad.empty()) return bad;
  return vector3("angular", a.x(), a.y(), a.z());
}

std::string non_finite_field(const nav_msgs::msg::Odometry& odom) {
  if (auto bad = prefixed("pose.pose.", non_finite_field(odom.pose().pose())); !bad.empty()) return bad;
  return prefixed("twist.twist.", non_finite_field(odom.twist().twist()));
}

std::string non_finite_field(const sensor_msgs::msg::CameraInfo& info) {
  if (auto bad = array("d", info.d()); !bad.empty()) return bad;
  if (auto bad = array("k", info.k()); !bad.empty()) return bad;
  if (auto bad = array("r", info.r()); !bad.empty()) return bad;
  return array("p", info.p());
}

}  // namespace alphanav::ros_conversions

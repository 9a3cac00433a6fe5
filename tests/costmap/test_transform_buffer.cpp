#include <catch2/catch.hpp>

#include <cmath>

#include "alphanav/tf_buffer/transform_buffer.hpp"

using alphanav::tf_buffer::TransformBuffer;
using alphanav::tf_buffer::TransformError;

namespace {
Eigen::Isometry3d xy_yaw(double x, double y, double yaw) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(x, y, 0)).rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return t;
}
geometry_msgs::msg::TransformStamped stamped(const std::string& parent, const std::string& child, double x, double w) {
  geometry_msgs::msg::TransformStamped t;
  t.header().frame_id(parent);
  t.header().stamp().sec(100);
  t.child_frame_id(child);
  t.transform().translation().x(x);
  t.transform().rotation().w(w);
  return t;
}
}  // namespace

TEST_CASE("lookups chain map -> odom -> base_link -> camera") {
  TransformBuffer tf;
  tf.set("map", "odom", xy_yaw(1, 0, M_PI / 2), 100.0, false);
  tf.set("odom", "base_link", xy_yaw(2, 0, 0), 100.0, false);
  tf.set("base_link", "camera_link", xy_yaw(0.1, 0, 0), 0.0, true);
  const auto t = tf.lookup("map", "camera_link", 100.2, 0.5);
  CHECK(t.translation().x() == Approx(1.0));
  CHECK(t.translation().y() == Approx(2.1));
  const auto back = tf.lookup("camera_link", "map", 100.2, 0.5);
  CHECK((back * t).isApprox(Eigen::Isometry3d::Identity()));
  CHECK(tf.lookup("map", "map", 0, 0).isApprox(Eigen::Isometry3d::Identity()));
  CHECK(tf.has_frame("odom"));
  CHECK_FALSE(tf.has_frame("laser"));
}

TEST_CASE("transform errors name the frames and what is wrong") {
  TransformBuffer tf;
  tf.set("map", "odom", xy_yaw(0, 0, 0), 100.0, false);
  tf.set("world", "base_link", xy_yaw(0, 0, 0), 100.0, false);
  CHECK_THROWS_WITH(tf.lookup("map", "base_link", 100.0, 0.5),
                    Catch::Contains("does not connect") && Catch::Contains("base_link") && Catch::Contains("world"));
  tf.set("odom", "base_link", xy_yaw(0, 0, 0), 90.0, true);  // static now: never stale
  tf.set("map", "odom", xy_yaw(0, 0, 0), 100.0, false);
  CHECK_NOTHROW(tf.lookup("map", "base_link", 100.1, 0.5));
  CHECK_THROWS_WITH(tf.lookup("map", "base_link", 103.0, 0.5),
                    Catch::Contains("map -> odom") && Catch::Contains("s old"));
}

TEST_CASE("bad or late transforms are not taken") {
  TransformBuffer tf;
  tf2_msgs::msg::TFMessage m;
  m.transforms({stamped("map", "odom", 1.0, 1.0), stamped("odom", "odom", 0, 1.0), stamped("", "x", 0, 1.0),
                stamped("odom", "base_link", NAN, 1.0), stamped("odom", "base_link", 0.0, 0.0)});
  const auto report = tf.set(m, false);
  CHECK(report.rejected == 4);
  CHECK(report.rejected_why == "transform 'odom' -> 'odom' has the frame is its own parent");
  CHECK(tf.has_frame("odom"));
  CHECK_FALSE(tf.has_frame("base_link"));
  tf.set("map", "odom", xy_yaw(5, 0, 0), 200.0, false);
  tf.set("map", "odom", xy_yaw(9, 0, 0), 150.0, false);  // out of order: older than what is held
  CHECK(tf.lookup("map", "odom", 200.0, 1.0).translation().x() == Approx(5.0));
}

TEST_CASE("a transform tf2 would refuse is refused, and the report says which and why") {
  TransformBuffer tf;
  tf2_msgs::msg::TFMessage m;
  m.transforms({stamped("odom", "base_link", INFINITY, 1.0)});
  CHECK(tf.set(m, false).rejected_why == "transform 'odom' -> 'base_link' has a translation that is not finite");
  auto twice = stamped("odom", "base_link", 0.0, 1.0);
  twice.transform().rotation().w(2.0);  // tf2: TF_DENORMALIZED_QUATERNION
  m.transforms({twice});
  CHECK_THAT(tf.set(m, false).rejected_why, Catch::Contains("not normalised") && Catch::Contains("norm 2.0"));
  auto nan_q = stamped("odom", "base_link", 0.0, 1.0);
  nan_q.transform().rotation().z(NAN);
  m.transforms({nan_q});
  CHECK_THAT(tf.set(m, false).rejected_why, Catch::Contains("rotation that is not finite"));
  CHECK_FALSE(tf.has_frame("base_link"));
}

TEST_CASE("two sources of one transform are reported, with the other source") {
  TransformBuffer tf;
  const TransformBuffer::Source a{1}, b{2};
  tf2_msgs::msg::TFMessage m;
  m.transforms({stamped("odom", "base_link", 0.0, 1.0)});
  m.transforms()[0].header().stamp().sec(100);
  CHECK(tf.set(m, false, a).conflicts.empty());
  CHECK(tf.set(m, false, a).conflicts.empty());  // the same source again: no conflict
  m.transforms()[0].header().stamp().sec(101);
  const auto report = tf.set(m, false, b);
  REQUIRE(report.conflicts.size() == 1);
  CHECK(report.conflicts[0].child == "base_link");
  CHECK(report.conflicts[0].parent == "odom");
  CHECK(report.conflicts[0].other == a);
  // A source that took over long after the other stopped (a restart) is no conflict.
  m.transforms()[0].header().stamp().sec(200);
  CHECK(tf.set(m, false, a).conflicts.empty());
  // Unknown sources (direct set() calls, Odometry) are never in conflict.
  CHECK(tf.set(m, false).conflicts.empty());
}

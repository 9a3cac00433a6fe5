// The simulator's drifting odometry and the map → odom correction.
#include <catch2/catch.hpp>
#include <cmath>

#include "simulator/odometry_drift.hpp"

using namespace alphanav::components;

TEST_CASE("without errors, odometry integrates the true motion exactly") {
  DriftingOdometry odom;
  for (int i = 0; i < 100; ++i) odom.advance(0.01, 0.0);        // 1 m straight
  for (int i = 0; i < 100; ++i) odom.advance(0.0, M_PI / 200);  // turn 90 deg
  for (int i = 0; i < 50; ++i) odom.advance(0.01, 0.0);         // 0.5 m along +y
  CHECK(odom.pose().x == Approx(1.0).margin(1e-9));
  CHECK(odom.pose().y == Approx(0.5).margin(1e-9));
  CHECK(odom.pose().yaw == Approx(M_PI / 2).margin(1e-9));
}

TEST_CASE("scale and heading errors drift as configured") {
  OdometryErrors e;
  e.linear_scale = 0.05;
  DriftingOdometry scaled(e);
  for (int i = 0; i < 200; ++i) scaled.advance(0.01, 0.0);
  CHECK(scaled.pose().x == Approx(2.1).margin(1e-9));  // 2 m driven reads 2.1 m

  e = {};
  e.yaw_per_metre = 0.1;
  DriftingOdometry creeping(e);
  for (int i = 0; i < 100; ++i) creeping.advance(0.01, 0.0);
  CHECK(creeping.pose().yaw == Approx(0.1).margin(1e-9));  // 0.1 rad after 1 m
  CHECK(creeping.pose().y > 0.04);                         // and curving left

  e = {};
  e.angular_scale = -0.1;
  DriftingOdometry turning(e);
  for (int i = 0; i < 100; ++i) turning.advance(0.0, M_PI / 100);
  CHECK(std::abs(std::remainder(turning.pose().yaw - 0.9 * M_PI, 2 * M_PI)) < 1e-9);
}

TEST_CASE("map -> odom composed with the drifting odom pose gives the true pose") {
  const PlanarPose truth{1.3, -0.4, 2.0}, odom{0.9, 0.2, -0.5};
  const PlanarPose m = map_to_odom(truth, odom);
  const double x = m.x + std::cos(m.yaw) * odom.x - std::sin(m.yaw) * odom.y;
  const double y = m.y + std::sin(m.yaw) * odom.x + std::cos(m.yaw) * odom.y;
  CHECK(x == Approx(truth.x).margin(1e-12));
  CHECK(y == Approx(truth.y).margin(1e-12));
  CHECK(std::remainder(m.yaw + odom.yaw - truth.yaw, 2 * M_PI) == Approx(0.0).margin(1e-12));
}

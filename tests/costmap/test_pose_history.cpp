// The costmap builder's pose history: each depth frame gets the pose of its stamp.
#include <catch2/catch.hpp>

#include <cmath>

#include "costmap_builder/pose_history.hpp"

using alphanav::components::PoseHistory;

namespace {
Eigen::Isometry3d xy_yaw(double x, double y, double yaw) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(x, y, 0)).rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return t;
}
double yaw_of(const Eigen::Isometry3d& t) {
  return std::atan2(t.rotation()(1, 0), t.rotation()(0, 0));
}
}  // namespace

TEST_CASE("a late frame gets the pose of its stamp, not the newest one") {
  PoseHistory h;
  Eigen::Isometry3d p;
  CHECK(h.at(100.0, 0.5, p) == PoseHistory::Lookup::kEmpty);
  // Driving at 0.25 m/s along x and turning at 1 rad/s, a pose every 20 ms for 2 s.
  for (int i = 0; i <= 100; ++i) h.add(100.0 + i * 0.02, xy_yaw(0.25 * i * 0.02, 0, 1.0 * i * 0.02));
  // A frame taken at 100.5 s, processed when the newest pose is of 102 s.
  REQUIRE(h.at(100.5, 0.5, p) == PoseHistory::Lookup::kOk);
  CHECK(p.translation().x() == Approx(0.125).margin(1e-9));
  CHECK(yaw_of(p) == Approx(0.5).margin(1e-9));
  // Between two samples: interpolated (translation linear, rotation slerp).
  REQUIRE(h.at(100.51, 0.5, p) == PoseHistory::Lookup::kOk);
  CHECK(p.translation().x() == Approx(0.1275).margin(1e-9));
  CHECK(yaw_of(p) == Approx(0.51).margin(1e-9));
  // At or a little past the newest: the newest (held within max_ahead, as a lookup without history).
  REQUIRE(h.at(102.2, 0.5, p) == PoseHistory::Lookup::kOk);
  CHECK(p.translation().x() == Approx(0.5).margin(1e-9));
  CHECK(h.at(102.6, 0.5, p) == PoseHistory::Lookup::kTooNew);
  CHECK(h.at(99.9, 0.5, p) == PoseHistory::Lookup::kTooOld);
}

TEST_CASE("the pose history keeps its cache span, ignores reordering and restarts with the clock") {
  PoseHistory h(1.0);  // [s]
  for (int i = 0; i <= 30; ++i) h.add(10.0 + i * 0.1, xy_yaw(i, 0, 0));
  CHECK(h.oldest() == Approx(12.0));  // 1 s back from the newest (13 s)
  CHECK(h.newest() == Approx(13.0));
  Eigen::Isometry3d p;
  CHECK(h.at(11.5, 0.5, p) == PoseHistory::Lookup::kTooOld);
  h.add(12.95, xy_yaw(-7, 0, 0));  // late, out of order: ignored
  REQUIRE(h.at(12.95, 0.5, p) == PoseHistory::Lookup::kOk);
  CHECK(p.translation().x() == Approx(29.5));
  h.add(13.0, xy_yaw(31, 0, 0));  // the same stamp again: the newer word on it
  REQUIRE(h.at(13.0, 0.5, p) == PoseHistory::Lookup::kOk);
  CHECK(p.translation().x() == Approx(31));
  h.add(5.0, xy_yaw(1, 2, 0));  // 8 s back: the clock started again
  CHECK(h.size() == 1);
  REQUIRE(h.at(5.0, 0.5, p) == PoseHistory::Lookup::kOk);
  CHECK(p.translation().y() == Approx(2));
}

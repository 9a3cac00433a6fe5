#include <catch2/catch.hpp>
#include <cmath>

#include "alphanav/costmap_2d/camera_model.hpp"

using namespace alphanav::costmap_2d;

namespace {
void check_vec(const Eigen::Vector3d& got, const Eigen::Vector3d& want) {
  CHECK(got.x() == Approx(want.x()).margin(1e-12));
  CHECK(got.y() == Approx(want.y()).margin(1e-12));
  CHECK(got.z() == Approx(want.z()).margin(1e-12));
}
}  // namespace

TEST_CASE("camera model: REP-103 optical axes in camera_link") {
  const Eigen::Matrix3d r = optical_in_camera_link();
  check_vec(r * Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX());   // optical forward = x
  check_vec(r * Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY());  // optical right = -y
  check_vec(r * Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitZ());  // optical down = -z
  CHECK(r.determinant() == Approx(1.0));
}

TEST_CASE("camera model: mount translation and roll-pitch-yaw as URDF/tf2 apply them") {
  const Eigen::Isometry3d level = optical_in_base({0.1, 0.02, 0.15}, {0, 0, 0});
  check_vec(level.translation(), {0.1, 0.02, 0.15});
  check_vec(level * Eigen::Vector3d(0, 0, 2), {2.1, 0.02, 0.15});  // 2 m ahead of the lens
  // Yawed 90° left: the camera looks along base_link's +y.
  check_vec(optical_in_base({0, 0, 0}, {0, 0, M_PI / 2}).linear() * Eigen::Vector3d::UnitZ(), {0, 1, 0});
  // Pitched down 0.3 rad (positive pitch about y turns x towards -z).
  check_vec(optical_in_base({0, 0, 0}, {0, 0.3, 0}).linear() * Eigen::Vector3d::UnitZ(),
            {std::cos(0.3), 0, -std::sin(0.3)});
  // Roll then pitch then yaw, about fixed axes: R = Rz(yaw) Ry(pitch) Rx(roll).
  const Eigen::Matrix3d want =
      (Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()))
          .toRotationMatrix() *
      optical_in_camera_link();
  const Eigen::Matrix3d got = optical_in_base({0, 0, 0}, {0.1, -0.2, 0.5}).linear();
  CHECK((got - want).norm() < 1e-12);
}

TEST_CASE("camera model: the optical pose in map for a robot on the floor") {
  const Eigen::Isometry3d cam = camera_pose(1.0, 2.0, M_PI / 2, {0.1, 0, 0.1}, 0.0);
  check_vec(cam.translation(), {1.0, 2.1, 0.1});                  // the mount turns with the robot
  check_vec(cam.linear() * Eigen::Vector3d::UnitZ(), {0, 1, 0});  // looking along map +y
  const Eigen::Isometry3d same = optical_in_map(1.0, 2.0, M_PI / 2, optical_in_base({0.1, 0, 0.1}, {0, 0, 0}));
  CHECK((cam.matrix() - same.matrix()).norm() < 1e-15);
}

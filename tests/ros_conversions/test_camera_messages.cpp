// The depth camera's messages as realsense-ros publishes them.
#include <catch2/catch.hpp>

#include "alphanav/ros_conversions/camera_messages.hpp"
#include "alphanav/ros_conversions/conversions.hpp"

using namespace alphanav;

TEST_CASE("a pinhole calibration becomes the CameraInfo realsense-ros publishes for depth") {
  const auto cal = ros_conversions::pinhole_calibration(640, 480, 382.6, 382.5, 319.0, 246.3);
  builtin_interfaces::msg::Time stamp;
  stamp.sec(12);
  stamp.nanosec(500);
  const auto ci =
      ros_conversions::to_camera_info(ros_conversions::make_header(stamp, ros_conversions::kDepthOpticalFrame), cal);
  CHECK(ci.header().frame_id() == "camera_depth_optical_frame");
  CHECK(ci.header().stamp().sec() == 12);
  CHECK(ci.header().stamp().nanosec() == 500);
  CHECK(ci.width() == 640);
  CHECK(ci.height() == 480);
  CHECK(ci.distortion_model() == "plumb_bob");
  CHECK(ci.d() == std::vector<double>{0, 0, 0, 0, 0});
  CHECK(ci.k() == std::array<double, 9>{382.6, 0, 319.0, 0, 382.5, 246.3, 0, 0, 1});
  CHECK(ci.r() == std::array<double, 9>{1, 0, 0, 0, 1, 0, 0, 0, 1});
  CHECK(ci.p() == std::array<double, 12>{382.6, 0, 319.0, 0, 0, 382.5, 246.3, 0, 0, 0, 1, 0});
}

TEST_CASE("a calibration the message cannot carry is an error naming the field") {
  auto cal = ros_conversions::pinhole_calibration(4, 3, 1, 1, 2, 1.5);
  cal.p.pop_back();
  CHECK_THROWS_WITH(ros_conversions::to_camera_info({}, cal), Catch::Contains("p has 11") && Catch::Contains("12"));
  cal = ros_conversions::pinhole_calibration(0, 3, 1, 1, 2, 1.5);
  CHECK_THROWS_AS(ros_conversions::to_camera_info({}, cal), ros_conversions::ConversionError);
}

TEST_CASE("16UC1 depth is little-endian, row-major, step 2 x width") {
  std_msgs::msg::Header h;
  h.frame_id("cam");
  const std::vector<std::uint16_t> mm{0x1234, 0, 65535, 1, 2, 0x0A0B};
  const auto im = ros_conversions::to_depth_image_16uc1(h, 3, 2, mm);
  CHECK(im.header().frame_id() == "cam");
  CHECK(im.encoding() == "16UC1");
  CHECK(im.is_bigendian() == 0);
  CHECK(im.width() == 3);
  CHECK(im.height() == 2);
  CHECK(im.step() == 6);
  CHECK(im.data() == std::vector<std::uint8_t>{0x34, 0x12, 0, 0, 0xFF, 0xFF, 1, 0, 2, 0, 0x0B, 0x0A});
  CHECK_THROWS_WITH(ros_conversions::to_depth_image_16uc1(h, 3, 3, mm),
                    Catch::Contains("6 values") && Catch::Contains("3 x 3"));
}

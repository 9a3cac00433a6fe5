// Incoming messages as the components take them: the first byte picks the
// type, the rest is its CDR (with the 4-byte encapsulation header) as a
// writer would send it — sizes that disagree, NaN and infinities included.
// Each goes through the checks and conversions its subscriber runs:
//   0 OccupancyGrid → costmap   1 nav2 Costmap → costmap
//   2 CostmapUpdate / 3 OccupancyGridUpdate onto a 32×32 costmap
//   4 CameraInfo → intrinsics, 5 Image → a depth view → validate_depth → the
//     costmap layers (costmap_builder's own code: depth_messages.hpp)
//   6 Twist, 7 Odometry → the finiteness checks
// Set ALPHANAV_FUZZ_SEEDS=DIR to write one valid message of each type there.
#include <geometry_msgs/msg/TwistPubSubTypes.h>
#include <map_msgs/msg/OccupancyGridUpdatePubSubTypes.h>
#include <nav2_msgs/msg/CostmapPubSubTypes.h>
#include <nav2_msgs/msg/CostmapUpdatePubSubTypes.h>
#include <nav_msgs/msg/OccupancyGridPubSubTypes.h>
#include <nav_msgs/msg/OdometryPubSubTypes.h>
#include <sensor_msgs/msg/CameraInfoPubSubTypes.h>
#include <sensor_msgs/msg/ImagePubSubTypes.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "alphanav/costmap_2d/camera_model.hpp"
#include "alphanav/costmap_2d/costmap_layers.hpp"
#include "alphanav/costmap_2d/depth_image.hpp"
#include "alphanav/msgs/type_support.hpp"
#include "alphanav/ros_conversions/conversions.hpp"
#include "alphanav/ros_conversions/costmap_messages.hpp"
#include "alphanav/ros_conversions/message_checks.hpp"
#include "costmap_builder/depth_messages.hpp"
#include "fuzz_input.hpp"

using namespace alphanav;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

// Through the type support the runtime's readers use (msgs::TypeSupport).
template <typename Msg>
bool decode(const std::uint8_t* data, std::size_t size, Msg& out) {
  typename msgs::TypeSupport<Msg>::type type;
  rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  return type.deserialize(&payload, &out);
}

template <typename Msg, typename Type>
void write_seed(const std::string& dir, std::uint8_t kind, Msg m) {
  Type type;
  rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&m)());
  if (!type.serialize(&m, &payload)) std::abort();
  std::ofstream f(dir + "/seed_" + std::to_string(kind), std::ios::binary);
  f.put(static_cast<char>(kind));
  f.write(reinterpret_cast<const char*>(payload.data), payload.length);
}

const costmap_2d::PinholeIntrinsics kCamera{64, 48, 40.0, 40.0, 31.5, 23.5};

void write_seeds(const std::string& dir) {
  nav_msgs::msg::OccupancyGrid g;
  g.info().width(8);
  g.info().height(8);
  g.info().resolution(0.05f);
  g.info().origin().orientation().w(1);
  g.data(std::vector<std::int8_t>(64, 0));
  write_seed<nav_msgs::msg::OccupancyGrid, nav_msgs::msg::OccupancyGridPubSubType>(dir, 0, g);
  nav2_msgs::msg::Costmap c;
  c.metadata().size_x(8);
  c.metadata().size_y(8);
  c.metadata().resolution(0.05f);
  c.metadata().origin().orientation().w(1);
  c.data(std::vector<std::uint8_t>(64, 0));
  write_seed<nav2_msgs::msg::Costmap, nav2_msgs::msg::CostmapPubSubType>(dir, 1, c);
  nav2_msgs::msg::CostmapUpdate u;
  u.x(2);
  u.y(2);
  u.size_x(4);
  u.size_y(4);
  u.data(std::vector<std::uint8_t>(16, 254));
  write_seed<nav2_msgs::msg::CostmapUpdate, nav2_msgs::msg::CostmapUpdatePubSubType>(dir, 2, u);
  map_msgs::msg::OccupancyGridUpdate o;
  o.x(2);
  o.y(2);
  o.width(4);
  o.height(4);
  o.data(std::vector<std::int8_t>(16, 100));
  write_seed<map_msgs::msg::OccupancyGridUpdate, map_msgs::msg::OccupancyGridUpdatePubSubType>(dir, 3, o);
  sensor_msgs::msg::CameraInfo ci;
  ci.width(64);
  ci.height(48);
  ci.k({40, 0, 31.5, 0, 40, 23.5, 0, 0, 1});
  write_seed<sensor_msgs::msg::CameraInfo, sensor_msgs::msg::CameraInfoPubSubType>(dir, 4, ci);
  sensor_msgs::msg::Image im;
  im.width(64);
  im.height(48);
  im.encoding("16UC1");
  im.step(128);
  im.data(std::vector<std::uint8_t>(64 * 48 * 2, 7));
  write_seed<sensor_msgs::msg::Image, sensor_msgs::msg::ImagePubSubType>(dir, 5, im);
  geometry_msgs::msg::Twist t;
  t.linear().x(0.2);
  write_seed<geometry_msgs::msg::Twist, geometry_msgs::msg::TwistPubSubType>(dir, 6, t);
  nav_msgs::msg::Odometry od;
  od.pose().pose().orientation().w(1);
  write_seed<nav_msgs::msg::Odometry, nav_msgs::msg::OdometryPubSubType>(dir, 7, od);
}

void take_image(const sensor_msgs::msg::Image& im) {
  costmap_2d::DepthImage d;
  if (!components::depth_view_of(im, 0.001, d).empty()) return;
  if (!costmap_2d::validate_depth(d, im.data().size(), kCamera).empty()) return;
  static costmap_2d::CostmapLayers layers(planner_core::Costmap(40, 40, 0.05, -1.0, -1.0, planner_core::cost::kUnknown),
                                          costmap_2d::LayersParams{});
  layers.add_depth(d, kCamera, costmap_2d::camera_pose(0, 0, 0), {0, 0});
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (const char* dir = std::getenv("ALPHANAV_FUZZ_SEEDS")) write_seeds(dir);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::uint8_t kind = data[0] % 8;
  ++data;
  --size;
  try {
    switch (kind) {
      case 0: {
        nav_msgs::msg::OccupancyGrid m;
        if (decode(data, size, m)) ros_conversions::to_costmap(m);
        break;
      }
      case 1: {
        nav2_msgs::msg::Costmap m;
        if (decode(data, size, m)) ros_conversions::to_costmap(m);
        break;
      }
      case 2: {
        nav2_msgs::msg::CostmapUpdate m;
        planner_core::Costmap map(32, 32, 0.05);
        if (decode(data, size, m)) ros_conversions::apply_update(map, m);
        break;
      }
      case 3: {
        map_msgs::msg::OccupancyGridUpdate m;
        planner_core::Costmap map(32, 32, 0.05);
        if (decode(data, size, m)) ros_conversions::apply_update(map, m, ros_conversions::OccupancyEncoding::kMap);
        break;
      }
      case 4: {
        sensor_msgs::msg::CameraInfo c;
        if (!decode(data, size, c)) break;
        costmap_2d::PinholeIntrinsics k;
        components::intrinsics_from(c, k);
        break;
      }
      case 5: {
        sensor_msgs::msg::Image im;
        if (decode(data, size, im)) take_image(im);
        break;
      }
      case 6: {
        geometry_msgs::msg::Twist t;
        if (decode(data, size, t)) ros_conversions::non_finite_field(t);
        break;
      }
      case 7: {
        nav_msgs::msg::Odometry o;
        if (decode(data, size, o)) ros_conversions::non_finite_field(o);
        break;
      }
    }
  } catch (const ros_conversions::ConversionError&) {
  }
  return 0;
}

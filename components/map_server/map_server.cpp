// map_server: loads a nav2_map_server map (YAML + PGM) and publishes it once
// on `map` (nav_msgs/OccupancyGrid) with latched QoS, so subscribers that
// start later still get it — as nav2_map_server does.
#include <nav_msgs/msg/OccupancyGrid.h>

#include "alphanav/map_io/map_io.hpp"
#include "alphanav/ros_conversions/conversions.hpp"
#include "alphanav/runtime/component.hpp"
#include "alphanav/runtime/errors.hpp"

namespace alphanav::components {

class MapServer : public runtime::Node {
 public:
  explicit MapServer(runtime::NodeOptions options) : Node(std::move(options)) {
    const auto yaml = declare_parameter<std::string>("yaml_filename", "", {"the map's map_server YAML", {}, {}, {}});
    const auto topic = declare_parameter<std::string>("topic_name", "map", {"where to publish", {}, {}, {}});
    const auto frame = declare_parameter<std::string>("frame_id", "map", {"frame of the grid", {}, {}, {}});
    if (yaml.empty())
      throw runtime::ParameterError("node " + fqn() + ": parameter 'yaml_filename' is required (a map_server .yaml)");
    map_io::OccupancyMap map;
    try {
      map = map_io::load_occupancy_map(yaml);
    } catch (const map_io::MapFileError& e) {
      throw runtime::ConfigError("node " + fqn() + ": parameter 'yaml_filename': " + e.what());
    }
    message_ = ros_conversions::to_occupancy_grid(map, frame, ros_conversions::now());
    publisher_ = create_publisher<nav_msgs::msg::OccupancyGrid>(topic, runtime::QoS::latched());
    publisher_->publish(message_);
    logger().info("published " + yaml + " on " + publisher_->topic() + ": " + std::to_string(map.width) + " x " +
                  std::to_string(map.height) + " cells at " + std::to_string(map.meta.resolution) + " m/cell");
  }

 private:
  nav_msgs::msg::OccupancyGrid message_;
  std::shared_ptr<runtime::Publisher<nav_msgs::msg::OccupancyGrid>> publisher_;
};

}  // namespace alphanav::components

ALPHANAV_REGISTER_COMPONENT(alphanav::components::MapServer, "map_server")

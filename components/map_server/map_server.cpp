// map_server: loads a nav2_map_server map (YAML + PGM) and publishes it once
// on `map` (nav_msgs/OccupancyGrid) with latched QoS, so subscribers that
// start later still get it — as nav2_map_server does.
#include <nav_msgs/msg/OccupancyGrid.h>

#include "alphanav/map_io/map_io.hpp"
#include "alphanav/ros_conversions/conversions.hpp"
#include "alphanav/runtime/component.hpp"
#include "alphanav/runtime/errors.hpp"

namespace alphanav::components {
namespace {

// The names are nav2_map_server's.
struct MapServerParams {
  std::string yaml_filename;  ///< the map's map_server YAML (required)
  std::string topic_name = "map";
  std::string frame_id = "map";                             ///< frame of the grid
  std::size_t max_map_cells = map_io::kDefaultMaxMapCells;  ///< [cells] bigger maps are refused before loading
};

MapServerParams declare_map_server_params(const runtime::ParameterScope& p) {
  MapServerParams out;
  out.yaml_filename =
      p.declare("yaml_filename", out.yaml_filename, runtime::describe("the map's map_server YAML").input_file());
  out.topic_name = p.declare("topic_name", out.topic_name, runtime::describe("where to publish"));
  out.frame_id = p.declare("frame_id", out.frame_id, runtime::describe("frame of the grid"));
  out.max_map_cells = static_cast<std::size_t>(p.declare<std::int64_t>(
      "max_map_cells", static_cast<std::int64_t>(out.max_map_cells),
      runtime::describe("[cells] refuse bigger maps, checked before the image is read").range(1.0, 4e9)));
  if (out.yaml_filename.empty()) throw p.invalid("yaml_filename", "is required (a map_server .yaml)");
  return out;
}

}  // namespace

class MapServer : public runtime::Node {
 public:
  explicit MapServer(runtime::NodeOptions options) : Node(std::move(options)) {
    const MapServerParams params = declare_map_server_params(parameters().scope());
    map_io::OccupancyMap map;
    try {
      map = map_io::load_occupancy_map(params.yaml_filename, params.max_map_cells);
    } catch (const map_io::MapFileError& e) {
      throw runtime::ConfigError("node " + fqn() + ": parameter 'yaml_filename': " + e.what());
    }
    message_ = ros_conversions::to_occupancy_grid(map, params.frame_id, ros_conversions::now());
    publisher_ = create_publisher<nav_msgs::msg::OccupancyGrid>(params.topic_name, runtime::QoS::latched());
    publisher_->publish(message_);
    logger().info("published " + params.yaml_filename + " on " + publisher_->topic() + ": " +
                  std::to_string(map.width) + " x " + std::to_string(map.height) + " cells at " +
                  std::to_string(map.meta.resolution) + " m/cell");
  }

 private:
  nav_msgs::msg::OccupancyGrid message_;
  std::shared_ptr<runtime::Publisher<nav_msgs::msg::OccupancyGrid>> publisher_;
};

}  // namespace alphanav::components

ALPHANAV_REGISTER_COMPONENT(alphanav::components::MapServer, "map_server")

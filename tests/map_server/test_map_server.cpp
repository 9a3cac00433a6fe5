// The map_server component over DDS: a late subscriber gets the latched map,
// and the static map through it + inflation is Nav2's reference costmap.
#include <catch2/catch.hpp>

#include <condition_variable>
#include <filesystem>
#include <mutex>

#include "../planner_core/shared_data.hpp"
#include "alphanav/costmap_2d/inflation.hpp"
#include "alphanav/map_io/map_io.hpp"
#include "alphanav/ros_conversions/conversions.hpp"
#include "alphanav/runtime/component.hpp"
#include "alphanav/runtime/errors.hpp"

using namespace alphanav;
using namespace std::chrono_literals;

namespace {
runtime::NodeOptions options(const std::string& yaml, const std::string& topic) {
  runtime::NodeOptions o{"map_server", "/", {}, {}, nullptr};
  o.parameters["yaml_filename"] = {yaml, "test"};
  o.parameters["topic_name"] = {topic, "test"};
  return o;
}

nav_msgs::msg::OccupancyGrid receive(const std::string& topic) {
  runtime::Node sub_node({"map_listener", "/", {}, {}, std::make_shared<runtime::Context>()});
  std::mutex m;
  std::condition_variable cv;
  std::optional<nav_msgs::msg::OccupancyGrid> got;
  auto sub = sub_node.create_subscription<nav_msgs::msg::OccupancyGrid>(topic, runtime::QoS::latched(),
                                                                        [&](const nav_msgs::msg::OccupancyGrid& g) {
                                                                          std::lock_guard<std::mutex> lock(m);
                                                                          got = g;
                                                                          cv.notify_all();
                                                                        });
  sub_node.start();
  std::unique_lock<std::mutex> lock(m);
  cv.wait_for(lock, 10s, [&] { return got.has_value(); });
  lock.unlock();
  sub_node.stop();
  REQUIRE(got.has_value());
  return *got;
}
}  // namespace

TEST_CASE("map_server publishes the map latched, and through it and inflation, Nav2's reference costmap") {
  REQUIRE_SHARED("benchmarks/nav2_maps/tb3_sandbox.yaml");
  auto server = runtime::ComponentRegistry::instance().create(
      "map_server", options(shared_path("benchmarks/nav2_maps/tb3_sandbox.yaml"), "test_map"));
  server->start();
  const auto grid = receive("test_map");  // subscribes after the one publication
  CHECK(grid.header().frame_id() == "map");
  CHECK(grid.info().width() == 384);
  CHECK(grid.info().height() == 384);
  CHECK(grid.info().resolution() == Approx(0.05));
  CHECK(grid.info().origin().position().x() == Approx(-10.0));
  const auto costmap = ros_conversions::to_costmap(grid);
  costmap_2d::Inflator inflator({0.22, 0.7, 3.0}, costmap.resolution);
  planner_core::Costmap inflated;
  inflator.inflate(costmap, inflated);
  const auto ref = map_io::read_pgm(shared_path("benchmarks/nav2_maps/costmaps/tb3_sandbox.costmap.pgm"));
  std::size_t diffs = 0;
  for (int y = 0; y < inflated.height; ++y)
    for (int x = 0; x < inflated.width; ++x)
      diffs += inflated.at({x, y}) !=
               ref.pixels[static_cast<std::size_t>(inflated.height - 1 - y) * 384u + static_cast<std::size_t>(x)];
  CHECK(diffs == 0);
  server->stop();
}

TEST_CASE("map_server refuses to start without a usable map, naming the key and file") {
  auto& registry = runtime::ComponentRegistry::instance();
  runtime::NodeOptions none{"map_server", "/", {}, {}, nullptr};
  CHECK_THROWS_WITH(registry.create("map_server", none), Catch::Contains("yaml_filename"));
  CHECK_THROWS_WITH(registry.create("map_server", options("/nonexistent/map.yaml", "x")),
                    Catch::Contains("yaml_filename") && Catch::Contains("/nonexistent/map.yaml"));
}

TEST_CASE("OccupancyGrid to costmap conversion rejects inconsistent grids") {
  nav_msgs::msg::OccupancyGrid g;
  CHECK_THROWS_WITH(ros_conversions::to_costmap(g), Catch::Contains("width/height"));
  g.info().width(2);
  g.info().height(2);
  g.info().resolution(0.05f);
  g.info().origin().orientation().w(1.0);
  g.data({0, 100, -1});
  CHECK_THROWS_WITH(ros_conversions::to_costmap(g), Catch::Contains("3 cells"));
  g.data({0, 100, -1, 101});
  CHECK_THROWS_WITH(ros_conversions::to_costmap(g), Catch::Contains("data[3] = 101"));
  g.data({0, 100, -1, 50});
  const auto c = ros_conversions::to_costmap(g);
  CHECK(c.cells == std::vector<std::uint8_t>{0, 254, 255, 127});
  CHECK(c.resolution == 0.05);  // the float32 0.05f read back as the decimal it stands for
  CHECK(*c.world_to_cell(-0.0, 0.05) == planner_core::Cell{0, 1});
  g.info().origin().orientation(ros_conversions::quaternion_from_yaw(0.5));
  CHECK_THROWS_WITH(ros_conversions::to_costmap(g), Catch::Contains("rotated"));
  // And back: Nav2's cost → occupancy mapping.
  const auto back = ros_conversions::to_occupancy_grid(c, "map", ros_conversions::now());
  CHECK(back.data() == std::vector<std::int8_t>{0, 100, -1, 1 + 97 * 126 / 251});  // lossy, as Nav2
}

// params/costmap_demo.yaml composed as `alphanav run` composes it: the
// replayed frames put the box on /costmap over the static room.
#include <catch2/catch.hpp>

#include <nav_msgs/msg/OccupancyGrid.h>

#include <condition_variable>
#include <mutex>

#include "alphanav/ros_conversions/conversions.hpp"
#include "alphanav/runtime/container.hpp"
#include "alphanav/runtime/launch.hpp"

using namespace alphanav;
using namespace std::chrono_literals;

TEST_CASE("the costmap demo shows the box the depth frames see, over the static walls") {
  const auto launch = runtime::load_launch_file(std::string(ALPHANAV_SOURCE_DIR) + "/params/costmap_demo.yaml");
  runtime::Container container;
  for (const auto& spec : launch.components) container.add(spec);
  runtime::Node viewer({"viewer", "/", {}, {}, std::make_shared<runtime::Context>()});
  std::mutex m;
  std::condition_variable cv;
  bool wall = false, box = false;
  auto sub = viewer.create_subscription<nav_msgs::msg::OccupancyGrid>(
      "/costmap", runtime::QoS::latched(), [&](const nav_msgs::msg::OccupancyGrid& g) {
        const auto c = ros_conversions::to_costmap(g);
        auto value = [&](double x, double y) { return g.data()[c.index(*c.world_to_cell(x, y))]; };
        std::lock_guard<std::mutex> lock(m);
        wall = value(-1.97, 0.0) == 100;  // the static room's west wall
        // The box's face at x = 0.0 (first frame) or x = 0.3, y 0.4..0.7 (second): lethal
        // within a cell of it, so inscribed (99) or lethal (100) on the face line.
        box = box || value(0.02, 0.0) >= 99 || value(0.32, 0.55) >= 99;
        const bool open_floor = value(-0.5, 0.0) == 0;  // seen free between robot and box
        box = box && open_floor;
        cv.notify_all();
      });
  viewer.start();
  container.start();
  std::unique_lock<std::mutex> lock(m);
  CHECK(cv.wait_for(lock, 20s, [&] { return wall && box; }));
  lock.unlock();
  viewer.stop();
  container.shutdown();
}

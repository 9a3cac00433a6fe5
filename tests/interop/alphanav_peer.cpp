// Our side of the Cyclone DDS interop test: publishes std_msgs/String on
// /interop_chatter, a latched nav_msgs/OccupancyGrid on /interop_map, and
// waits for a geometry_msgs/PoseStamped goal on /interop_goal from the Cyclone
// peer (what a ROS 2 node on rmw_cyclonedds is). Exit 0 once the goal arrived.
#include <geometry_msgs/msg/PoseStamped.h>
#include <nav_msgs/msg/OccupancyGrid.h>
#include <std_msgs/msg/String.h>

#include <atomic>
#include <chrono>
#include <cstdio>

#include "../support/wait_until.hpp"
#include "alphanav/runtime/node.hpp"

using namespace alphanav::runtime;
using namespace std::chrono_literals;

int main() {
  Node node({"alphanav_peer", "/", {}, {}, nullptr});
  std::atomic<bool> got_goal{false};
  auto goal_sub = node.create_subscription<geometry_msgs::msg::PoseStamped>(
      "interop_goal", QoS::default_profile(), [&](const geometry_msgs::msg::PoseStamped& g) {
        std::printf("alphanav_peer: goal frame=%s x=%.3f y=%.3f w=%.3f\n", g.header().frame_id().c_str(),
                    g.pose().position().x(), g.pose().position().y(), g.pose().orientation().w());
        if (g.header().frame_id() == "map" && g.pose().position().x() == 1.5 && g.pose().position().y() == -2.25 &&
            g.pose().orientation().w() == 1.0 && g.header().stamp().sec() == 7)
          got_goal = true;
      });
  auto chatter = node.create_publisher<std_msgs::msg::String>("interop_chatter", QoS::default_profile());
  auto map = node.create_publisher<nav_msgs::msg::OccupancyGrid>("interop_map", QoS::latched());

  nav_msgs::msg::OccupancyGrid grid;
  grid.header().frame_id("map");
  grid.header().stamp().sec(12);
  grid.header().stamp().nanosec(345);
  grid.info().resolution(0.05f);
  grid.info().width(4);
  grid.info().height(3);
  grid.info().origin().position().x(-1.0);
  grid.info().origin().orientation().w(1.0);
  for (int i = 0; i < 12; ++i) grid.data().push_back(static_cast<int8_t>(i == 5 ? -1 : i * 9));
  map->publish(grid);  // before any reader exists: transient local must deliver it
  node.start();

  // Chatter at 10 Hz until the goal came (the Cyclone peer read enough chatter
  // and the latched map), then on until the peer has left (its chatter reader
  // unmatched), so that it never finds our side gone before it is done.
  int n = 0;
  const auto say_hello = [&] {
    std_msgs::msg::String s;
    s.data("hello " + std::to_string(n++));
    chatter->publish(s);
  };
  alphanav::test::repeat_until(
      say_hello, [&] { return got_goal.load(); }, 100ms, 45s);
  if (got_goal && !alphanav::test::repeat_until(
                      say_hello, [&] { return chatter->matched_count() == 0; }, 100ms, 30s))
    std::printf("alphanav_peer: the Cyclone peer is still matched 30 s after its goal\n");
  node.stop();
  std::printf("alphanav_peer: %s\n", got_goal ? "goal received" : "no goal from the Cyclone peer");
  return got_goal ? 0 : 1;
}

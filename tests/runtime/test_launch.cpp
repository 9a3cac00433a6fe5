#include <catch2/catch.hpp>

#include "alphanav/runtime/errors.hpp"
#include "alphanav/runtime/launch.hpp"
#include "alphanav/runtime/ros_distro.hpp"

using namespace alphanav::runtime;

TEST_CASE("launch files list components with params and remappings") {
  const auto d = parse_launch_yaml(R"(
description: two nodes
components:
  - type: talker
    name: t1
    namespace: robot1
    parameters:
      - {period: 0.5, message: hi}
    remappings:
      chatter: /other
  - type: listener
    remappings:
      - {from: chatter, to: /other}
)",
                                   "test_launch.yaml");
  REQUIRE(d.components.size() == 2);
  CHECK(d.components[0].type == "talker");
  CHECK(d.components[0].name == "t1");
  CHECK(d.components[0].ns == "/robot1");
  auto o = overrides_for(d.components[0], {});
  CHECK(std::get<double>(o.at("period").value) == 0.5);
  CHECK(std::get<std::string>(o.at("message").value) == "hi");
  REQUIRE(d.components[0].remaps.size() == 1);
  CHECK(d.components[0].remaps[0].to == "/other");
  CHECK(d.components[1].name == "listener");
  REQUIRE(d.components[1].remaps.size() == 1);
}

TEST_CASE("bad launch files are clear errors naming file and key") {
  CHECK_THROWS_WITH(parse_launch_yaml("components: []\n", "l.yaml"),
                    Catch::Contains("l.yaml") && Catch::Contains("components"));
  CHECK_THROWS_WITH(parse_launch_yaml("componets:\n  - type: talker\n", "l.yaml"), Catch::Contains("componets"));
  CHECK_THROWS_WITH(parse_launch_yaml("components:\n  - name: x\n", "l.yaml"), Catch::Contains("'type'"));
  CHECK_THROWS_WITH(parse_launch_yaml("components:\n  - type: talker\n    paramters: []\n", "l.yaml"),
                    Catch::Contains("paramters"));
  CHECK_THROWS_WITH(parse_launch_yaml("components:\n  - type: talker\n    name: 'bad name'\n", "l.yaml"),
                    Catch::Contains("bad name"));
  CHECK_THROWS_WITH(parse_launch_yaml("components:\n  - type: talker\n  - type: talker\n", "l.yaml"),
                    Catch::Contains("/talker") && Catch::Contains("unique"));
  CHECK_THROWS_WITH(parse_launch_yaml("components:\n  - type: talker\n    parameters: [missing.yaml]\n", "/tmp/l.yaml"),
                    Catch::Contains("missing.yaml"));
  CHECK_THROWS_WITH(parse_launch_yaml("components: [\n", "l.yaml"), Catch::Contains("l.yaml"));
  CHECK_THROWS_WITH(load_launch_file("/nonexistent/launch.yaml"), Catch::Contains("/nonexistent/launch.yaml"));
}

TEST_CASE("$(dirname) in inline string parameters is the launch file's folder") {
  const auto d = parse_launch_yaml(
      "components:\n  - type: map_server\n    parameters:\n      - {yaml_filename: $(dirname)/worlds/room.yaml}\n",
      "/opt/robot/params/launch.yaml");
  const auto o = overrides_for(d.components[0], {});
  CHECK(std::get<std::string>(o.at("yaml_filename").value) == "/opt/robot/params/worlds/room.yaml");
}

TEST_CASE("ros_distro: a launch file's choice, the distributions' layouts, and bad names named") {
  CHECK(parse_launch_yaml("components:\n  - type: talker\n", "l.yaml").ros_distro.empty());
  CHECK(parse_launch_yaml("ros_distro: humble\ncomponents:\n  - type: talker\n", "l.yaml").ros_distro == "humble");
  CHECK_THROWS_WITH(parse_launch_yaml("ros_distro: Humble\ncomponents:\n  - type: talker\n", "l.yaml"),
                    Catch::Contains("l.yaml:1") && Catch::Contains("ros_distro") && Catch::Contains("Humble"));
  CHECK_THROWS_WITH(parse_launch_yaml("ros_distro: [humble]\ncomponents:\n  - type: talker\n", "l.yaml"),
                    Catch::Contains("ros_distro"));
  // Humble and before: 24-byte Gids; Iron, Jazzy and every later one: 16.
  for (const char* old : {"foxy", "galactic", "humble"}) CHECK(parse_ros_distro(old) == RosDistro::kHumble);
  for (const char* later : {"iron", "jazzy", "kilted", "rolling", "zesty"})
    CHECK(parse_ros_distro(later) == RosDistro::kJazzy);
  CHECK(gid_wire_size(RosDistro::kHumble) == 24);
  CHECK(gid_wire_size(RosDistro::kJazzy) == 16);
  CHECK_THROWS_WITH(parse_ros_distro(""), Catch::Contains("empty"));
  CHECK_THROWS_WITH(parse_ros_distro("jazzy "), Catch::Contains("'jazzy '"));
}

TEST_CASE("time_scale and use_sim_time: defaults, values and errors naming the key") {
  const auto plain = parse_launch_yaml("components:\n  - type: talker\n", "l.yaml");
  CHECK(plain.time_scale == 1.0);
  CHECK_FALSE(plain.use_sim_time);
  const auto fast = parse_launch_yaml("time_scale: 4\nuse_sim_time: true\ncomponents:\n  - type: talker\n", "l.yaml");
  CHECK(fast.time_scale == 4.0);
  CHECK(fast.use_sim_time);
  CHECK_THROWS_WITH(parse_launch_yaml("time_scale: fast\ncomponents:\n  - type: talker\n", "l.yaml"),
                    Catch::Contains("l.yaml:1") && Catch::Contains("time_scale") && Catch::Contains("fast"));
  CHECK_THROWS_WITH(parse_launch_yaml("time_scale: 0\ncomponents:\n  - type: talker\n", "l.yaml"),
                    Catch::Contains("time_scale"));
  CHECK_THROWS_WITH(parse_launch_yaml("use_sim_time: maybe\ncomponents:\n  - type: talker\n", "l.yaml"),
                    Catch::Contains("use_sim_time") && Catch::Contains("maybe"));
}

#include <catch2/catch.hpp>
#include <type_traits>

#include <cmath>
#include <limits>

#include "alphanav/runtime/errors.hpp"
#include "alphanav/runtime/parameter_messages.hpp"
#include "alphanav/runtime/parameters.hpp"
#include "alphanav/runtime/params_file.hpp"

using namespace alphanav::runtime;

namespace {
ParameterOverrides overrides_of(const std::string& yaml, const std::string& fqn) {
  ParameterOverrides out;
  apply_params_for_node(parse_params_yaml(yaml, "test.yaml"), fqn, out);
  return out;
}
}  // namespace

TEST_CASE("declared parameters take defaults and typed overrides") {
  ParameterStore store("/planner", overrides_of(R"(
planner:
  ros__parameters:
    algorithm: astar
    frequency: 2          # an integer where a double is declared is promoted
    max_cells: 1000000
    allow_unknown: false
    inflation:
      radius: 0.7
    ids: [1, 2, 3]
    names: []
)",
                                                "/planner"));
  CHECK(store.declare<std::string>("algorithm", "dstar_lite",
                                   describe("").choices({"dstar_lite", "astar", "dijkstra"})) == "astar");
  CHECK(store.declare<double>("frequency", 1.0) == 2.0);
  CHECK(store.declare<std::int64_t>("max_cells", 10) == 1000000);
  CHECK(store.declare<bool>("allow_unknown", true) == false);
  CHECK(store.declare<double>("inflation.radius", 0.5) == Approx(0.7));
  CHECK(store.declare<std::vector<std::int64_t>>("ids", {}) == std::vector<std::int64_t>{1, 2, 3});
  CHECK(store.declare<std::vector<std::string>>("names", {"x"}).empty());
  CHECK(store.declare<double>("not_given", 4.5) == 4.5);
  CHECK_NOTHROW(store.check_all_overrides_declared());
}

TEST_CASE("parameter errors name the node, key, source and what was wrong") {
  ParameterStore store("/planner", overrides_of(R"(
planner:
  ros__parameters:
    algorithm: bfs
    frequency: fast
    max_cells: -5
    typo_key: 1
)",
                                                "/planner"));
  CHECK_THROWS_WITH(
      store.declare<std::string>("algorithm", "dstar_lite", describe("").choices({"dstar_lite", "astar"})),
      Catch::Contains("algorithm") && Catch::Contains("bfs") && Catch::Contains("dstar_lite"));
  CHECK_THROWS_WITH(store.declare<double>("frequency", 1.0),
                    Catch::Contains("frequency") && Catch::Contains("double") && Catch::Contains("test.yaml"));
  CHECK_THROWS_WITH(store.declare<std::int64_t>("max_cells", 1, describe("").at_least(1.0)),
                    Catch::Contains("max_cells") && Catch::Contains("-5"));
  ParameterStore typo("/planner",
                      overrides_of("planner:\n  ros__parameters:\n    rate: 1.0\n    typo_key: 1\n", "/planner"));
  typo.declare<double>("rate", 2.0);
  CHECK_THROWS_WITH(typo.check_all_overrides_declared(), Catch::Contains("typo_key") && Catch::Contains("/planner") &&
                                                             Catch::Contains("test.yaml") && Catch::Contains("rate"));
}

TEST_CASE("a double parameter does not silently become an integer") {
  ParameterStore store("/n", overrides_of("n:\n  ros__parameters:\n    count: 2.5\n", "/n"));
  CHECK_THROWS_AS(store.declare<std::int64_t>("count", 1), ParameterError);
}

TEST_CASE("params files match nodes by namespace and wildcards, later entries win") {
  const std::string yaml = R"(
/**:
  ros__parameters:
    use_sim_time: true
    rate: 1.0
robot1:
  planner:
    ros__parameters:
      rate: 5.0
/robot2/planner:
  ros__parameters:
    rate: 7.0
)";
  auto r1 = overrides_of(yaml, "/robot1/planner");
  CHECK(std::get<bool>(r1.at("use_sim_time").value));
  CHECK(std::get<double>(r1.at("rate").value) == 5.0);
  auto r2 = overrides_of(yaml, "/robot2/planner");
  CHECK(std::get<double>(r2.at("rate").value) == 7.0);
  auto other = overrides_of(yaml, "/other");
  CHECK(std::get<double>(other.at("rate").value) == 1.0);
  CHECK(node_pattern_matches("/*/planner", "/robot1/planner"));
  CHECK_FALSE(node_pattern_matches("/*/planner", "/a/b/planner"));
  CHECK(node_pattern_matches("/**/planner", "/a/b/planner"));
  CHECK(node_pattern_matches("/**", "/x"));
}

TEST_CASE("YAML scalars are typed as rcl_yaml_param_parser types them") {
  auto o = overrides_of(R"(
n:
  ros__parameters:
    quoted: "42"
    yes_word: yes
    neg: -3
    sci: 1e-3
    inf: .inf
    mixed_numbers: [1, 2.5]
)",
                        "/n");
  CHECK(std::get<std::string>(o.at("quoted").value) == "42");
  CHECK(std::get<bool>(o.at("yes_word").value));
  CHECK(std::get<std::int64_t>(o.at("neg").value) == -3);
  CHECK(std::get<double>(o.at("sci").value) == Approx(1e-3));
  CHECK(std::isinf(std::get<double>(o.at("inf").value)));
  CHECK(std::get<std::vector<double>>(o.at("mixed_numbers").value) == std::vector<double>{1.0, 2.5});
}

TEST_CASE("malformed params files are errors naming file, line and key") {
  CHECK_THROWS_WITH(parse_params_yaml("n:\n  ros__parameters:\n    a: [1, 'x']\n", "bad.yaml"),
                    Catch::Contains("bad.yaml") && Catch::Contains("'a'"));
  CHECK_THROWS_WITH(parse_params_yaml("n:\n  ros__parameters:\n    a: [[1]]\n", "bad.yaml"),
                    Catch::Contains("bad.yaml:3") && Catch::Contains("'a'"));
  CHECK_THROWS_WITH(parse_params_yaml("n:\n  ros__parameters:\n    a:\n", "bad.yaml"),
                    Catch::Contains("bad.yaml") && Catch::Contains("'a'"));
  CHECK_THROWS_WITH(parse_params_yaml("ros__parameters:\n  a: 1\n", "bad.yaml"), Catch::Contains("node name"));
  CHECK_THROWS_WITH(parse_params_yaml("n:\n  ros__parameters: [1]\n", "bad.yaml"), Catch::Contains("map"));
  CHECK_THROWS_WITH(parse_params_yaml("n: [1, 2]\n", "bad.yaml"), Catch::Contains("'n'"));
  CHECK_THROWS_WITH(parse_params_yaml("n:\n  ros__parameters:\n    a: {b: 1\n", "bad.yaml"),
                    Catch::Contains("bad.yaml"));
  CHECK_THROWS_WITH(parse_params_yaml("n:\n  ros__parameters:\n    big: 99999999999999999999\n", "bad.yaml"),
                    Catch::Contains("big") && Catch::Contains("64 bits"));
  CHECK_THROWS_WITH(load_params_file("/nonexistent/params.yaml"), Catch::Contains("/nonexistent/params.yaml"));
}

TEST_CASE("descriptors are written with named fields") {
  ParameterStore store("/n", overrides_of(R"(
n:
  ros__parameters:
    ratio: 1.5
    mode: fast
    xyz: [1.0, 2.0]
    count: 3
)",
                                          "/n"));
  const auto unit = describe("share of the pixels").range(0.0, 1.0);
  CHECK(unit.description == "share of the pixels");
  CHECK(*unit.min == 0.0);
  CHECK(*unit.max == 1.0);
  CHECK_THROWS_WITH(store.declare("ratio", 0.5, unit), Catch::Contains("'ratio'") && Catch::Contains("1.5") &&
                                                           Catch::Contains("maximum 1") &&
                                                           Catch::Contains("test.yaml"));
  CHECK_THROWS_WITH(store.declare<std::string>("mode", "slow", describe("how").choices({"slow", "careful"})),
                    Catch::Contains("'mode'") && Catch::Contains("fast") && Catch::Contains("slow, careful"));
  CHECK_THROWS_WITH(store.declare<std::vector<double>>("xyz", {0.0, 0.0, 0.0}, describe("[m]").array_length(3)),
                    Catch::Contains("'xyz'") && Catch::Contains("2 elements") && Catch::Contains("needs 3"));
  CHECK(store.declare("count", 1, describe("items").at_least(1).at_most(5)) == 3);
  CHECK(store.declare("unset", 2.0, describe("[s]").at_least(0.0)) == 2.0);
  // A default is checked as a given value is: a declaration that contradicts itself fails at once.
  CHECK_THROWS_WITH(store.declare("bad_default", -1.0, describe("[m]").at_least(0.0)),
                    Catch::Contains("'bad_default'") && Catch::Contains("default"));
  // Each setter returns a copy: a kept descriptor is not changed by the next one.
  const auto base = describe("[m]");
  const auto bounded = base.range(0.0, 2.0);
  CHECK_FALSE(base.min.has_value());
  CHECK(bounded.description == "[m]");
  // A description alone is still a brace initializer; ranges and choices only by name.
  const ParameterDescriptor text_only{"text"};
  CHECK(text_only.description == "text");
  CHECK_FALSE(text_only.max.has_value());
  static_assert(!std::is_constructible_v<ParameterDescriptor, std::string, double, double>,
                "no positional {text, min, max} form");
}

TEST_CASE("a parameter struct declares its members under a prefix, nested structs under theirs") {
  ParameterStore store("/builder", overrides_of(R"(
builder:
  ros__parameters:
    camera_mount:
      xyz: [0.1, 0.0, 0.2]
    layers:
      obstacle_layer:
        max_range: 3.0
        min_range: 4.0
)",
                                                "/builder"));
  const ParameterScope mount = store.scope("camera_mount");
  CHECK(mount.key("xyz") == "camera_mount.xyz");
  CHECK(mount.declare<std::vector<double>>("xyz", {0, 0, 0}) == std::vector<double>{0.1, 0.0, 0.2});
  CHECK(mount.declare<std::vector<double>>("rpy", {0, 0, 0}) == std::vector<double>{0, 0, 0});
  const ParameterScope obstacles = store.scope("layers").scope("obstacle_layer");
  CHECK(obstacles.prefix() == "layers.obstacle_layer");
  CHECK(obstacles.declare("max_range", 4.0) == 3.0);
  CHECK(obstacles.declare("min_range", 0.2) == 4.0);
  CHECK(store.get<double>("layers.obstacle_layer.max_range") == 3.0);
  CHECK(store.scope().key("top") == "top");
  // A check across members names the full key, its value and where it came from.
  CHECK_THROWS_WITH(throw obstacles.invalid("min_range", "must be below max_range"),
                    Catch::Contains("'layers.obstacle_layer.min_range' = 4") && Catch::Contains("test.yaml") &&
                        Catch::Contains("/builder") && Catch::Contains("must be below max_range"));
  CHECK_NOTHROW(store.check_all_overrides_declared());
}

TEST_CASE("an unknown key names itself, and the declared key it probably meant") {
  ParameterStore store("/builder", overrides_of(R"(
builder:
  ros__parameters:
    max_range: 3.0
)",
                                                "/builder"));
  store.scope("obstacle_layer").declare("max_range", 4.0);
  store.declare("publish_frequency", 1.0);
  CHECK_THROWS_WITH(store.check_all_overrides_declared(),
                    Catch::Contains("unknown parameter 'max_range'") &&
                        Catch::Contains("did you mean 'obstacle_layer.max_range'") && Catch::Contains("test.yaml"));
  ParameterStore other("/b", overrides_of("b:\n  ros__parameters:\n    range_max: 3.0\n", "/b"));
  other.declare("max_range", 4.0);
  CHECK_THROWS_WITH(other.check_all_overrides_declared(),
                    Catch::Contains("'range_max'") && !Catch::Contains("did you mean"));
}

TEST_CASE("a value under a renamed key is an error naming the new key") {
  ParameterStore store("/motor", overrides_of(R"(
motor:
  ros__parameters:
    base_frame: base_footprint
)",
                                              "/motor"));
  CHECK_NOTHROW(store.renamed("odom_frame_id", "odom_frame"));  // not given: nothing to say
  CHECK_THROWS_WITH(store.renamed("base_frame", "robot_base_frame"),
                    Catch::Contains("'base_frame'") && Catch::Contains("renamed to 'robot_base_frame'") &&
                        Catch::Contains("test.yaml") && Catch::Contains("/motor"));
}

TEST_CASE("check(): a running node's new value is declared, of the type, dynamic and within the declared range") {
  ParameterStore store("/n", {});
  store.declare("speed", 0.2, describe("[m/s]").range(0.0, 1.0).dynamic());
  store.declare<std::int64_t>("count", 3, describe("n"));
  store.declare<std::vector<double>>("xyz", {0.0, 0.0, 0.0}, describe("[m]").array_length(3).dynamic());
  auto ok = store.check("speed", ParameterValue(std::int64_t{1}));  // an integer for a double, as in files
  REQUIRE(ok.value);
  CHECK(std::get<double>(*ok.value) == 1.0);
  CHECK_THAT(store.check("speed", ParameterValue(1.5)).why, Catch::Contains("above the maximum 1"));
  CHECK_THAT(store.check("speed", ParameterValue(std::string("fast"))).why, Catch::Contains("must be double"));
  CHECK_THAT(store.check("count", ParameterValue(std::int64_t{4})).why, Catch::Contains("read-only"));
  CHECK_THAT(store.check("cuont", ParameterValue(std::int64_t{4})).why, Catch::Contains("not declared"));
  CHECK_THAT(store.check("xyz", ParameterValue(std::vector<double>{1.0})).why, Catch::Contains("needs 3"));
  CHECK(store.descriptor("speed")->is_dynamic);
  CHECK(store.descriptor("nope") == nullptr);
  store.assign("speed", *ok.value, "set_parameters");
  CHECK(store.get<double>("speed") == 1.0);
}

TEST_CASE("parameter messages: values both ways, and descriptors with ranges, choices and read_only") {
  for (const ParameterValue& v :
       {ParameterValue(true), ParameterValue(std::int64_t{-7}), ParameterValue(2.5), ParameterValue(std::string("s")),
        ParameterValue(std::vector<bool>{true, false}), ParameterValue(std::vector<std::int64_t>{1, 2}),
        ParameterValue(std::vector<double>{0.5}), ParameterValue(std::vector<std::string>{"a", "b"})}) {
    std::string why;
    const auto back = from_parameter_value_msg(to_parameter_value_msg(v), why);
    REQUIRE(back);
    CHECK(*back == v);
    // PARAMETER_BOOL 1 … PARAMETER_STRING 4, then past BYTE_ARRAY 5 the arrays 6 … 9
    CHECK(to_parameter_value_msg(v).type() == v.index() + (v.index() < 4 ? 1 : 2));
  }
  rcl_interfaces::msg::ParameterValue unset;
  std::string why;
  CHECK_FALSE(from_parameter_value_msg(unset, why));
  CHECK_THAT(why, Catch::Contains("undeclared"));
  const auto d = to_descriptor_msg("speed", ParameterValue(0.2), describe("[m/s] top speed").range(0.0, 1.0).dynamic());
  CHECK(d.description() == "[m/s] top speed");
  CHECK_FALSE(d.read_only());
  REQUIRE(d.floating_point_range().size() == 1);
  CHECK(d.floating_point_range()[0].to_value() == 1.0);
  CHECK(d.integer_range().empty());
  const auto i = to_descriptor_msg("n", ParameterValue(std::int64_t{3}), describe("n").at_least(1));
  CHECK(i.read_only());
  REQUIRE(i.integer_range().size() == 1);
  CHECK(i.integer_range()[0].from_value() == 1);
  CHECK(i.integer_range()[0].to_value() == std::numeric_limits<std::int64_t>::max());
  const auto c = to_descriptor_msg("mode", ParameterValue(std::string("a")), describe("m").choices({"a", "b"}));
  CHECK(c.additional_constraints() == "one of: a, b");
  CHECK(c.floating_point_range().empty());
}

#include <catch2/catch.hpp>

#include <cmath>

#include "alphanav/runtime/errors.hpp"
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
  CHECK(store.declare<std::string>("algorithm", "dstar_lite", {"", {}, {}, {"dstar_lite", "astar", "dijkstra"}}) ==
        "astar");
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
  CHECK_THROWS_WITH(store.declare<std::string>("algorithm", "dstar_lite", {"", {}, {}, {"dstar_lite", "astar"}}),
                    Catch::Contains("algorithm") && Catch::Contains("bfs") && Catch::Contains("dstar_lite"));
  CHECK_THROWS_WITH(store.declare<double>("frequency", 1.0),
                    Catch::Contains("frequency") && Catch::Contains("double") && Catch::Contains("test.yaml"));
  CHECK_THROWS_WITH(store.declare<std::int64_t>("max_cells", 1, {"", 1.0, {}, {}}),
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

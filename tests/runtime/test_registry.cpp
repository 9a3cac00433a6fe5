#include <catch2/catch.hpp>

#include <set>
#include <sstream>

#include "alphanav/runtime/component.hpp"
#include "alphanav/runtime/errors.hpp"

using namespace alphanav::runtime;

// ALPHANAV_COMPONENT_NAMES comes from components/CMakeLists.txt: every component
// the build lists must have registered itself (none dropped by the linker).
TEST_CASE("every component in the build is registered, and only those") {
  std::set<std::string> expected;
  std::stringstream ss(ALPHANAV_COMPONENT_NAMES);
  for (std::string name; std::getline(ss, name, ',');)
    if (!name.empty()) expected.insert(name);
  std::set<std::string> registered;
  for (const auto* info : ComponentRegistry::instance().list()) registered.insert(info->name);
  CHECK(registered == expected);
}

TEST_CASE("an unknown component type lists the known ones") {
  CHECK_THROWS_AS(ComponentRegistry::instance().create("no_such_thing", {"x", "/", {}, {}, nullptr}), UnknownComponent);
  CHECK_THROWS_WITH(ComponentRegistry::instance().create("no_such_thing", {"x", "/", {}, {}, nullptr}),
                    Catch::Contains("no_such_thing") && Catch::Contains("talker"));
  REQUIRE(ComponentRegistry::instance().find("alphanav::components::Talker") != nullptr);
}

#include <catch2/catch.hpp>

#include "alphanav/runtime/errors.hpp"
#include "alphanav/runtime/qos.hpp"

using namespace alphanav::runtime;

namespace {
bool same(const QoS& a, const QoS& b) {
  return a.reliability == b.reliability && a.durability == b.durability && a.history == b.history && a.depth == b.depth;
}
}  // namespace

TEST_CASE("QoS presets are found by the names parameters use") {
  CHECK(same(QoS::from_name("default", "p"), QoS::default_profile()));
  CHECK(same(QoS::from_name("sensor_data", "p"), QoS::sensor_data()));
  CHECK(same(QoS::from_name("latched", "p"), QoS::latched()));
  CHECK(same(QoS::from_name("realsense_default", "p"), QoS::realsense_default()));
  CHECK(same(QoS::from_name("clock", "p"), QoS::clock()));
  CHECK(same(QoS::from_name("services", "p"), QoS::services()));
  // Presets that differ are told apart (the comparison above can fail).
  CHECK_FALSE(same(QoS::from_name("sensor_data", "p"), QoS::latched()));
  for (const auto& name : QoS::profile_names()) CHECK_NOTHROW(QoS::from_name(name, "p"));
  CHECK(QoS::profile_names().size() == 6);
  CHECK_THROWS_AS(QoS::from_name("Sensor_Data", "p"), ConfigError);
  CHECK_THROWS_WITH(QoS::from_name("best", "node /cb: parameter 'depth_qos'"),
                    Catch::Contains("'depth_qos'") && Catch::Contains("'best'") && Catch::Contains("'sensor_data'"));
}

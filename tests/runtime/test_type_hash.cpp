// The RIHS01 hashes and ros2msg schemas our build makes of the IDL files.
// The hashes must be rosidl's:
// each expected value below is one rosidl generated (quoted from generated
// type-description sources and `ros2 topic info -v` output, Jazzy). (Some
// generated sources of later rosidl versions carry other values, e.g. Time
// 4c96d2eb…: their generator hashes differently; Jazzy's rmw compares with
// Jazzy's.)
#include <catch2/catch.hpp>

#include "alphanav/msgs/type_hash.hpp"
#include "alphanav/msgs/type_schema.hpp"

using alphanav::msgs::type_hash;

TEST_CASE("type hashes from our IDL equal rosidl's for common types") {
  const std::pair<const char*, const char*> known[] = {
      {"builtin_interfaces/msg/Time", "RIHS01_b106235e25a4c5ed35098aa0a61a3ee9c9b18d197f398b0e4206cea9acf9c197"},
      {"std_msgs/msg/Header", "RIHS01_f49fb3ae2cf070f793645ff749683ac6b06203e41c891e17701b1cb597ce6a01"},
      {"std_msgs/msg/String", "RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18"},
      {"geometry_msgs/msg/Twist", "RIHS01_9c45bf16fe0983d80e3cfe750d6835843d265a9a6c46bd2e609fcddde6fb8d2a"},
      {"rcl_interfaces/msg/Log", "RIHS01_e28ce254ca8abc06abf92773b74602cdbf116ed34fbaf294fb9f81da9f318eac"},
      {"nav_msgs/msg/OccupancyGrid", "RIHS01_8d348150c12913a31ee0ec170fbf25089e4745d17035792a1ba94d6f0bc0cfc7"},
      {"nav_msgs/srv/GetPlan_Request", "RIHS01_f1bb9fab287948b4432a4a7e4f529e7ea6269cd06269ee8fcb911fdb4acd23c3"},
      {"nav_msgs/srv/GetPlan_Response", "RIHS01_30a947cd360777929073296c368c591dc2117a89c15b7a975a6faa0a901836fd"},
  };
  for (const auto& [name, hash] : known) {
    INFO(name);
    REQUIRE(type_hash(name) != nullptr);
    CHECK(std::string(type_hash(name)) == hash);
  }
  CHECK(type_hash("std_msgs/msg/Nope") == nullptr);
}

// Each dependency's MSG line spells its type as the fields do (pkg/Name):
// Foxglove's parser (@foxglove/rosmsg) finds a field's type by that exact name.
TEST_CASE("every IDL type has its ros2msg schema, in rosbag2's message definition encoding") {
  REQUIRE(alphanav::msgs::kTypeSchemaCount == alphanav::msgs::kTypeHashCount);
  for (std::size_t i = 0; i < alphanav::msgs::kTypeHashCount; ++i) {
    const char* name = alphanav::msgs::kTypeHashes[i].ros_name;
    INFO(name);
    REQUIRE(alphanav::msgs::type_schema(name) != nullptr);
    CHECK(std::string(alphanav::msgs::type_schema(name)).size() > 3);
  }
  const std::string sep = "\n" + std::string(80, '=') + "\nMSG: ";
  CHECK(std::string(alphanav::msgs::type_schema("nav_msgs/msg/OccupancyGrid")) ==
        "std_msgs/Header header\nnav_msgs/MapMetaData info\nint8[] data" + sep +
            "builtin_interfaces/Time\nint32 sec\nuint32 nanosec" + sep +
            "geometry_msgs/Point\nfloat64 x\nfloat64 y\nfloat64 z" + sep +
            "geometry_msgs/Pose\ngeometry_msgs/Point position\ngeometry_msgs/Quaternion orientation" + sep +
            "geometry_msgs/Quaternion\nfloat64 x\nfloat64 y\nfloat64 z\nfloat64 w" + sep +
            "nav_msgs/MapMetaData\nbuiltin_interfaces/Time map_load_time\nfloat32 resolution\nuint32 width\n"
            "uint32 height\ngeometry_msgs/Pose origin" +
            sep + "std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id");
  // Constants first, as NAME=VALUE; bounded strings and sequences, fixed arrays.
  const std::string status = alphanav::msgs::type_schema("action_msgs/msg/GoalStatus");
  CHECK(status.rfind("int8 STATUS_UNKNOWN=0\nint8 STATUS_ACCEPTED=1\n", 0) == 0);
  CHECK_THAT(alphanav::msgs::type_schema("rmw_dds_common/msg/NodeEntitiesInfo"),
             Catch::Contains("string<=256 node_name\n") && Catch::Contains("MSG: rmw_dds_common/Gid\nuint8[16] data"));
  CHECK_THAT(alphanav::msgs::type_schema("rcl_interfaces/msg/ParameterDescriptor"),
             Catch::Contains("rcl_interfaces/IntegerRange[<=1] integer_range"));
  CHECK(alphanav::msgs::type_schema("std_msgs/msg/Nope") == nullptr);
}

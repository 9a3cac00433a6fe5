// The ros2msg schema of each ROS type our IDL defines: rosbag2's message
// definition encoding, which Foxglove's WebSocket protocol (`schemaEncoding:
// "ros2msg"`) and MCAP carry so that a client decodes our CDR without our
// code. Generated at build time from the IDL files by idl/describe/idl_describe.cpp.
#pragma once

#include <cstddef>
#include <string_view>

namespace alphanav::msgs {

struct TypeSchemaEntry {
  const char* ros_name;  ///< "nav_msgs/msg/OccupancyGrid"
  const char* schema;    ///< its .msg text, then each type it uses after 80 '=' and "MSG: pkg/msg/Name"
};
extern const TypeSchemaEntry kTypeSchemas[];  // sorted by ros_name
extern const std::size_t kTypeSchemaCount;

/// The schema of ROS type `ros_name`; nullptr when no IDL file of ours defines it.
const char* type_schema(std::string_view ros_name);

}  // namespace alphanav::msgs

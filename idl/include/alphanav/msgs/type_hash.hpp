// The RIHS01 type hash of each ROS type our IDL defines (REP-2011; what
// Jazzy's rmw puts in an endpoint's USER_DATA as "typehash=RIHS01_<hex>;" and
// `ros2 topic info -v` shows), computed at build time from the IDL files by
// idl/type_hash/idl_type_hash.cpp.
#pragma once

#include <cstddef>
#include <string_view>

namespace alphanav::msgs {

struct TypeHashEntry {
  const char* ros_name;  ///< "std_msgs/msg/String", "nav_msgs/srv/GetPlan_Request"
  const char* hash;      ///< "RIHS01_" + 64 lower-case hex digits
};
extern const TypeHashEntry kTypeHashes[];  // sorted by ros_name
extern const std::size_t kTypeHashCount;

/// The hash of ROS type `ros_name`; nullptr when no IDL file of ours defines it.
const char* type_hash(std::string_view ros_name);

}  // namespace alphanav::msgs

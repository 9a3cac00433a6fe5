// A DDS GUID as ROS 2 names it (rmw_gid_t / rmw_dds_common Gid): the 12-byte
// GUID prefix and 4-byte entity id, zero-padded to 24 bytes for Humble.
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace eprosima::fastrtps::rtps {
struct GUID_t;
}

namespace alphanav::runtime {

using Gid = std::array<std::uint8_t, 16>;

Gid to_gid(const eprosima::fastrtps::rtps::GUID_t& guid);
/// "01.0f.2a.…" for logs.
std::string gid_text(const Gid& gid);

}  // namespace alphanav::runtime

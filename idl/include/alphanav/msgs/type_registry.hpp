// Every message type of our IDL by the name DDS knows it by: what lets an
// endpoint that handles messages as bytes (a bridge, a recorder) still use
// the typed support for the types we have, so that it shares a participant
// with typed endpoints of the same type (one name, one TopicDataType).
#pragma once

#include <fastdds/dds/topic/TopicDataType.hpp>

#include <cstddef>
#include <memory>
#include <string_view>

namespace alphanav::msgs {

/// A new fastddsgen TopicDataType of the type registered as `dds_type_name`
/// ("nav_msgs::msg::dds_::OccupancyGrid_"), or nullptr when no IDL file of ours defines it.
std::unique_ptr<eprosima::fastdds::dds::TopicDataType> make_type_support(std::string_view dds_type_name);

}  // namespace alphanav::msgs

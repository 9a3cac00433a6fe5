// What the runtime's endpoints share of Fast DDS' time arguments: a duration
// as DDS takes it, and a writer's wait for every sample to be acknowledged.
#pragma once

#include <fastrtps/types/TypesBase.h>
#include <fastdds/dds/publisher/DataWriter.hpp>

#include <chrono>
#include <cstdint>

namespace alphanav::runtime {

inline eprosima::fastrtps::Duration_t dds_duration(std::chrono::nanoseconds d) {
  const auto ns = d.count();
  return eprosima::fastrtps::Duration_t(static_cast<std::int32_t>(ns / 1000000000),
                                        static_cast<std::uint32_t>(ns % 1000000000));
}

/// True once every sample `writer` wrote was acknowledged by its matched
/// reliable readers, within `timeout` [wall].
inline bool all_acknowledged(eprosima::fastdds::dds::DataWriter& writer, std::chrono::nanoseconds timeout) {
  return writer.wait_for_acknowledgments(dds_duration(timeout)) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
}

}  // namespace alphanav::runtime

// rmw_dds_common/msg/ParticipantEntitiesInfo, the ros_discovery_info sample,
// with the Gid size of the distribution in use (ros_distro.hpp): one DDS type
// name, two layouts (Humble uint8[24], Jazzy uint8[16]), so it is serialized
// here rather than generated from one IDL.
#pragma once

#include <fastdds/dds/topic/TopicDataType.hpp>

#include <cstddef>
#include <string>
#include <vector>

#include "alphanav/runtime/gid.hpp"

namespace alphanav::runtime {

struct NodeEntitiesInfo {
  std::string node_namespace;  ///< string<256>
  std::string node_name;       ///< string<256>
  std::vector<Gid> reader_gids, writer_gids;
};

struct ParticipantEntitiesInfo {
  Gid gid{};
  std::vector<NodeEntitiesInfo> nodes;
};

class ParticipantEntitiesInfoType : public eprosima::fastdds::dds::TopicDataType {
 public:
  /// `gid_size`: 16 or 24 bytes on the wire (ours are 16, zero-padded to 24;
  /// a 24-byte Gid read keeps its first 16).
  explicit ParticipantEntitiesInfoType(std::size_t gid_size);
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override;
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override;
  std::function<uint32_t()> getSerializedSizeProvider(void* data) override;
  void* createData() override;
  void deleteData(void* data) override;
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle, bool force_md5) override;

 private:
  std::size_t gid_size_;
};

}  // namespace alphanav::runtime

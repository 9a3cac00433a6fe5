// A message as bytes: the CDR payload as it travels, its 4-byte encapsulation
// header first; the serialized endpoints (a bridge's, a recorder's) hand
// these over. For a type our IDL defines they still use its typed support
// (msgs/type_registry.hpp) and convert, because a participant holds one
// TopicDataType per type name: a typed and a raw-bytes support of one name
// would read each other's samples. Raw bytes (SerializedType) serve the
// types we do not have.
#pragma once

#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace eprosima::fastdds::dds {
class DomainParticipant;
}

namespace alphanav::runtime {

struct SerializedMessage {
  std::vector<std::uint8_t> data;  ///< the CDR payload, encapsulation header first
};

/// A TopicDataType named as ROS 2 names a type ("nav_msgs::msg::dds_::OccupancyGrid_")
/// whose samples are SerializedMessages.
class SerializedType : public eprosima::fastdds::dds::TopicDataType {
 public:
  explicit SerializedType(const std::string& dds_type_name);
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override;
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override;
  std::function<uint32_t()> getSerializedSizeProvider(void* data) override;
  void* createData() override;
  void deleteData(void* data) override;
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle, bool force_md5) override;
};

/// How a serialized endpoint of one DDS type name keeps its samples: the
/// typed support (samples converted to and from bytes), or SerializedType
/// (samples are the bytes).
class SerializedCodec {
 public:
  enum class Use {
    kTyped,     ///< the typed support whenever we have the type: bytes are checked (writers)
    kRawBytes,  ///< the bytes as they travel unless `participant` has the typed support registered
                ///< already (readers: no decode and re-encode; a typed endpoint made later refuses)
  };
  SerializedCodec(const std::string& dds_type_name, Use use,
                  const eprosima::fastdds::dds::DomainParticipant* participant);
  const eprosima::fastdds::dds::TypeSupport& type() const { return type_; }
  /// A sample of the support's kind, to take into or write from.
  std::shared_ptr<void> make_sample() const;
  /// The sample's bytes (for SerializedType: a copy of them).
  bool to_bytes(void* sample, SerializedMessage& out) const;
  /// `in` into the sample; false when the bytes are not a message of the type.
  bool from_bytes(const SerializedMessage& in, void* sample) const;

 private:
  eprosima::fastdds::dds::TypeSupport type_;
  bool typed_ = false;
};

}  // namespace alphanav::runtime

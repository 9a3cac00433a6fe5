// A reader of a ROS 2 topic by its DDS type name, handing over each sample
// as its serialized bytes (rclcpp's GenericSubscription): what a bridge
// (the Foxglove server) or a recorder (MCAP) needs, to pass on messages of
// types it does not compile in. The bytes are the CDR payload as it came,
// its 4-byte encapsulation header first.
//
// Its type support carries bytes, not a message, so it cannot share a
// participant with a typed reader or writer of the same type name:
// Context::acquire_topic refuses the mix; give such a node a Context of its own.
#pragma once

#include <fastdds/dds/topic/TopicDataType.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "alphanav/runtime/subscription.hpp"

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

class SerializedSubscription : public SubscriptionBase {
 public:
  /// `receive_ns` [ns] the node time the sample was taken.
  using Callback = std::function<void(const SerializedMessage&, const MessageInfo&, std::int64_t receive_ns)>;
  SerializedSubscription(EndpointOwner owner, std::string topic_fqn, const std::string& dds_type_name, const QoS& qos,
                         Callback callback);

 protected:
  std::size_t take_and_dispatch(std::size_t max) override;

 private:
  Callback callback_;
  SerializedMessage sample_;
};

}  // namespace alphanav::runtime

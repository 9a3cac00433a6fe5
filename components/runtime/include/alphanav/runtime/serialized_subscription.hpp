// A reader of a ROS 2 topic by its DDS type name, handing over each sample
// as its serialized bytes (rclcpp's GenericSubscription): what a bridge
// (the Foxglove server) or a recorder (MCAP) needs, to pass on messages of
// types it does not compile in. The bytes are the CDR payload as it came,
// its 4-byte encapsulation header first.
//
// For a type of our IDL it reads with the typed support (serialized_message.hpp),
// so it shares a participant with typed endpoints of that type.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "alphanav/runtime/serialized_message.hpp"
#include "alphanav/runtime/subscription.hpp"

namespace alphanav::runtime {

class SerializedSubscription : public SubscriptionBase {
 public:
  /// `receive_ns` [ns] the node time the sample was taken.
  using Callback = std::function<void(const SerializedMessage&, const MessageInfo&, std::int64_t receive_ns)>;
  SerializedSubscription(EndpointOwner owner, std::string topic_fqn, const std::string& dds_type_name, const QoS& qos,
                         Callback callback);

 protected:
  std::size_t take_and_dispatch(std::size_t max) override;

 private:
  SerializedSubscription(EndpointOwner owner, std::string topic_fqn, SerializedCodec codec, const QoS& qos,
                         Callback callback);

  Callback callback_;
  SerializedCodec codec_;
  std::shared_ptr<void> sample_;  // reused
  SerializedMessage bytes_;       // reused
};

}  // namespace alphanav::runtime

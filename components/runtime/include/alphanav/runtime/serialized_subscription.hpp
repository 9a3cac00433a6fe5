// A reader of a ROS 2 topic by its DDS type name, handing over each sample
// as its serialized bytes (rclcpp's GenericSubscription): what a bridge
// (the Foxglove server) or a recorder (MCAP) needs, to pass on messages of
// types it does not compile in. The bytes are the CDR payload as it came,
// its 4-byte encapsulation header first.
//
// It reads the bytes as they travel (no decode, no re-encode) unless its
// participant has the typed support of that type registered already; then it
// reads typed samples and serializes them (serialized_message.hpp). A typed
// endpoint of the type made after it in the same participant is refused.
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

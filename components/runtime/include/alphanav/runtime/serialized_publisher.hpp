// A writer of a ROS 2 topic by its DDS type name that sends bytes already
// serialized (rclcpp's GenericPublisher): what a bridge needs to publish for
// a client whose messages it does not decode (the Foxglove server's
// clientPublish). The bytes are a CDR payload, its 4-byte encapsulation
// header first; for a type of our IDL they are read into the typed message
// first (serialized_message.hpp), so bytes that are not one are refused here.
#pragma once

#include <memory>
#include <string>

#include "alphanav/runtime/publisher.hpp"
#include "alphanav/runtime/serialized_message.hpp"

namespace alphanav::runtime {

class SerializedPublisher : public PublisherBase {
 public:
  SerializedPublisher(EndpointOwner owner, std::string topic_fqn, const std::string& dds_type_name, const QoS& qos)
      : SerializedPublisher(std::move(owner), std::move(topic_fqn),
                            SerializedCodec(dds_type_name, SerializedCodec::Use::kTyped, nullptr), qos) {}
  /// False when the bytes are not a message of the type (too short, or not
  /// its CDR) or DDS did not take them. From one thread at a time.
  bool publish(const SerializedMessage& message);

 private:
  SerializedPublisher(EndpointOwner owner, std::string topic_fqn, SerializedCodec codec, const QoS& qos)
      : PublisherBase(std::move(owner), std::move(topic_fqn), codec.type(), qos),
        codec_(std::move(codec)),
        sample_(codec_.make_sample()) {}
  SerializedCodec codec_;
  std::shared_ptr<void> sample_;  // reused
};

}  // namespace alphanav::runtime

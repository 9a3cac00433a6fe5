#include "alphanav/runtime/serialized_subscription.hpp"

#include "alphanav/runtime/clock.hpp"
#include "alphanav/runtime/context.hpp"

namespace alphanav::runtime {

SerializedSubscription::SerializedSubscription(EndpointOwner owner, std::string topic_fqn,
                                               const std::string& dds_type_name, const QoS& qos, Callback callback)
    : SerializedSubscription(
          owner, std::move(topic_fqn),
          SerializedCodec(dds_type_name, SerializedCodec::Use::kRawBytes, owner.context->participant()), qos,
          std::move(callback)) {}

SerializedSubscription::SerializedSubscription(EndpointOwner owner, std::string topic_fqn, SerializedCodec codec,
                                               const QoS& qos, Callback callback)
    : SubscriptionBase(std::move(owner), std::move(topic_fqn), codec.type(), qos),
      callback_(std::move(callback)),
      codec_(std::move(codec)),
      sample_(codec_.make_sample()) {}

std::size_t SerializedSubscription::take_and_dispatch(std::size_t max) {
  return take_each(sample_.get(), max, [this](const MessageInfo& mi) {
    if (!codec_.to_bytes(sample_.get(), bytes_)) return;  // a sample we took, our own type: cannot fail short of memory
    callback_(bytes_, mi, node_clock::now_ns());
  });
}

}  // namespace alphanav::runtime

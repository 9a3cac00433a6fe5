#include "alphanav/runtime/serialized_subscription.hpp"

#include <cstring>

#include "alphanav/runtime/clock.hpp"

namespace alphanav::runtime {

SerializedType::SerializedType(const std::string& dds_type_name) {
  setName(dds_type_name.c_str());
  // Pools start at this size and grow (PREALLOCATED_WITH_REALLOC): maps and images are larger.
  m_typeSize = 65536;
  m_isGetKeyDefined = false;
}

bool SerializedType::serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) {
  const auto& m = *static_cast<const SerializedMessage*>(data);
  if (m.data.size() < 4 || m.data.size() > payload->max_size) return false;  // no encapsulation, or too large
  std::memcpy(payload->data, m.data.data(), m.data.size());
  payload->length = static_cast<std::uint32_t>(m.data.size());
  payload->encapsulation = m.data[1] == 0 ? CDR_BE : CDR_LE;
  return true;
}

bool SerializedType::deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) {
  auto& m = *static_cast<SerializedMessage*>(data);
  m.data.assign(payload->data, payload->data + payload->length);
  return true;
}

std::function<uint32_t()> SerializedType::getSerializedSizeProvider(void* data) {
  return [data] { return static_cast<uint32_t>(static_cast<const SerializedMessage*>(data)->data.size()); };
}

void* SerializedType::createData() {
  return new SerializedMessage();
}

void SerializedType::deleteData(void* data) {
  delete static_cast<SerializedMessage*>(data);
}

bool SerializedType::getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) {
  return false;  // ROS 2 types are unkeyed
}

SerializedSubscription::SerializedSubscription(EndpointOwner owner, std::string topic_fqn,
                                               const std::string& dds_type_name, const QoS& qos, Callback callback)
    : SubscriptionBase(std::move(owner), std::move(topic_fqn),
                       eprosima::fastdds::dds::TypeSupport(new SerializedType(dds_type_name)), qos),
      callback_(std::move(callback)) {}

std::size_t SerializedSubscription::take_and_dispatch(std::size_t max) {
  return take_each(sample_, max, [this](const SerializedMessage& m, const MessageInfo& mi) {
    callback_(m, mi, node_clock::now_ns());
  });
}

}  // namespace alphanav::runtime

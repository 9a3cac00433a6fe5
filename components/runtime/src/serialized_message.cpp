#include "alphanav/runtime/serialized_message.hpp"

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstring>

#include <fastdds/dds/domain/DomainParticipant.hpp>

#include "alphanav/msgs/type_registry.hpp"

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

SerializedCodec::SerializedCodec(const std::string& dds_type_name, Use use,
                                 const eprosima::fastdds::dds::DomainParticipant* participant) {
  if (use == Use::kRawBytes && participant != nullptr) {
    const auto registered = participant->find_type(dds_type_name);
    if (registered.empty() || dynamic_cast<SerializedType*>(registered.get()) != nullptr) {
      type_ = eprosima::fastdds::dds::TypeSupport(new SerializedType(dds_type_name));
      return;
    }
  }
  if (auto t = msgs::make_type_support(dds_type_name)) {
    type_ = eprosima::fastdds::dds::TypeSupport(t.release());
    typed_ = true;
  } else {
    type_ = eprosima::fastdds::dds::TypeSupport(new SerializedType(dds_type_name));
  }
}

std::shared_ptr<void> SerializedCodec::make_sample() const {
  auto type = type_;  // the deleter keeps the support alive
  return std::shared_ptr<void>(type_->createData(), [type](void* p) { type->deleteData(p); });
}

bool SerializedCodec::to_bytes(void* sample, SerializedMessage& out) const {
  if (!typed_) {
    out.data = static_cast<const SerializedMessage*>(sample)->data;
    return true;
  }
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type_->getSerializedSizeProvider(sample)());
  if (!type_->serialize(sample, &payload)) return false;
  out.data.assign(payload.data, payload.data + payload.length);
  return true;
}

bool SerializedCodec::from_bytes(const SerializedMessage& in, void* sample) const {
  if (in.data.size() < 4) return false;  // not even the encapsulation header
  if (!typed_) {
    static_cast<SerializedMessage*>(sample)->data = in.data;
    return true;
  }
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(in.data.size()));
  std::memcpy(payload.data, in.data.data(), in.data.size());
  payload.length = static_cast<std::uint32_t>(in.data.size());
  payload.encapsulation = in.data[1] == 0 ? CDR_BE : CDR_LE;
  try {
    return type_->deserialize(&payload, sample);
  } catch (const std::exception&) {
    return false;  // fastcdr throws NotEnoughMemoryException on a short payload
  }
}

}  // namespace alphanav::runtime

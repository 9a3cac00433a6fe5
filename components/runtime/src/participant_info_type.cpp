#include "participant_info_type.hpp"

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastcdr/exceptions/BadParamException.h>
#include <fastcdr/exceptions/NotEnoughMemoryException.h>

#include <algorithm>

namespace alphanav::runtime {

namespace {
using eprosima::fastcdr::Cdr;
constexpr std::size_t kMaxName = 256;  // string<256> in rmw_dds_common's NodeEntitiesInfo

void put_gid(Cdr& c, const Gid& gid, std::size_t size) {
  for (std::size_t i = 0; i < size; ++i) c << (i < gid.size() ? gid[i] : std::uint8_t{0});
}
Gid get_gid(Cdr& c, std::size_t size) {
  Gid out{};
  for (std::size_t i = 0; i < size; ++i) {
    std::uint8_t b = 0;
    c >> b;
    if (i < out.size()) out[i] = b;
  }
  return out;
}
void put_gids(Cdr& c, const std::vector<Gid>& gids, std::size_t size) {
  c << static_cast<std::uint32_t>(gids.size());
  for (const Gid& g : gids) put_gid(c, g, size);
}
// [bytes] what is left of the sample to read.
std::size_t remaining(Cdr& c, std::size_t length) {
  const std::size_t used = c.getSerializedDataLength();
  return used < length ? length - used : 0;
}
// `length`: the sample's [bytes]; a count of Gids it cannot hold is a
// malformed sample, not an allocation.
std::vector<Gid> get_gids(Cdr& c, std::size_t size, std::size_t length) {
  std::uint32_t n = 0;
  c >> n;
  if (n > remaining(c, length) / size)
    throw eprosima::fastcdr::exception::NotEnoughMemoryException("a Gid count past the sample's end");
  std::vector<Gid> out;
  out.reserve(n);
  for (std::uint32_t i = 0; i < n; ++i) out.push_back(get_gid(c, size));
  return out;
}
std::string get_name(Cdr& c) {
  std::string s;
  c >> s;
  if (s.size() > kMaxName) throw eprosima::fastcdr::exception::BadParamException("a name longer than 256");
  return s;
}
// CDR size, counting alignment from the start of the body.
std::size_t align(std::size_t at, std::size_t n) {
  return (n - at % n) % n;
}
std::size_t string_size(std::size_t at, const std::string& s) {
  return align(at, 4) + 4 + s.size() + 1;
}
}  // namespace

ParticipantEntitiesInfoType::ParticipantEntitiesInfoType(std::size_t gid_size) : gid_size_(gid_size) {
  setName("rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_");
  // The payload pools start at this size and grow (PREALLOCATED_WITH_REALLOC):
  // a few nodes with a few dozen endpoints each.
  m_typeSize = 16384;
  m_isGetKeyDefined = false;
}

bool ParticipantEntitiesInfoType::serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) {
  const auto& info = *static_cast<const ParticipantEntitiesInfo*>(data);
  eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(payload->data), payload->max_size);
  Cdr c(buffer, Cdr::DEFAULT_ENDIAN, Cdr::DDS_CDR);
  payload->encapsulation = c.endianness() == Cdr::BIG_ENDIANNESS ? CDR_BE : CDR_LE;
  try {
    c.serialize_encapsulation();
    put_gid(c, info.gid, gid_size_);
    c << static_cast<std::uint32_t>(info.nodes.size());
    for (const NodeEntitiesInfo& n : info.nodes) {
      c << n.node_namespace << n.node_name;
      put_gids(c, n.reader_gids, gid_size_);
      put_gids(c, n.writer_gids, gid_size_);
    }
  } catch (const eprosima::fastcdr::exception::NotEnoughMemoryException&) {
    return false;
  }
  payload->length = static_cast<std::uint32_t>(c.getSerializedDataLength());
  return true;
}

bool ParticipantEntitiesInfoType::deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) {
  auto& info = *static_cast<ParticipantEntitiesInfo*>(data);
  eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(payload->data), payload->length);
  Cdr c(buffer, Cdr::DEFAULT_ENDIAN, Cdr::DDS_CDR);
  try {
    c.read_encapsulation();
    info.gid = get_gid(c, gid_size_);
    std::uint32_t count = 0;
    c >> count;
    // Each node takes at least its two names' lengths and two counts (16 bytes): a malformed count.
    if (count > remaining(c, payload->length) / 16) return false;
    info.nodes.clear();
    for (std::uint32_t i = 0; i < count; ++i) {
      NodeEntitiesInfo n;
      n.node_namespace = get_name(c);
      n.node_name = get_name(c);
      n.reader_gids = get_gids(c, gid_size_, payload->length);
      n.writer_gids = get_gids(c, gid_size_, payload->length);
      info.nodes.push_back(std::move(n));
    }
    // More than CDR's final padding left: not this layout (Humble's 24-byte
    // Gid read as Jazzy's leaves its zero padding as a node count of 0 and
    // the rest unread), or malformed.
    if (remaining(c, payload->length) > 3) return false;
  } catch (const eprosima::fastcdr::exception::Exception&) {
    return false;  // a sample of the other layout, or malformed: dropped
  }
  return true;
}

std::function<uint32_t()> ParticipantEntitiesInfoType::getSerializedSizeProvider(void* data) {
  return [data, g = gid_size_]() -> uint32_t {
    const auto& info = *static_cast<const ParticipantEntitiesInfo*>(data);
    std::size_t at = g;      // the gid (uint8s: no alignment)
    at += align(at, 4) + 4;  // the node count
    for (const NodeEntitiesInfo& n : info.nodes) {
      at += string_size(at, n.node_namespace);
      at += string_size(at, n.node_name);
      for (const auto* gids : {&n.reader_gids, &n.writer_gids}) at += align(at, 4) + 4 + gids->size() * g;
    }
    return static_cast<uint32_t>(at + 4);  // + the encapsulation
  };
}

void* ParticipantEntitiesInfoType::createData() {
  return new ParticipantEntitiesInfo();
}

void ParticipantEntitiesInfoType::deleteData(void* data) {
  delete static_cast<ParticipantEntitiesInfo*>(data);
}

bool ParticipantEntitiesInfoType::getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) {
  return false;  // unkeyed, as rmw_dds_common's
}

}  // namespace alphanav::runtime

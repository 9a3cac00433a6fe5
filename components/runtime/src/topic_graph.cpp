#include "alphanav/runtime/topic_graph.hpp"

#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>
#include <fastdds/rtps/reader/ReaderDiscoveryInfo.h>
#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>

#include "alphanav/runtime/names.hpp"

namespace alphanav::runtime {
namespace rtps = eprosima::fastrtps::rtps;

namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

Gid participant_of(const rtps::GUID_t& guid) {
  rtps::GUID_t p = guid;
  p.entityId = rtps::c_EntityId_RTPSParticipant;
  return to_gid(p);
}

}  // namespace

bool parse_dds_topic(const std::string& dds_topic, DiscoveredEndpoint::Kind& kind, std::string& ros_name) {
  if (dds_topic.size() < 4 || dds_topic[2] != '/') return false;
  const std::string prefix = dds_topic.substr(0, 2);
  std::string rest = dds_topic.substr(2);  // "/a/b…", the leading '/' kept
  if (prefix == "rt") {
    kind = DiscoveredEndpoint::Kind::Topic;
  } else if (prefix == "rq" && ends_with(rest, "Request") && rest.size() > 8) {
    kind = DiscoveredEndpoint::Kind::Request;
    rest.resize(rest.size() - 7);
  } else if (prefix == "rr" && ends_with(rest, "Reply") && rest.size() > 6) {
    kind = DiscoveredEndpoint::Kind::Reply;
    rest.resize(rest.size() - 5);
  } else {
    return false;
  }
  ros_name = std::move(rest);
  return true;
}

std::uint64_t TopicGraph::version() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return version_;
}

TopicGraphSnapshot TopicGraph::snapshot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  TopicGraphSnapshot out;
  out.version = version_;
  out.endpoints.reserve(endpoints_.size());
  for (const auto& [gid, e] : endpoints_)
    if (e.participant != own_) out.endpoints.push_back(e);
  return out;
}

void TopicGraph::set_own_participant(const Gid& prefix) {
  std::lock_guard<std::mutex> lock(mutex_);
  own_ = prefix;
  ++version_;
}

void TopicGraph::update(bool present, DiscoveredEndpoint endpoint, const std::string& dds_topic) {
  if (!parse_dds_topic(dds_topic, endpoint.kind, endpoint.name)) return;
  endpoint.ros_type = ros_type_name(endpoint.dds_type);
  std::lock_guard<std::mutex> lock(mutex_);
  if (present) {
    endpoints_[endpoint.gid] = std::move(endpoint);
  } else if (endpoints_.erase(endpoint.gid) == 0) {
    return;
  }
  ++version_;
}

void TopicGraph::on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) {
  using S = rtps::WriterDiscoveryInfo::DISCOVERY_STATUS;
  DiscoveredEndpoint e;
  e.gid = to_gid(info.info.guid());
  e.participant = participant_of(info.info.guid());
  e.dds_type = info.info.typeName().to_string();
  e.writer = true;
  e.reliable = info.info.m_qos.m_reliability.kind == eprosima::fastdds::dds::RELIABLE_RELIABILITY_QOS;
  e.transient_local = info.info.m_qos.m_durability.kind != eprosima::fastdds::dds::VOLATILE_DURABILITY_QOS;
  update(info.status != S::REMOVED_WRITER, std::move(e), info.info.topicName().to_string());
}

void TopicGraph::on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant*, rtps::ReaderDiscoveryInfo&& info) {
  using S = rtps::ReaderDiscoveryInfo::DISCOVERY_STATUS;
  DiscoveredEndpoint e;
  e.gid = to_gid(info.info.guid());
  e.participant = participant_of(info.info.guid());
  e.dds_type = info.info.typeName().to_string();
  e.writer = false;
  e.reliable = info.info.m_qos.m_reliability.kind == eprosima::fastdds::dds::RELIABLE_RELIABILITY_QOS;
  e.transient_local = info.info.m_qos.m_durability.kind != eprosima::fastdds::dds::VOLATILE_DURABILITY_QOS;
  update(info.status != S::REMOVED_READER, std::move(e), info.info.topicName().to_string());
}

void TopicGraph::on_participant_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                          rtps::ParticipantDiscoveryInfo&& info) {
  using S = rtps::ParticipantDiscoveryInfo::DISCOVERY_STATUS;
  if (info.status != S::REMOVED_PARTICIPANT && info.status != S::DROPPED_PARTICIPANT) return;
  const Gid prefix = participant_of(info.info.m_guid);
  std::lock_guard<std::mutex> lock(mutex_);
  bool changed = false;
  for (auto it = endpoints_.begin(); it != endpoints_.end();) {
    if (it->second.participant == prefix) {
      it = endpoints_.erase(it);
      changed = true;
    } else {
      ++it;
    }
  }
  if (changed) ++version_;
}

}  // namespace alphanav::runtime

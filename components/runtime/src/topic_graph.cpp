#include "alphanav/runtime/topic_graph.hpp"

#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>
#include <fastdds/rtps/reader/ReaderDiscoveryInfo.h>
#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>

#include <algorithm>

#include "alphanav/runtime/names.hpp"

namespace alphanav::runtime {
namespace rtps = eprosima::fastrtps::rtps;

namespace {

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
  } else if (prefix == "rq" && has_suffix(rest, "Request") && rest.size() > 8) {
    kind = DiscoveredEndpoint::Kind::Request;
    rest.resize(rest.size() - 7);
  } else if (prefix == "rr" && has_suffix(rest, "Reply") && rest.size() > 6) {
    kind = DiscoveredEndpoint::Kind::Reply;
    rest.resize(rest.size() - 5);
  } else {
    return false;
  }
  ros_name = std::move(rest);
  return true;
}

bool TopicOffer::all_reliable() const {
  return std::all_of(reliable.begin(), reliable.end(), [](bool b) { return b; });
}

bool TopicOffer::all_transient_local() const {
  return std::all_of(transient_local.begin(), transient_local.end(), [](bool b) { return b; });
}

bool is_hidden_name(const std::string& name) {
  return name.find("/_") != std::string::npos;
}

std::map<std::string, TopicOffer> topic_offers(const TopicGraphSnapshot& snapshot, bool include_hidden) {
  std::map<std::string, TopicOffer> out;
  for (const auto& e : snapshot.endpoints) {
    if (e.kind != DiscoveredEndpoint::Kind::Topic || !e.writer) continue;
    if (!include_hidden && is_hidden_name(e.name)) continue;
    auto [it, fresh] = out.try_emplace(e.name);
    TopicOffer& o = it->second;
    if (fresh) {
      o.ros_type = e.ros_type;
      o.dds_type = e.dds_type;
    } else if (o.dds_type != e.dds_type) {
      o.types_agree = false;
    }
    o.reliable.push_back(e.reliable);
    o.transient_local.push_back(e.transient_local);
  }
  return out;
}

std::map<std::string, std::string> service_offers(const TopicGraphSnapshot& snapshot, bool include_hidden) {
  const std::string suffix = "_Request";
  std::map<std::string, std::string> out;
  for (const auto& e : snapshot.endpoints) {
    if (e.kind != DiscoveredEndpoint::Kind::Request || e.writer) continue;  // the server's request reader
    if (!include_hidden && is_hidden_name(e.name)) continue;
    if (e.ros_type.size() <= suffix.size() || !has_suffix(e.ros_type, suffix)) continue;
    out.try_emplace(e.name, e.ros_type.substr(0, e.ros_type.size() - suffix.size()));
  }
  return out;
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

namespace {
// A writer's or reader's announcement as an endpoint (WriterProxyData and
// ReaderProxyData have the same accessors).
template <class ProxyData>
DiscoveredEndpoint endpoint_of(const ProxyData& d, bool writer) {
  DiscoveredEndpoint e;
  e.gid = to_gid(d.guid());
  e.participant = participant_of(d.guid());
  e.dds_type = d.typeName().to_string();
  e.writer = writer;
  e.reliable = d.m_qos.m_reliability.kind == eprosima::fastdds::dds::RELIABLE_RELIABILITY_QOS;
  e.transient_local = d.m_qos.m_durability.kind != eprosima::fastdds::dds::VOLATILE_DURABILITY_QOS;
  return e;
}
}  // namespace

void TopicGraph::on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) {
  update(info.status != rtps::WriterDiscoveryInfo::REMOVED_WRITER, endpoint_of(info.info, true),
         info.info.topicName().to_string());
}

void TopicGraph::on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant*, rtps::ReaderDiscoveryInfo&& info) {
  update(info.status != rtps::ReaderDiscoveryInfo::REMOVED_READER, endpoint_of(info.info, false),
         info.info.topicName().to_string());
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

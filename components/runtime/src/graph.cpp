#include "alphanav/runtime/graph.hpp"

#include <fastdds/rtps/common/Guid.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>

#include <cstdio>

#include "alphanav/msgs/type_support.hpp"
#include "alphanav/runtime/context.hpp"
#include "alphanav/runtime/errors.hpp"
#include "alphanav/runtime/qos.hpp"
#include "rmw_dds_common/msg/ParticipantEntitiesInfo.h"

namespace alphanav::runtime {
namespace dds = eprosima::fastdds::dds;
using rmw_dds_common::msg::ParticipantEntitiesInfo;

Gid to_gid(const eprosima::fastrtps::rtps::GUID_t& guid) {
  Gid out{};
  std::copy(std::begin(guid.guidPrefix.value), std::end(guid.guidPrefix.value), out.begin());
  std::copy(std::begin(guid.entityId.value), std::end(guid.entityId.value), out.begin() + 12);
  return out;
}

std::string gid_text(const Gid& gid) {
  std::string out;
  char buf[4];
  for (size_t i = 0; i < gid.size(); ++i) {
    std::snprintf(buf, sizeof buf, i ? ".%02x" : "%02x", gid[i]);
    out += buf;
  }
  return out;
}

namespace {
rmw_dds_common::msg::Gid to_msg(const Gid& gid) {
  rmw_dds_common::msg::Gid msg;
  auto& data = msg.data();  // 16 bytes (Jazzy) or 24 (Humble, zero-padded)
  data.fill(0);
  std::copy(gid.begin(), gid.end(), data.begin());
  return msg;
}
}  // namespace

GraphPublisher::GraphPublisher(Context& context) : context_(context) {
  dds::TypeSupport type(new msgs::TypeSupport<ParticipantEntitiesInfo>::type());
  dds::Topic* topic = context_.acquire_topic("ros_discovery_info", type);
  dds::DataWriterQos qos = context_.publisher()->get_default_datawriter_qos();
  apply_qos(QoS::graph_info(), qos);
  writer_ = context_.publisher()->create_datawriter(topic, qos);
  if (writer_ == nullptr) throw DdsError("cannot create the ros_discovery_info writer");
  std::lock_guard<std::mutex> lock(mutex_);
  publish_locked();
}

GraphPublisher::~GraphPublisher() {
  if (writer_ != nullptr) {
    dds::Topic* topic = writer_->get_topic();
    context_.publisher()->delete_datawriter(writer_);
    context_.release_topic(topic);
  }
}

void GraphPublisher::publish_locked() {
  ParticipantEntitiesInfo info;
  info.gid(to_msg(to_gid(context_.participant()->guid())));
  for (const auto& [key, entities] : nodes_) {
    rmw_dds_common::msg::NodeEntitiesInfo node;
    node.node_namespace(key.first);
    node.node_name(key.second);
    for (const auto& g : entities.readers) node.reader_gid_seq().push_back(to_msg(g));
    for (const auto& g : entities.writers) node.writer_gid_seq().push_back(to_msg(g));
    info.node_entities_info_seq().push_back(std::move(node));
  }
  writer_->write(&info);
}

void GraphPublisher::add_node(const std::string& ns, const std::string& name) {
  std::lock_guard<std::mutex> lock(mutex_);
  nodes_[{ns, name}];
  publish_locked();
}

void GraphPublisher::remove_node(const std::string& ns, const std::string& name) {
  std::lock_guard<std::mutex> lock(mutex_);
  nodes_.erase({ns, name});
  publish_locked();
}

void GraphPublisher::add_reader(const std::string& ns, const std::string& name, const Gid& gid) {
  std::lock_guard<std::mutex> lock(mutex_);
  nodes_[{ns, name}].readers.insert(gid);
  publish_locked();
}

void GraphPublisher::remove_reader(const std::string& ns, const std::string& name, const Gid& gid) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = nodes_.find({ns, name});
  if (it == nodes_.end()) return;
  it->second.readers.erase(gid);
  publish_locked();
}

void GraphPublisher::add_writer(const std::string& ns, const std::string& name, const Gid& gid) {
  std::lock_guard<std::mutex> lock(mutex_);
  nodes_[{ns, name}].writers.insert(gid);
  publish_locked();
}

void GraphPublisher::remove_writer(const std::string& ns, const std::string& name, const Gid& gid) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = nodes_.find({ns, name});
  if (it == nodes_.end()) return;
  it->second.writers.erase(gid);
  publish_locked();
}

}  // namespace alphanav::runtime

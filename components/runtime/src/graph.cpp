#include "alphanav/runtime/graph.hpp"

#include <fastdds/rtps/common/Guid.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include <cstdio>

#include "alphanav/msgs/type_support.hpp"
#include "alphanav/runtime/context.hpp"
#include "alphanav/runtime/errors.hpp"
#include "alphanav/runtime/names.hpp"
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
Gid from_msg(const rmw_dds_common::msg::Gid& msg) {
  Gid out{};
  std::copy(msg.data().begin(), msg.data().begin() + static_cast<std::ptrdiff_t>(out.size()), out.begin());
  return out;
}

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

std::string GraphPublisher::node_of_writer(const Gid& writer) const {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [key, entities] : nodes_)
    if (entities.writers.count(writer) != 0) return node_fqn(key.first, key.second);
  return {};
}

GraphCache::GraphCache(Context& context) : context_(context) {
  dds::TypeSupport type(new msgs::TypeSupport<ParticipantEntitiesInfo>::type());
  topic_ = context_.acquire_topic("ros_discovery_info", type);
  dds::DataReaderQos qos = context_.subscriber()->get_default_datareader_qos();
  // Unkeyed: one history for all participants; deep enough for every late joiner's latched sample.
  apply_qos(QoS::graph_info().keep_last(256), qos);
  reader_ = context_.subscriber()->create_datareader(topic_, qos, this, dds::StatusMask::data_available());
  if (reader_ == nullptr) {
    context_.release_topic(topic_);
    throw DdsError("cannot create the ros_discovery_info reader");
  }
}

GraphCache::~GraphCache() {
  if (reader_ == nullptr) return;
  reader_->set_listener(nullptr);
  context_.subscriber()->delete_datareader(reader_);
  context_.release_topic(topic_);
}

void GraphCache::on_data_available(dds::DataReader* reader) {
  ParticipantEntitiesInfo info;
  dds::SampleInfo si;
  while (reader->take_next_sample(&info, &si) == ReturnCode_t::RETCODE_OK) {
    if (!si.valid_data) continue;
    std::map<Gid, std::string> writers;
    for (const auto& node : info.node_entities_info_seq())
      for (const auto& w : node.writer_gid_seq())
        writers[from_msg(w)] = node_fqn(node.node_namespace().c_str(), node.node_name().c_str());
    std::lock_guard<std::mutex> lock(mutex_);
    writers_[from_msg(info.gid())] = std::move(writers);
  }
}

std::string GraphCache::node_of_writer(const Gid& writer) const {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [participant, writers] : writers_) {
    const auto it = writers.find(writer);
    if (it != writers.end()) return it->second;
  }
  return {};
}

}  // namespace alphanav::runtime

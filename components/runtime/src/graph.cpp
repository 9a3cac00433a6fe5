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

#include "alphanav/runtime/context.hpp"
#include "alphanav/runtime/errors.hpp"
#include "alphanav/runtime/names.hpp"
#include "alphanav/runtime/qos.hpp"
#include "alphanav/runtime/ros_distro.hpp"
#include "participant_info_type.hpp"

namespace alphanav::runtime {
namespace dds = eprosima::fastdds::dds;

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
// The sample's type in the layout of the distribution in use.
dds::TypeSupport participant_info_type() {
  return dds::TypeSupport(new ParticipantEntitiesInfoType(gid_wire_size(ros_distro().distro)));
}
}  // namespace

GraphPublisher::GraphPublisher(Context& context) : context_(context) {
  dds::Topic* topic = context_.acquire_topic("ros_discovery_info", participant_info_type());
  dds::DataWriterQos qos = context_.publisher()->get_default_datawriter_qos();
  apply_qos(QoS::graph_info(), qos);
  apply_type_hash(topic->get_type_name(), qos);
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
  info.gid = to_gid(context_.participant()->guid());
  for (const auto& [key, entities] : nodes_)
    info.nodes.push_back({key.first,
                          key.second,
                          {entities.readers.begin(), entities.readers.end()},
                          {entities.writers.begin(), entities.writers.end()}});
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
  topic_ = context_.acquire_topic("ros_discovery_info", participant_info_type());
  dds::DataReaderQos qos = context_.subscriber()->get_default_datareader_qos();
  // Unkeyed: one history for all participants; deep enough for every late joiner's latched sample.
  apply_qos(QoS::graph_info().keep_last(256), qos);
  apply_type_hash(topic_->get_type_name(), qos);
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
    for (const auto& node : info.nodes)
      for (const auto& w : node.writer_gids) writers[w] = node_fqn(node.node_namespace, node.node_name);
    std::lock_guard<std::mutex> lock(mutex_);
    writers_[info.gid] = std::move(writers);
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

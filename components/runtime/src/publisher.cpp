#include "alphanav/runtime/publisher.hpp"

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <thread>

#include "alphanav/runtime/context.hpp"
#include "alphanav/runtime/errors.hpp"
#include "alphanav/runtime/graph.hpp"
#include "alphanav/runtime/names.hpp"
#include "dds_wait.hpp"

namespace alphanav::runtime {
namespace dds = eprosima::fastdds::dds;

PublisherBase::PublisherBase(EndpointOwner owner, std::string topic_fqn, dds::TypeSupport type, const QoS& qos)
    : owner_(std::move(owner)), topic_(std::move(topic_fqn)) {
  dds_topic_ = owner_.context->acquire_topic(dds_topic_name(topic_), type);
  dds::DataWriterQos wqos = owner_.context->publisher()->get_default_datawriter_qos();
  apply_qos(qos, wqos);
  apply_type_hash(type.get_type_name(), wqos);
  writer_ = owner_.context->publisher()->create_datawriter(dds_topic_, wqos);
  if (writer_ == nullptr) {
    owner_.context->release_topic(dds_topic_);
    throw DdsError("cannot create a writer on " + topic_ + " (" + qos.describe() + ")");
  }
  gid_ = to_gid(writer_->guid());
  owner_.context->graph().add_writer(owner_.node_namespace, owner_.node_name, gid_);
}

PublisherBase::~PublisherBase() {
  owner_.context->graph().remove_writer(owner_.node_namespace, owner_.node_name, gid_);
  owner_.context->publisher()->delete_datawriter(writer_);
  owner_.context->release_topic(dds_topic_);
}

std::size_t PublisherBase::matched_count() const {
  dds::PublicationMatchedStatus status;
  writer_->get_publication_matched_status(status);
  return static_cast<std::size_t>(status.current_count);
}

std::size_t PublisherBase::matched_total() const {
  dds::PublicationMatchedStatus status;
  writer_->get_publication_matched_status(status);
  return static_cast<std::size_t>(status.total_count);
}

bool PublisherBase::wait_for_matched(std::size_t n, std::chrono::milliseconds timeout) const {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (matched_count() < n) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

bool PublisherBase::wait_for_all_acked(std::chrono::milliseconds timeout) const {
  return all_acknowledged(*writer_, timeout);
}

bool PublisherBase::write_sample(void* sample) {
  if (writer_->write(sample)) return true;
  // A reliable writer can time out waiting for a stuck reader; the data is
  // lost, but the node is not broken: say so (rate-limited) and go on.
  refused_log_.log(Logger(owner_.logger_name()), LogLevel::Warn, "refused",
                   "DDS refused a sample on " + topic_ + " (a reliable reader not keeping up?)");
  return false;
}

}  // namespace alphanav::runtime

#include "alphanav/runtime/subscription.hpp"

#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <thread>

#include "alphanav/runtime/context.hpp"
#include "alphanav/runtime/errors.hpp"
#include "alphanav/runtime/graph.hpp"
#include "alphanav/runtime/names.hpp"
#include "alphanav/runtime/strand.hpp"

namespace alphanav::runtime {
namespace dds = eprosima::fastdds::dds;

namespace {
// Samples taken per strand task: bounds how long one busy topic can hold the strand.
constexpr std::size_t kBatch = 32;
}  // namespace

SubscriptionBase::SubscriptionBase(EndpointOwner owner, std::string topic_fqn, dds::TypeSupport type, QoS qos)
    : owner_(std::move(owner)), topic_(std::move(topic_fqn)), type_(std::move(type)), qos_(qos) {}

void SubscriptionBase::init() {
  dds_topic_ = owner_.context->acquire_topic(dds_topic_name(topic_), type_);
  dds::DataReaderQos rqos = owner_.context->subscriber()->get_default_datareader_qos();
  apply_qos(qos_, rqos);
  apply_type_hash(type_.get_type_name(), rqos);
  reader_ = owner_.context->subscriber()->create_datareader(dds_topic_, rqos, this, dds::StatusMask::data_available());
  if (reader_ == nullptr) {
    owner_.context->release_topic(dds_topic_);
    dds_topic_ = nullptr;
    throw DdsError("cannot create a reader on " + topic_ + " (" + qos_.describe() + ")");
  }
  gid_ = to_gid(reader_->guid());
  owner_.context->graph().add_reader(owner_.node_namespace, owner_.node_name, gid_);
  // Samples that arrived before the listener was attached (transient local).
  if (reader_->get_unread_count() > 0) schedule();
}

SubscriptionBase::~SubscriptionBase() {
  if (reader_ == nullptr) return;
  reader_->set_listener(nullptr);
  owner_.context->graph().remove_reader(owner_.node_namespace, owner_.node_name, gid_);
  owner_.context->subscriber()->delete_datareader(reader_);
  owner_.context->release_topic(dds_topic_);
}

std::size_t SubscriptionBase::publisher_count() const {
  dds::SubscriptionMatchedStatus status;
  reader_->get_subscription_matched_status(status);
  return static_cast<std::size_t>(status.current_count);
}

bool SubscriptionBase::wait_for_matched(std::size_t n, std::chrono::milliseconds timeout) const {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (publisher_count() < n) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

void SubscriptionBase::on_data_available(dds::DataReader* /*reader*/) {
  schedule();
}

void SubscriptionBase::schedule() {
  if (pending_.exchange(true)) return;  // a task is already queued
  std::weak_ptr<SubscriptionBase> weak = weak_from_this();
  owner_.strand->post([weak] {
    auto self = weak.lock();
    if (!self) return;
    self->pending_.store(false);
    if (self->take_and_dispatch(kBatch) == kBatch) self->schedule();  // more may be waiting
  });
}

}  // namespace alphanav::runtime

#include "alphanav/runtime/context.hpp"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include <typeinfo>

#include "alphanav/runtime/errors.hpp"
#include "alphanav/runtime/graph.hpp"
#include "alphanav/runtime/logging.hpp"
#include "alphanav/runtime/serialized_subscription.hpp"

namespace alphanav::runtime {
namespace dds = eprosima::fastdds::dds;

namespace {
std::mutex default_mutex;
std::shared_ptr<Context> default_instance;
}  // namespace

Context::Context(ContextOptions options) : options_(std::move(options)) {
  for (const auto& w : options_.discovery.warnings) log_message(LogLevel::Warn, "alphanav.context", w);
  // Holding the factory keeps it alive until this context is gone, even when
  // the last context is a static destroyed after Fast DDS' own statics.
  factory_ = dds::DomainParticipantFactory::get_shared_instance();
  auto* factory = factory_.get();
  // Start from the factory default so FASTRTPS_DEFAULT_PROFILES_FILE applies.
  dds::DomainParticipantQos qos = factory->get_default_participant_qos();
  apply_discovery(options_.discovery, qos);
  // rmw_fastrtps: USER_DATA "enclave=<e>;" with its terminating NUL; name = enclave.
  const std::string user_data = "enclave=" + options_.enclave + ";";
  std::vector<eprosima::fastrtps::rtps::octet> bytes(user_data.begin(), user_data.end());
  bytes.push_back(0);
  qos.user_data().data_vec(bytes);
  qos.name(options_.enclave);
  qos.wire_protocol().builtin.readerHistoryMemoryPolicy =
      eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  qos.wire_protocol().builtin.writerHistoryMemoryPolicy =
      eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  topic_graph_ = std::make_unique<TopicGraph>();
  // Discovery callbacks do not depend on the mask; no status goes to it.
  participant_ =
      factory->create_participant(options_.discovery.domain_id, qos, topic_graph_.get(), dds::StatusMask::none());
  if (participant_ == nullptr)
    throw DdsError("cannot create the DDS participant on domain " + std::to_string(options_.discovery.domain_id) +
                   " (discovery range " + discovery_range_name(options_.discovery.range) + ")");
  publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    participant_->delete_contained_entities();
    factory->delete_participant(participant_);
    throw DdsError("cannot create the DDS publisher/subscriber");
  }
  topic_graph_->set_own_participant(to_gid(participant_->guid()));
  graph_ = std::make_unique<GraphPublisher>(*this);
  graph_cache_ = std::make_unique<GraphCache>(*this);
}

Context::~Context() {
  graph_cache_.reset();
  graph_.reset();
  if (participant_ != nullptr) {
    participant_->delete_contained_entities();
    factory_->delete_participant(participant_);
  }
}

std::shared_ptr<Context> Context::default_context() {
  std::lock_guard<std::mutex> lock(default_mutex);
  if (!default_instance) default_instance = std::make_shared<Context>();
  return default_instance;
}

void Context::reset_default_context() {
  std::lock_guard<std::mutex> lock(default_mutex);
  default_instance.reset();
}

dds::Topic* Context::acquire_topic(const std::string& dds_name, dds::TypeSupport type) {
  std::lock_guard<std::mutex> lock(topics_mutex_);
  auto it = topics_.find(dds_name);
  if (it != topics_.end()) {
    if (it->second.topic->get_type_name() != type.get_type_name())
      throw DdsError("topic " + dds_name + " already has type " + it->second.topic->get_type_name() +
                     " in this process; cannot use it with " + type.get_type_name());
    ++it->second.refs;
    return it->second.topic;
  }
  const dds::TypeSupport registered = participant_->find_type(type.get_type_name());
  if (registered.empty()) {
    if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK)
      throw DdsError("cannot register type " + type.get_type_name());
  } else if (const auto& have = *registered.get(), &want = *type.get(); typeid(have) != typeid(want)) {
    // One name, one type support per participant: a typed message and raw
    // bytes would read each other's samples. (Serialized endpoints of our
    // own types use the typed support, so only a type we do not have can
    // meet this, registered by hand.)
    throw DdsError("type " + type.get_type_name() + " is registered in this participant with another type support (" +
                   (typeid(have) == typeid(SerializedType) ? "serialized" : "typed") + "); topic " + dds_name +
                   " needs a context of its own");
  }
  dds::Topic* topic = participant_->create_topic(dds_name, type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) throw DdsError("cannot create topic " + dds_name + " (" + type.get_type_name() + ")");
  topics_[dds_name] = {topic, 1};
  return topic;
}

void Context::release_topic(dds::Topic* topic) {
  std::lock_guard<std::mutex> lock(topics_mutex_);
  for (auto it = topics_.begin(); it != topics_.end(); ++it) {
    if (it->second.topic != topic) continue;
    if (--it->second.refs == 0) {
      participant_->delete_topic(topic);
      topics_.erase(it);
    }
    return;
  }
}

}  // namespace alphanav::runtime

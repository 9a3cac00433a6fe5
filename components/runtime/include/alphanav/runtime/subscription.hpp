// A typed DDS reader on a ROS 2 topic. Samples are taken on the owning node's
// strand, so the callback never runs concurrently with the node's others.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <string>

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "alphanav/msgs/type_support.hpp"
#include "alphanav/runtime/endpoint_owner.hpp"
#include "alphanav/runtime/gid.hpp"
#include "alphanav/runtime/qos.hpp"

namespace alphanav::runtime {

/// What came with a sample besides the message (rclcpp's MessageInfo).
struct MessageInfo {
  Gid publisher{};             ///< the writer that sent it
  std::int64_t source_ns = 0;  ///< [ns] when the writer wrote it (DDS source timestamp; 0 if none)
};

class SubscriptionBase : public std::enable_shared_from_this<SubscriptionBase>,
                         private eprosima::fastdds::dds::DataReaderListener {
 public:
  SubscriptionBase(EndpointOwner owner, std::string topic_fqn, eprosima::fastdds::dds::TypeSupport type, QoS qos);
  ~SubscriptionBase() override;
  SubscriptionBase(const SubscriptionBase&) = delete;
  SubscriptionBase& operator=(const SubscriptionBase&) = delete;

  /// Creates the DDS reader; called by Node right after construction.
  void init();
  const std::string& topic() const { return topic_; }
  Gid gid() const { return gid_; }
  std::size_t publisher_count() const;
  bool wait_for_matched(std::size_t n, std::chrono::milliseconds timeout) const;

 protected:
  /// Takes up to `max` samples and dispatches them; returns how many it took.
  virtual std::size_t take_and_dispatch(std::size_t max) = 0;
  /// Takes up to `max` samples into `sample` (reused; of the reader's type),
  /// calling `deliver(info)` for each with data; returns how many it took.
  template <class Deliver>
  std::size_t take_each(void* sample, std::size_t max, Deliver&& deliver) {
    std::size_t taken = 0;
    eprosima::fastdds::dds::SampleInfo info;
    while (taken < max && reader_->take_next_sample(sample, &info) == ReturnCode_t::RETCODE_OK) {
      ++taken;
      if (!info.valid_data) continue;
      MessageInfo mi;
      mi.publisher = to_gid(info.sample_identity.writer_guid());
      mi.source_ns = info.source_timestamp.to_ns();
      deliver(mi);
    }
    return taken;
  }
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;

 private:
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;
  void schedule();
  EndpointOwner owner_;
  std::string topic_;
  eprosima::fastdds::dds::TypeSupport type_;
  QoS qos_;
  eprosima::fastdds::dds::Topic* dds_topic_ = nullptr;
  std::atomic<bool> pending_{false};
  Gid gid_{};
};

template <class M>
class Subscription : public SubscriptionBase {
 public:
  using Callback = std::function<void(const M&)>;
  using CallbackWithInfo = std::function<void(const M&, const MessageInfo&)>;
  Subscription(EndpointOwner owner, std::string topic_fqn, const QoS& qos, CallbackWithInfo callback)
      : SubscriptionBase(std::move(owner), std::move(topic_fqn),
                         eprosima::fastdds::dds::TypeSupport(new typename msgs::TypeSupport<M>::type()), qos),
        callback_(std::move(callback)) {}
  Subscription(EndpointOwner owner, std::string topic_fqn, const QoS& qos, Callback callback)
      : Subscription(std::move(owner), std::move(topic_fqn), qos,
                     CallbackWithInfo([cb = std::move(callback)](const M& m, const MessageInfo&) { cb(m); })) {}

 protected:
  std::size_t take_and_dispatch(std::size_t max) override {
    return take_each(&sample_, max, [this](const MessageInfo& mi) { callback_(sample_, mi); });
  }

 private:
  CallbackWithInfo callback_;
  M sample_;  // reused: no per-sample allocation beyond what the message needs
};

}  // namespace alphanav::runtime

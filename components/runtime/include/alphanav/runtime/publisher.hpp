// A typed DDS writer on a ROS 2 topic (DDS name rt/<topic>).
#pragma once

#include <chrono>
#include <string>

#include <fastdds/dds/topic/TypeSupport.hpp>

#include "alphanav/msgs/type_support.hpp"
#include "alphanav/runtime/endpoint_owner.hpp"
#include "alphanav/runtime/gid.hpp"
#include "alphanav/runtime/logging.hpp"
#include "alphanav/runtime/qos.hpp"

namespace eprosima::fastdds::dds {
class DataWriter;
class Topic;
}  // namespace eprosima::fastdds::dds

namespace alphanav::runtime {

class PublisherBase {
 public:
  PublisherBase(EndpointOwner owner, std::string topic_fqn, eprosima::fastdds::dds::TypeSupport type, const QoS& qos);
  virtual ~PublisherBase();
  PublisherBase(const PublisherBase&) = delete;
  PublisherBase& operator=(const PublisherBase&) = delete;

  /// ROS topic name (absolute, after remapping).
  const std::string& topic() const { return topic_; }
  Gid gid() const { return gid_; }
  std::size_t matched_count() const;
  /// Readers ever matched (DDS' total_count): grows when one joins, even if
  /// another left since.
  std::size_t matched_total() const;
  /// Waits until at least `n` readers matched; false on timeout.
  bool wait_for_matched(std::size_t n, std::chrono::milliseconds timeout) const;
  /// Waits until every matched reliable reader acknowledged every sample written
  /// (rclcpp's wait_for_all_acked); false on timeout. Best-effort readers never ack.
  bool wait_for_all_acked(std::chrono::milliseconds timeout) const;

 protected:
  /// Throws DdsError naming the topic when DDS refuses the sample.
  bool write_sample(void* sample);

 private:
  EndpointOwner owner_;
  ThrottledLog refused_log_{std::chrono::seconds(5)};
  std::string topic_;
  eprosima::fastdds::dds::Topic* dds_topic_ = nullptr;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  Gid gid_{};
};

template <class M>
class Publisher : public PublisherBase {
 public:
  Publisher(EndpointOwner owner, std::string topic_fqn, const QoS& qos)
      : PublisherBase(std::move(owner), std::move(topic_fqn),
                      eprosima::fastdds::dds::TypeSupport(new typename msgs::TypeSupport<M>::type()), qos) {}
  /// False (and a rate-limited warning) when DDS did not take the sample.
  bool publish(const M& message) { return write_sample(const_cast<M*>(&message)); }
};

}  // namespace alphanav::runtime

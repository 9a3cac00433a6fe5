// ROS 2 services over DDS, correlated exactly as rmw_fastrtps does:
//  - the client writes a request on rq/<name>Request with
//    related_sample_identity.writer_guid = its reply reader's GUID;
//  - the server replies on rr/<name>Reply with related_sample_identity =
//    {that GUID, the request's sequence number}, after its reply writer has
//    matched that reader;
//  - the client accepts replies naming its reply reader or request writer.
// So `ros2 service call` works against our Service, and our Client against a
// ROS 2 (rmw_fastrtps) server.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>

#include <fastdds/rtps/common/Guid.h>
#include <fastdds/rtps/common/SampleIdentity.h>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "alphanav/msgs/type_support.hpp"
#include "alphanav/runtime/endpoint_owner.hpp"
#include "alphanav/runtime/errors.hpp"
#include "alphanav/runtime/gid.hpp"

namespace eprosima::fastdds::dds {
class DataWriter;
class Topic;
}  // namespace eprosima::fastdds::dds

namespace alphanav::runtime {

/// The DDS endpoints of one side of a service, shared by server and client.
class ServiceEndpoints {
 public:
  /// Creates `writer_topic` writer and `reader_topic` reader with the services QoS.
  ServiceEndpoints(EndpointOwner owner, const std::string& service_fqn, const std::string& writer_topic,
                   eprosima::fastdds::dds::TypeSupport writer_type, const std::string& reader_topic,
                   eprosima::fastdds::dds::TypeSupport reader_type,
                   eprosima::fastdds::dds::DataReaderListener* reader_listener,
                   eprosima::fastdds::dds::DataWriterListener* writer_listener);
  ~ServiceEndpoints();
  ServiceEndpoints(const ServiceEndpoints&) = delete;
  ServiceEndpoints& operator=(const ServiceEndpoints&) = delete;

  eprosima::fastdds::dds::DataWriter* writer() const { return writer_; }
  eprosima::fastdds::dds::DataReader* reader() const { return reader_; }
  std::size_t writer_matched() const;
  std::size_t reader_matched() const;
  const EndpointOwner& owner() const { return owner_; }

 private:
  EndpointOwner owner_;
  eprosima::fastdds::dds::Topic* writer_topic_ = nullptr;
  eprosima::fastdds::dds::Topic* reader_topic_ = nullptr;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

// ---------------------------------------------------------------- server

class ServiceBase : public std::enable_shared_from_this<ServiceBase>,
                    private eprosima::fastdds::dds::DataReaderListener,
                    private eprosima::fastdds::dds::DataWriterListener {
 public:
  ServiceBase(EndpointOwner owner, std::string service_fqn, eprosima::fastdds::dds::TypeSupport request_type,
              eprosima::fastdds::dds::TypeSupport response_type);
  ~ServiceBase() override;
  void init();
  const std::string& name() const { return name_; }
  std::size_t clients_matched() const;

 protected:
  /// Takes one request into the derived class' buffer; false when none is left.
  virtual bool take_request(eprosima::fastdds::dds::SampleInfo& info) = 0;
  /// Runs the handler on the taken request and returns the response to send.
  virtual void* handle_request() = 0;
  eprosima::fastdds::dds::DataReader* request_reader() const { return endpoints_->reader(); }

 private:
  void on_data_available(eprosima::fastdds::dds::DataReader*) override;
  void on_publication_matched(eprosima::fastdds::dds::DataWriter*,
                              const eprosima::fastdds::dds::PublicationMatchedStatus& info) override;
  void process_requests();
  bool wait_for_reader(const eprosima::fastrtps::rtps::GUID_t& reader, std::chrono::milliseconds timeout);

  EndpointOwner owner_;
  std::string name_;
  eprosima::fastdds::dds::TypeSupport request_type_, response_type_;
  std::unique_ptr<ServiceEndpoints> endpoints_;
  std::atomic<bool> pending_{false};
  std::mutex matched_mutex_;
  std::condition_variable matched_cv_;
  std::set<eprosima::fastrtps::rtps::GUID_t> matched_readers_;
};

template <class S>
class Service : public ServiceBase {
 public:
  using Request = typename S::Request;
  using Response = typename S::Response;
  using Handler = std::function<void(const Request&, Response&)>;

  Service(EndpointOwner owner, std::string service_fqn, Handler handler)
      : ServiceBase(std::move(owner), std::move(service_fqn),
                    eprosima::fastdds::dds::TypeSupport(new typename msgs::TypeSupport<Request>::type()),
                    eprosima::fastdds::dds::TypeSupport(new typename msgs::TypeSupport<Response>::type())),
        handler_(std::move(handler)) {}

 protected:
  bool take_request(eprosima::fastdds::dds::SampleInfo& info) override {
    return request_reader()->take_next_sample(&request_, &info) == ReturnCode_t::RETCODE_OK;
  }
  void* handle_request() override {
    response_ = Response();
    handler_(request_, response_);
    return &response_;
  }

 private:
  Handler handler_;
  Request request_;
  Response response_;
};

// ---------------------------------------------------------------- client

class ClientBase : public std::enable_shared_from_this<ClientBase>, private eprosima::fastdds::dds::DataReaderListener {
 public:
  ClientBase(EndpointOwner owner, std::string service_fqn, eprosima::fastdds::dds::TypeSupport request_type,
             eprosima::fastdds::dds::TypeSupport response_type);
  ~ClientBase() override;
  void init();
  const std::string& name() const { return name_; }
  /// True once a server's request reader and reply writer both matched.
  bool service_is_ready() const;
  bool wait_for_service(std::chrono::milliseconds timeout) const;

 protected:
  /// Sends `request`, waits for the reply and moves it into `response` via
  /// `take_reply`. Throws ServiceUnavailable / ServiceTimeout.
  void call_raw(void* request, std::chrono::milliseconds timeout,
                const std::function<void(std::shared_ptr<void>)>& deliver);
  /// Takes one reply sample; returns it (type-erased) or nullptr when none is left.
  virtual std::shared_ptr<void> take_reply(eprosima::fastdds::dds::SampleInfo& info) = 0;
  eprosima::fastdds::dds::DataReader* reply_reader() const { return endpoints_->reader(); }

 private:
  void on_data_available(eprosima::fastdds::dds::DataReader*) override;
  struct Pending {
    std::shared_ptr<void> reply;
    bool done = false;
  };
  EndpointOwner owner_;
  std::string name_;
  eprosima::fastdds::dds::TypeSupport request_type_, response_type_;
  std::unique_ptr<ServiceEndpoints> endpoints_;
  eprosima::fastrtps::rtps::GUID_t reader_guid_, writer_guid_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::map<std::int64_t, Pending> pending_;
};

template <class S>
class Client : public ClientBase {
 public:
  using Request = typename S::Request;
  using Response = typename S::Response;

  Client(EndpointOwner owner, std::string service_fqn)
      : ClientBase(std::move(owner), std::move(service_fqn),
                   eprosima::fastdds::dds::TypeSupport(new typename msgs::TypeSupport<Request>::type()),
                   eprosima::fastdds::dds::TypeSupport(new typename msgs::TypeSupport<Response>::type())) {}

  /// Blocking call; safe from a node callback (replies do not need the strand).
  /// The timeout covers waiting for a server and for the reply.
  Response call(const Request& request, std::chrono::milliseconds timeout) {
    Response out;
    call_raw(const_cast<Request*>(&request), timeout,
             [&out](std::shared_ptr<void> reply) { out = std::move(*std::static_pointer_cast<Response>(reply)); });
    return out;
  }

 protected:
  std::shared_ptr<void> take_reply(eprosima::fastdds::dds::SampleInfo& info) override {
    auto reply = std::make_shared<Response>();
    if (reply_reader()->take_next_sample(reply.get(), &info) != ReturnCode_t::RETCODE_OK) return nullptr;
    return reply;
  }
};

/// (high << 32) | low, as rmw_fastrtps reports sequence numbers.
std::int64_t sequence_to_int(const eprosima::fastrtps::rtps::SequenceNumber_t& sn);

}  // namespace alphanav::runtime

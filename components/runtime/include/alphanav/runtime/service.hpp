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

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>

#include <fastdds/rtps/common/Guid.h>
#include <fastdds/rtps/common/SampleIdentity.h>
#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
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

/// The server side. Requests are served one per strand task, so the node's
/// other callbacks (a costmap arriving) take turns with a stream of requests
/// instead of waiting for it to end. A reply goes out as soon as the client's
/// reply reader has matched the reply writer (rmw_fastrtps' rule: before that
/// the reply would be lost); until then it is held, without holding up the
/// node, for at most reply_match_timeout(), and then dropped with one warning
/// (the client left, or never had a reply reader).
class ServiceBase : public std::enable_shared_from_this<ServiceBase>,
                    private eprosima::fastdds::dds::DataReaderListener,
                    private eprosima::fastdds::dds::DataWriterListener {
 public:
  /// How long [wall] a reply waits for its client's reply reader to match, by default.
  static constexpr std::chrono::milliseconds kReplyMatchTimeout{1000};
  /// Replies held at most (the oldest are dropped beyond): bounds the memory a
  /// flood of requests from clients without a reply reader can take.
  static constexpr std::size_t kMaxHeldReplies = 256;

  ServiceBase(EndpointOwner owner, std::string service_fqn, eprosima::fastdds::dds::TypeSupport request_type,
              eprosima::fastdds::dds::TypeSupport response_type);
  ~ServiceBase() override;
  void init();
  const std::string& name() const { return name_; }
  std::size_t clients_matched() const;
  /// Replies waiting for their client's reply reader to match (tests, diagnostics).
  std::size_t held_replies() const;
  /// How long [wall] the replies handled from now on wait for their reader.
  void set_reply_match_timeout(std::chrono::milliseconds timeout) { reply_match_timeout_ms_.store(timeout.count()); }
  std::chrono::milliseconds reply_match_timeout() const {
    return std::chrono::milliseconds(reply_match_timeout_ms_.load());
  }
  /// Serves the requests that have arrived and wait for their strand task,
  /// now, from the strand task running (an action's long execute reads the
  /// cancels sent meanwhile). When none arrived: one take from an empty reader.
  void serve_arrived();
  /// A reply to a request answered later (on the node's strand): sent as
  /// handle_request()'s are, held while the client's reply reader has not matched.
  void send_reply(std::shared_ptr<void> response, const eprosima::fastrtps::rtps::SampleIdentity& reply_to);

 protected:
  /// Takes one request into the derived class' buffer; false when none is left.
  virtual bool take_request(eprosima::fastdds::dds::SampleInfo& info) = 0;
  /// Runs the handler on the taken request and returns the response to send,
  /// or nullptr when the derived class answers later with send_reply()
  /// (reply_to() names the request until then).
  virtual void* handle_request() = 0;
  /// Who the request handle_request() is running for.
  const eprosima::fastrtps::rtps::SampleIdentity& reply_to() const { return reply_to_; }
  /// A copy of the last response, for a reply that has to wait.
  virtual std::shared_ptr<void> copy_response() const = 0;
  eprosima::fastdds::dds::DataReader* request_reader() const { return endpoints_->reader(); }

 private:
  struct HeldReply {
    eprosima::fastrtps::rtps::SampleIdentity reply_to;
    std::shared_ptr<void> response;
    std::chrono::steady_clock::time_point deadline;
  };
  void on_data_available(eprosima::fastdds::dds::DataReader*) override;
  void on_publication_matched(eprosima::fastdds::dds::DataWriter*,
                              const eprosima::fastdds::dds::PublicationMatchedStatus& info) override;
  void schedule();
  // One request, on the strand; true when one was taken.
  bool serve_one();
  bool reader_matched(const eprosima::fastrtps::rtps::GUID_t& reader) const;
  // Sends `response` now, or holds it (copied by `copy`) until the reader matches.
  void deliver(void* response, const std::function<std::shared_ptr<void>()>& copy,
               const eprosima::fastrtps::rtps::SampleIdentity& reply_to);
  void write_reply(void* response, const eprosima::fastrtps::rtps::SampleIdentity& reply_to);
  // On the strand: sends the held replies whose reader matched, drops the expired.
  void flush_held();

  EndpointOwner owner_;
  std::string name_;
  eprosima::fastdds::dds::TypeSupport request_type_, response_type_;
  std::unique_ptr<ServiceEndpoints> endpoints_;
  std::atomic<bool> pending_{false};
  mutable std::mutex matched_mutex_;
  std::set<eprosima::fastrtps::rtps::GUID_t> matched_readers_;
  std::deque<HeldReply> held_;  // on the strand only, oldest first
  std::atomic<std::size_t> held_count_{0};
  std::atomic<std::int64_t> reply_match_timeout_ms_{kReplyMatchTimeout.count()};
  int held_timer_ = 0;                                 // the strand timer that expires held replies while there are any
  eprosima::fastrtps::rtps::SampleIdentity reply_to_;  // of the request being handled
};

/// What a service of type S shares, answered now or later: the types and
/// the request buffer.
template <class S>
class TypedService : public ServiceBase {
 public:
  using Request = typename S::Request;
  using Response = typename S::Response;

 protected:
  TypedService(EndpointOwner owner, std::string service_fqn)
      : ServiceBase(std::move(owner), std::move(service_fqn),
                    eprosima::fastdds::dds::TypeSupport(new typename msgs::TypeSupport<Request>::type()),
                    eprosima::fastdds::dds::TypeSupport(new typename msgs::TypeSupport<Response>::type())) {}
  bool take_request(eprosima::fastdds::dds::SampleInfo& info) override {
    return request_reader()->take_next_sample(&request_, &info) == ReturnCode_t::RETCODE_OK;
  }
  Request request_;
};

template <class S>
class Service : public TypedService<S> {
 public:
  using Request = typename S::Request;
  using Response = typename S::Response;
  using Handler = std::function<void(const Request&, Response&)>;

  Service(EndpointOwner owner, std::string service_fqn, Handler handler)
      : TypedService<S>(std::move(owner), std::move(service_fqn)), handler_(std::move(handler)) {}

 protected:
  void* handle_request() override {
    response_ = Response();
    handler_(this->request_, response_);
    return &response_;
  }
  std::shared_ptr<void> copy_response() const override { return std::make_shared<Response>(response_); }

 private:
  Handler handler_;
  Response response_;
};

/// A service whose handler may answer later: it gets a Responder to call
/// once, now or from a later callback on the node's strand (rclcpp_action's
/// get_result, which waits for the goal to end). A Responder dropped uncalled
/// sends nothing.
template <class S>
class DeferredService : public TypedService<S> {
 public:
  using Request = typename S::Request;
  using Response = typename S::Response;
  /// Move-only: one request, one reply.
  class Responder {
   public:
    Responder() = default;
    Responder(Responder&&) noexcept = default;
    Responder& operator=(Responder&&) noexcept = default;
    Responder(const Responder&) = delete;
    Responder& operator=(const Responder&) = delete;
    /// Sends `response` (on the node's strand); a second call sends nothing.
    void operator()(const Response& response) {
      if (auto s = service_.lock()) s->send_reply(std::make_shared<Response>(response), to_);
      service_.reset();
    }

   private:
    friend class DeferredService;
    Responder(std::weak_ptr<ServiceBase> s, eprosima::fastrtps::rtps::SampleIdentity to)
        : service_(std::move(s)), to_(to) {}
    std::weak_ptr<ServiceBase> service_;
    eprosima::fastrtps::rtps::SampleIdentity to_;
  };
  using Handler = std::function<void(const Request&, Responder)>;

  DeferredService(EndpointOwner owner, std::string service_fqn, Handler handler)
      : TypedService<S>(std::move(owner), std::move(service_fqn)), handler_(std::move(handler)) {}

 protected:
  void* handle_request() override {
    handler_(this->request_, Responder(this->weak_from_this(), this->reply_to()));
    return nullptr;
  }
  std::shared_ptr<void> copy_response() const override { return nullptr; }

 private:
  Handler handler_;
};

// ---------------------------------------------------------------- client

/// How a service call ended.
enum class CallStatus {
  kOk,           ///< the reply arrived
  kTimeout,      ///< sent, but no reply within the timeout
  kUnavailable,  ///< no server matched within the timeout: never sent
  kServerGone,   ///< sent, then every server went away before replying
  kShutdown,     ///< the node stopped (only blocking and future callers see it)
  kDdsError,     ///< DDS refused to send the request until the timeout
};
const char* to_string(CallStatus status);

/// What an asynchronous call hands its callback.
template <class Response>
struct CallResult {
  CallStatus status = CallStatus::kOk;
  std::string message;  ///< what went wrong, naming the service; empty when ok
  Response response;    ///< the reply when ok()
  bool ok() const { return status == CallStatus::kOk; }
};

/// Throws the typed error for a failed call: ServiceTimeout, ServiceUnavailable
/// (also when the server went away), ServiceCancelled or DdsError.
[[noreturn]] void throw_call_error(CallStatus status, const std::string& message);

class ClientBase : public std::enable_shared_from_this<ClientBase>,
                   private eprosima::fastdds::dds::DataReaderListener,
                   private eprosima::fastdds::dds::DataWriterListener {
 public:
  using RequestId = std::uint64_t;
  ClientBase(EndpointOwner owner, std::string service_fqn, eprosima::fastdds::dds::TypeSupport request_type,
             eprosima::fastdds::dds::TypeSupport response_type);
  ~ClientBase() override;
  void init();
  const std::string& name() const { return name_; }
  /// True once a server's request reader and reply writer both matched.
  bool service_is_ready() const;
  bool wait_for_service(std::chrono::milliseconds timeout) const;
  /// Forgets an asynchronous call: its callback does not run after this
  /// returns (called from the node's callbacks). False when it already ended.
  bool cancel(RequestId id);
  /// Asynchronous calls not yet ended (or whose callback is queued).
  std::size_t pending_requests() const;
  /// True once every request sent so far has been acknowledged by the matched
  /// servers' request readers, within `timeout` [wall]: the server's handling
  /// of them is then queued on its strand (tests order requests by it).
  bool wait_for_requests_acked(std::chrono::milliseconds timeout) const;
  /// The node stopped: asynchronous calls are dropped without their callbacks,
  /// blocking calls end with kShutdown, and new calls are refused. Node::stop()
  /// calls it.
  void shutdown();

 protected:
  using Completion = std::function<void(CallStatus, const std::string&, std::shared_ptr<void>)>;
  /// Sends `request`, waits for the reply and moves it into `response` via
  /// `take_reply`. Throws ServiceUnavailable / ServiceTimeout / ServiceCancelled.
  void call_raw(void* request, std::chrono::milliseconds timeout,
                const std::function<void(std::shared_ptr<void>)>& deliver);
  /// Queues `request` (sent now, or as soon as a server matches) and returns
  /// at once; `done` runs on the node's strand. After shutdown() it returns 0
  /// and drops `done` unrun.
  RequestId send_async(std::shared_ptr<void> request, std::chrono::duration<double> timeout, Completion done);
  /// Takes one reply sample; returns it (type-erased) or nullptr when none is left.
  virtual std::shared_ptr<void> take_reply(eprosima::fastdds::dds::SampleInfo& info) = 0;
  eprosima::fastdds::dds::DataReader* reply_reader() const { return endpoints_->reader(); }

 private:
  // DDS listener threads: they never run a callback, they post to the strand.
  void on_data_available(eprosima::fastdds::dds::DataReader*) override;
  void on_subscription_matched(eprosima::fastdds::dds::DataReader*,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus& info) override;
  void on_publication_matched(eprosima::fastdds::dds::DataWriter*,
                              const eprosima::fastdds::dds::PublicationMatchedStatus& info) override;
  void matched_changed(int current_count, int change);
  // On the strand.
  void send_waiting();
  void finish(RequestId id);
  void expire(RequestId id);
  void fail_sent_before(std::uint64_t epoch);

  /// One asynchronous call.
  struct AsyncCall {
    std::shared_ptr<void> request;  // held until sent
    bool sent = false;
    bool refused = false;  // DDS refused the write: still waiting to be sent
    std::int64_t sequence = 0;
    std::uint64_t epoch = 0;  // servers_gone_ when sent
    bool replied = false;
    std::shared_ptr<void> reply;
    int deadline_timer = 0;
    std::chrono::duration<double> timeout{};  // [s] node time, for messages
    Completion done;
  };
  /// One blocking call.
  struct Pending {
    std::shared_ptr<void> reply;
    bool done = false;
  };
  // Writes call `c` (the caller holds mutex_); false when DDS refused.
  bool write_locked(RequestId id, AsyncCall& c);

  EndpointOwner owner_;
  std::string name_;
  eprosima::fastdds::dds::TypeSupport request_type_, response_type_;
  std::unique_ptr<ServiceEndpoints> endpoints_;
  eprosima::fastrtps::rtps::GUID_t reader_guid_, writer_guid_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  bool shut_down_ = false;
  std::map<std::int64_t, Pending> pending_;  // blocking calls by sequence number
  std::map<RequestId, AsyncCall> calls_;
  std::map<std::int64_t, RequestId> by_sequence_;
  RequestId next_id_ = 1;
  std::atomic<std::uint64_t> servers_gone_{0};  // times the last server went away
  std::atomic<bool> initialized_{false};
};

template <class S>
class Client : public ClientBase {
 public:
  using Request = typename S::Request;
  using Response = typename S::Response;
  using Result = CallResult<Response>;
  using Callback = std::function<void(Result&&)>;

  Client(EndpointOwner owner, std::string service_fqn)
      : ClientBase(std::move(owner), std::move(service_fqn),
                   eprosima::fastdds::dds::TypeSupport(new typename msgs::TypeSupport<Request>::type()),
                   eprosima::fastdds::dds::TypeSupport(new typename msgs::TypeSupport<Response>::type())) {}

  /// Sends `request` without blocking: now, or as soon as a server matches.
  /// `callback` runs once on the node's strand with the reply or the failure:
  /// kUnavailable (no server within `timeout`), kTimeout (no reply within
  /// `timeout` of node time since this call), kServerGone, kDdsError. It does
  /// not run after cancel(id) or after the node stopped; a call made once the
  /// node is stopping returns 0 and its callback never runs.
  RequestId async_send_request(const Request& request, std::chrono::duration<double> timeout, Callback callback) {
    return send_async(
        std::make_shared<Request>(request), timeout,
        [cb = std::move(callback)](CallStatus status, const std::string& message, std::shared_ptr<void> reply) {
          Result r;
          r.status = status;
          r.message = message;
          if (reply) r.response = std::move(*std::static_pointer_cast<Response>(reply));
          cb(std::move(r));
        });
  }

  /// The same as a future, for code outside the node's callbacks (the
  /// result is set on the strand: waiting for it on the strand never ends).
  /// get() throws the failure as ServiceTimeout / ServiceUnavailable /
  /// ServiceCancelled (the node stopped first) / DdsError.
  std::future<Response> async_send_request(const Request& request, std::chrono::duration<double> timeout) {
    auto promise = std::make_shared<std::promise<Response>>();
    auto future = promise->get_future();
    auto state = std::make_shared<FutureState>(promise);
    send_async(std::make_shared<Request>(request), timeout,
               [state](CallStatus status, const std::string& message, std::shared_ptr<void> reply) {
                 state->set(status, message, std::move(reply));
               });
    return future;
  }

  /// Blocking call; safe from a node callback (replies do not need the strand).
  /// The timeout [wall] covers waiting for a server and for the reply.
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

 private:
  // A promise that is always satisfied: by the call, or (when the node
  // stops and the completion is dropped unrun) with ServiceCancelled.
  struct FutureState {
    explicit FutureState(std::shared_ptr<std::promise<Response>> p) : promise(std::move(p)) {}
    ~FutureState() {
      if (!set_) set(CallStatus::kShutdown, "the node stopped before the call ended", nullptr);
    }
    void set(CallStatus status, const std::string& message, std::shared_ptr<void> reply) {
      set_ = true;
      if (status == CallStatus::kOk) {
        promise->set_value(std::move(*std::static_pointer_cast<Response>(reply)));
        return;
      }
      try {
        throw_call_error(status, message);
      } catch (...) {
        promise->set_exception(std::current_exception());
      }
    }
    std::shared_ptr<std::promise<Response>> promise;
    bool set_ = false;
  };
};

/// (high << 32) | low, as rmw_fastrtps reports sequence numbers.
std::int64_t sequence_to_int(const eprosima::fastrtps::rtps::SequenceNumber_t& sn);

}  // namespace alphanav::runtime

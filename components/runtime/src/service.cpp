#include "alphanav/runtime/service.hpp"

#include <algorithm>

#include <fastdds/rtps/common/InstanceHandle.h>
#include <fastdds/rtps/common/WriteParams.h>
#include <cmath>
#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <thread>
#include <vector>

#include "alphanav/runtime/clock.hpp"
#include "alphanav/runtime/context.hpp"
#include "alphanav/runtime/graph.hpp"
#include "alphanav/runtime/logging.hpp"
#include "alphanav/runtime/names.hpp"
#include "alphanav/runtime/qos.hpp"
#include "alphanav/runtime/strand.hpp"
#include "dds_wait.hpp"

namespace alphanav::runtime {
namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

constexpr std::size_t kServiceHistoryDepth = 1000;

std::int64_t sequence_to_int(const rtps::SequenceNumber_t& sn) {
  return (static_cast<std::int64_t>(sn.high) << 32) | static_cast<std::int64_t>(sn.low);
}

// ------------------------------------------------------------ endpoints

ServiceEndpoints::ServiceEndpoints(EndpointOwner owner, const std::string& service_fqn, const std::string& writer_topic,
                                   dds::TypeSupport writer_type, const std::string& reader_topic,
                                   dds::TypeSupport reader_type, dds::DataReaderListener* reader_listener,
                                   dds::DataWriterListener* writer_listener)
    : owner_(std::move(owner)) {
  Context& ctx = *owner_.context;
  writer_topic_ = ctx.acquire_topic(writer_topic, writer_type);
  reader_topic_ = ctx.acquire_topic(reader_topic, reader_type);
  // The profile is ROS 2's (reliable, volatile, keep last 10), but the depth is
  // not: rmw_fastrtps takes every request and reply out of the DDS history into
  // its own unbounded list as it arrives, while here they wait in the history
  // for the strand. With depth 10, a server that four clients each keep ten
  // requests in front of loses the oldest ones (bench flood: 6 % unanswered);
  // a reply kept until acknowledged by a slow client, the same. The depth is
  // no part of matching, so peers see no difference.
  QoS profile = QoS::services();
  profile.depth = kServiceHistoryDepth;
  dds::DataWriterQos wqos = ctx.publisher()->get_default_datawriter_qos();
  apply_qos(profile, wqos);
  apply_type_hash(writer_type.get_type_name(), wqos);  // a request's or a reply's type: S_Request / S_Response
  dds::DataReaderQos rqos = ctx.subscriber()->get_default_datareader_qos();
  apply_qos(profile, rqos);
  apply_type_hash(reader_type.get_type_name(), rqos);
  writer_ = ctx.publisher()->create_datawriter(
      writer_topic_, wqos, writer_listener,
      writer_listener ? dds::StatusMask::publication_matched() : dds::StatusMask::none());
  reader_ =
      ctx.subscriber()->create_datareader(reader_topic_, rqos, reader_listener,
                                          dds::StatusMask::data_available() << dds::StatusMask::subscription_matched());
  if (writer_ == nullptr || reader_ == nullptr) {
    if (writer_) ctx.publisher()->delete_datawriter(writer_);
    if (reader_) ctx.subscriber()->delete_datareader(reader_);
    ctx.release_topic(writer_topic_);
    ctx.release_topic(reader_topic_);
    throw DdsError("cannot create the DDS endpoints of service " + service_fqn);
  }
  ctx.graph().add_writer(owner_.node_namespace, owner_.node_name, to_gid(writer_->guid()));
  ctx.graph().add_reader(owner_.node_namespace, owner_.node_name, to_gid(reader_->guid()));
}

ServiceEndpoints::~ServiceEndpoints() {
  Context& ctx = *owner_.context;
  reader_->set_listener(nullptr);
  writer_->set_listener(nullptr);
  ctx.graph().remove_writer(owner_.node_namespace, owner_.node_name, to_gid(writer_->guid()));
  ctx.graph().remove_reader(owner_.node_namespace, owner_.node_name, to_gid(reader_->guid()));
  ctx.subscriber()->delete_datareader(reader_);
  ctx.publisher()->delete_datawriter(writer_);
  ctx.release_topic(reader_topic_);
  ctx.release_topic(writer_topic_);
}

std::size_t ServiceEndpoints::writer_matched() const {
  dds::PublicationMatchedStatus status;
  writer_->get_publication_matched_status(status);
  return static_cast<std::size_t>(status.current_count);
}

std::size_t ServiceEndpoints::reader_matched() const {
  dds::SubscriptionMatchedStatus status;
  reader_->get_subscription_matched_status(status);
  return static_cast<std::size_t>(status.current_count);
}

// ------------------------------------------------------------ server

ServiceBase::ServiceBase(EndpointOwner owner, std::string service_fqn, dds::TypeSupport request_type,
                         dds::TypeSupport response_type)
    : owner_(std::move(owner)),
      name_(std::move(service_fqn)),
      request_type_(std::move(request_type)),
      response_type_(std::move(response_type)) {}

void ServiceBase::init() {
  endpoints_ = std::make_unique<ServiceEndpoints>(
      owner_, name_, dds_reply_topic(name_), response_type_, dds_request_topic(name_), request_type_,
      static_cast<dds::DataReaderListener*>(this), static_cast<dds::DataWriterListener*>(this));
  if (endpoints_->reader()->get_unread_count() > 0) on_data_available(endpoints_->reader());
}

ServiceBase::~ServiceBase() {
  if (held_timer_ != 0) owner_.strand->cancel_timer(held_timer_);
  endpoints_.reset();
}

std::size_t ServiceBase::clients_matched() const {
  return endpoints_ ? endpoints_->reader_matched() : 0;
}

std::size_t ServiceBase::held_replies() const {
  return held_count_.load();
}

void ServiceBase::on_publication_matched(dds::DataWriter*, const dds::PublicationMatchedStatus& info) {
  rtps::GUID_t guid;
  rtps::iHandle2GUID(guid, info.last_subscription_handle);
  {
    std::lock_guard<std::mutex> lock(matched_mutex_);
    if (info.current_count_change > 0) {
      matched_readers_.insert(guid);
    } else if (info.current_count_change < 0) {
      matched_readers_.erase(guid);
    }
  }
  if (info.current_count_change > 0 && held_count_.load() > 0) {
    std::weak_ptr<ServiceBase> weak = weak_from_this();
    owner_.strand->post([weak] {
      if (auto self = weak.lock()) self->flush_held();
    });
  }
}

bool ServiceBase::reader_matched(const rtps::GUID_t& reader) const {
  std::lock_guard<std::mutex> lock(matched_mutex_);
  return matched_readers_.count(reader) != 0;
}

void ServiceBase::on_data_available(dds::DataReader*) {
  schedule();
}

void ServiceBase::schedule() {
  if (pending_.exchange(true)) return;  // a task is already queued
  std::weak_ptr<ServiceBase> weak = weak_from_this();
  owner_.strand->post([weak] {
    auto self = weak.lock();
    if (!self) return;
    self->pending_.store(false);
    // One request per task: whatever was queued meanwhile (a costmap, a timer)
    // runs before the next request, so a stream of requests starves nothing.
    if (self->serve_one()) self->schedule();
  });
}

void ServiceBase::serve_arrived() {
  // From the reader, not by the listener's flag: a request the client saw
  // acknowledged is in the reader, though its listener may not have run yet.
  // The listener's queued task then finds the reader empty and ends.
  while (serve_one()) {
  }
}

bool ServiceBase::serve_one() {
  dds::SampleInfo info;
  do {
    if (!take_request(info)) return false;
  } while (!info.valid_data);
  rtps::SampleIdentity reply_to = info.sample_identity;
  if (info.related_sample_identity.writer_guid() != rtps::GUID_t::unknown())
    reply_to.writer_guid(info.related_sample_identity.writer_guid());
  reply_to_ = reply_to;
  void* response = handle_request();
  if (response != nullptr)
    deliver(
        response, [this] { return copy_response(); }, reply_to);
  return true;
}

void ServiceBase::send_reply(std::shared_ptr<void> response, const rtps::SampleIdentity& reply_to) {
  deliver(
      response.get(), [response] { return response; }, reply_to);
}

void ServiceBase::deliver(void* response, const std::function<std::shared_ptr<void>()>& copy,
                          const rtps::SampleIdentity& reply_to) {
  // rmw_fastrtps names the client's reply reader (an entity of kind reader):
  // a reply written before that reader matched would be lost, so it waits,
  // as do the later replies to the same reader (they stay in order).
  constexpr std::uint8_t kEntityIsReader = 0x04;
  const rtps::GUID_t& reader = reply_to.writer_guid();
  const bool names_reader = (reader.entityId.value[3] & kEntityIsReader) != 0;
  const bool waiting_before =
      std::any_of(held_.begin(), held_.end(), [&](const HeldReply& h) { return h.reply_to.writer_guid() == reader; });
  if (!names_reader || (!waiting_before && reader_matched(reader))) {
    write_reply(response, reply_to);
    return;
  }
  if (held_.size() >= kMaxHeldReplies) {
    log_message(LogLevel::Warn, owner_.logger_name(),
                "service " + name_ + ": " + std::to_string(kMaxHeldReplies) +
                    " replies already wait for their clients' reply readers; dropped the oldest");
    held_.pop_front();
  }
  held_.push_back({reply_to, copy(), std::chrono::steady_clock::now() + reply_match_timeout()});
  held_count_.store(held_.size());
  if (held_timer_ == 0) {
    std::weak_ptr<ServiceBase> weak = weak_from_this();
    held_timer_ = owner_.strand->add_timer(std::chrono::milliseconds(50), [weak] {
      if (auto self = weak.lock()) self->flush_held();
    });
  }
}

void ServiceBase::write_reply(void* response, const rtps::SampleIdentity& reply_to) {
  rtps::WriteParams params;
  params.related_sample_identity(reply_to);
  if (!endpoints_->writer()->write(response, params))
    log_message(LogLevel::Error, owner_.logger_name(), "service " + name_ + ": DDS refused the reply");
}

void ServiceBase::flush_held() {
  const auto now = std::chrono::steady_clock::now();
  std::size_t dropped = 0;
  std::set<rtps::GUID_t> blocked;  // readers with an earlier reply still waiting: keep their order
  for (auto it = held_.begin(); it != held_.end();) {
    const rtps::GUID_t& reader = it->reply_to.writer_guid();
    if (blocked.count(reader) == 0 && reader_matched(reader)) {
      write_reply(it->response.get(), it->reply_to);
      it = held_.erase(it);
    } else if (now >= it->deadline) {
      ++dropped;
      it = held_.erase(it);
    } else {
      blocked.insert(reader);
      ++it;
    }
  }
  held_count_.store(held_.size());
  if (dropped > 0)
    log_message(LogLevel::Warn, owner_.logger_name(),
                "service " + name_ + ": dropped " + std::to_string(dropped) + " repl" + (dropped == 1 ? "y" : "ies") +
                    ": the client's reply reader did not match within " +
                    std::to_string(reply_match_timeout().count()) + " ms (the client left?)");
  if (held_.empty() && held_timer_ != 0) {
    owner_.strand->cancel_timer(held_timer_);
    held_timer_ = 0;
  }
}

// ------------------------------------------------------------ client

const char* to_string(CallStatus status) {
  switch (status) {
    case CallStatus::kOk:
      return "ok";
    case CallStatus::kTimeout:
      return "timeout";
    case CallStatus::kUnavailable:
      return "unavailable";
    case CallStatus::kServerGone:
      return "server gone";
    case CallStatus::kShutdown:
      return "shutdown";
    case CallStatus::kDdsError:
      return "dds error";
  }
  return "unknown";
}

void throw_call_error(CallStatus status, const std::string& message) {
  switch (status) {
    case CallStatus::kTimeout:
      throw ServiceTimeout(message);
    case CallStatus::kUnavailable:
    case CallStatus::kServerGone:
      throw ServiceUnavailable(message);
    case CallStatus::kShutdown:
      throw ServiceCancelled(message);
    case CallStatus::kDdsError:
    case CallStatus::kOk:
      break;
  }
  throw DdsError(message);
}

ClientBase::ClientBase(EndpointOwner owner, std::string service_fqn, dds::TypeSupport request_type,
                       dds::TypeSupport response_type)
    : owner_(std::move(owner)),
      name_(std::move(service_fqn)),
      request_type_(std::move(request_type)),
      response_type_(std::move(response_type)) {}

void ClientBase::init() {
  endpoints_ = std::make_unique<ServiceEndpoints>(
      owner_, name_, dds_request_topic(name_), request_type_, dds_reply_topic(name_), response_type_,
      static_cast<dds::DataReaderListener*>(this), static_cast<dds::DataWriterListener*>(this));
  reader_guid_ = endpoints_->reader()->guid();
  writer_guid_ = endpoints_->writer()->guid();
  initialized_.store(true);  // matches reported while the endpoints were made are acted on from here
}

ClientBase::~ClientBase() {
  shutdown();
  endpoints_.reset();  // no listener runs after this
}

bool ClientBase::service_is_ready() const {
  return endpoints_->writer_matched() > 0 && endpoints_->reader_matched() > 0;
}

bool ClientBase::wait_for_service(std::chrono::milliseconds timeout) const {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!service_is_ready()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

void ClientBase::shutdown() {
  std::map<RequestId, AsyncCall> dropped;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    shut_down_ = true;
    dropped.swap(calls_);
    by_sequence_.clear();
  }
  cv_.notify_all();
  for (auto& [id, c] : dropped) owner_.strand->cancel_timer(c.deadline_timer);
  // `dropped` goes out of scope here, outside the lock: a future's state sets
  // ServiceCancelled as its completion is destroyed unrun.
}

std::size_t ClientBase::pending_requests() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return calls_.size();
}

bool ClientBase::wait_for_requests_acked(std::chrono::milliseconds timeout) const {
  return endpoints_ && all_acknowledged(*endpoints_->writer(), timeout);
}

bool ClientBase::cancel(RequestId id) {
  AsyncCall c;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = calls_.find(id);
    if (it == calls_.end()) return false;
    c = std::move(it->second);
    calls_.erase(it);
    if (c.sent) by_sequence_.erase(c.sequence);
  }
  owner_.strand->cancel_timer(c.deadline_timer);
  return true;
}

void ClientBase::call_raw(void* request, std::chrono::milliseconds timeout,
                          const std::function<void(std::shared_ptr<void>)>& deliver) {
  const auto start = std::chrono::steady_clock::now();
  const auto deadline = start + timeout;
  if (!wait_for_service(timeout))
    throw ServiceUnavailable("service " + name_ + ": no server available (waited " + std::to_string(timeout.count()) +
                             " ms)");
  std::unique_lock<std::mutex> lock(mutex_);  // held across write: the reply cannot overtake the bookkeeping
  if (shut_down_) throw ServiceCancelled("service " + name_ + ": the node stopped");
  rtps::WriteParams params;
  params.related_sample_identity().writer_guid(reader_guid_);
  if (!endpoints_->writer()->write(request, params)) throw DdsError("service " + name_ + ": DDS refused the request");
  const std::int64_t seq = sequence_to_int(params.sample_identity().sequence_number());
  pending_[seq];
  const bool done = cv_.wait_until(lock, deadline, [&] { return pending_[seq].done || shut_down_; });
  auto reply = std::move(pending_[seq].reply);
  const bool replied = pending_[seq].done;
  pending_.erase(seq);
  if (!replied && shut_down_) throw ServiceCancelled("service " + name_ + ": the node stopped before the reply");
  if (!done) {
    const auto waited = std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - start);
    throw ServiceTimeout("service " + name_ + ": no reply within " + std::to_string(waited.count()) + " ms");
  }
  lock.unlock();
  deliver(std::move(reply));
}

bool ClientBase::write_locked(RequestId id, AsyncCall& c) {
  rtps::WriteParams params;
  params.related_sample_identity().writer_guid(reader_guid_);
  if (!endpoints_->writer()->write(c.request.get(), params)) return false;
  c.refused = false;
  c.sent = true;
  c.request.reset();
  c.sequence = sequence_to_int(params.sample_identity().sequence_number());
  c.epoch = servers_gone_.load();
  by_sequence_[c.sequence] = id;
  return true;
}

ClientBase::RequestId ClientBase::send_async(std::shared_ptr<void> request, std::chrono::duration<double> timeout,
                                             Completion done) {
  // Asked before taking mutex_: a DDS listener may hold the reader's lock while it waits for mutex_.
  const bool ready = service_is_ready();
  const std::int64_t deadline =
      node_clock::now_ns() + std::chrono::duration_cast<std::chrono::nanoseconds>(timeout).count();
  std::weak_ptr<ClientBase> weak = weak_from_this();
  std::unique_lock<std::mutex> lock(mutex_);
  // The node is stopping: the callback could never run. A callback that was
  // running as stop() began may still get here, so this is not an error.
  if (shut_down_) return 0;
  const RequestId id = next_id_++;
  AsyncCall& c = calls_[id];
  c.request = std::move(request);
  c.timeout = timeout;
  c.done = std::move(done);
  // The deadline runs on the strand, as the callback does; the timer is
  // cancelled when the call ends first.
  c.deadline_timer = owner_.strand->add_node_deadline(deadline, [weak, id] {
    if (auto self = weak.lock()) self->expire(id);
  });
  if (ready && !write_locked(id, c)) c.refused = true;  // stays waiting: retried at the next match
  return id;
}

void ClientBase::send_waiting() {
  if (!service_is_ready()) return;
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto& [id, c] : calls_)
    if (!c.sent && !write_locked(id, c)) c.refused = true;
}

void ClientBase::finish(RequestId id) {
  AsyncCall c;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = calls_.find(id);
    if (it == calls_.end() || !it->second.replied) return;  // cancelled meanwhile
    c = std::move(it->second);
    calls_.erase(it);
  }
  owner_.strand->cancel_timer(c.deadline_timer);
  c.done(CallStatus::kOk, "", std::move(c.reply));
}

void ClientBase::expire(RequestId id) {
  AsyncCall c;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = calls_.find(id);
    if (it == calls_.end() || it->second.replied) return;  // the reply won: its callback is queued
    c = std::move(it->second);
    calls_.erase(it);
    if (c.sent) by_sequence_.erase(c.sequence);
  }
  const std::string waited = std::to_string(std::lround(c.timeout.count() * 1000));
  if (c.sent)
    c.done(CallStatus::kTimeout, "service " + name_ + ": no reply within " + waited + " ms", nullptr);
  else if (c.refused)
    c.done(CallStatus::kDdsError, "service " + name_ + ": DDS refused the request", nullptr);
  else
    c.done(CallStatus::kUnavailable, "service " + name_ + ": no server available (waited " + waited + " ms)", nullptr);
}

void ClientBase::fail_sent_before(std::uint64_t epoch) {
  std::vector<AsyncCall> failed;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = calls_.begin(); it != calls_.end();) {
      AsyncCall& c = it->second;
      if (c.sent && !c.replied && c.epoch < epoch) {
        by_sequence_.erase(c.sequence);
        failed.push_back(std::move(c));
        it = calls_.erase(it);
      } else {
        ++it;
      }
    }
  }
  for (auto& c : failed) {
    owner_.strand->cancel_timer(c.deadline_timer);
    c.done(CallStatus::kServerGone, "service " + name_ + ": the server went away before replying", nullptr);
  }
}

void ClientBase::matched_changed(int current_count, int change) {
  // Before init() returned there is no call yet (and endpoints_ may not be set).
  if (!initialized_.load()) return;
  std::weak_ptr<ClientBase> weak = weak_from_this();
  if (change > 0) {
    owner_.strand->post([weak] {
      if (auto self = weak.lock()) self->send_waiting();
    });
  } else if (change < 0 && current_count == 0) {
    // No server left on this side: calls sent so far cannot be answered.
    const std::uint64_t epoch = ++servers_gone_;
    owner_.strand->post([weak, epoch] {
      if (auto self = weak.lock()) self->fail_sent_before(epoch);
    });
  }
}

void ClientBase::on_subscription_matched(dds::DataReader*, const dds::SubscriptionMatchedStatus& info) {
  matched_changed(info.current_count, info.current_count_change);
}

void ClientBase::on_publication_matched(dds::DataWriter*, const dds::PublicationMatchedStatus& info) {
  matched_changed(info.current_count, info.current_count_change);
}

void ClientBase::on_data_available(dds::DataReader*) {
  dds::SampleInfo info;
  std::weak_ptr<ClientBase> weak = weak_from_this();
  while (auto reply = take_reply(info)) {
    if (!info.valid_data) continue;
    const rtps::GUID_t& related = info.related_sample_identity.writer_guid();
    if (related != reader_guid_ && related != writer_guid_) continue;  // another client's reply
    const std::int64_t seq = sequence_to_int(info.related_sample_identity.sequence_number());
    std::lock_guard<std::mutex> lock(mutex_);
    if (auto a = by_sequence_.find(seq); a != by_sequence_.end()) {
      const RequestId id = a->second;
      by_sequence_.erase(a);
      auto it = calls_.find(id);
      if (it == calls_.end()) continue;
      it->second.replied = true;
      it->second.reply = std::move(reply);
      owner_.strand->post([weak, id] {
        if (auto self = weak.lock()) self->finish(id);
      });
      continue;
    }
    auto it = pending_.find(seq);
    if (it == pending_.end()) continue;  // late reply to a call that timed out
    it->second.reply = std::move(reply);
    it->second.done = true;
    cv_.notify_all();
  }
}

}  // namespace alphanav::runtime

// A ROS 2-style node: a name and namespace, parameters, remappings, a logger and
// a strand that runs its callbacks one at a time. Components derive from Node.
//
// Lifecycle: construct (declare parameters, create endpoints, timers and
// workers; nothing runs yet) -> start() (callbacks and workers begin) ->
// on_shutdown() (e.g. zero the motors) -> stop() (workers joined, nothing runs
// after it) -> destroy. The container drives it; tests can too. A node whose
// callbacks or workers use its own members must be stopped before it is
// destroyed (the container and the tests do): ~Node stops it too, but only
// after the derived class' members are gone.
//
// Time comes from the node: now() for stamps and ages, create_timer for
// periods in node time, StopToken::sleep_until in workers.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "alphanav/runtime/action_server.hpp"
#include "alphanav/runtime/clock.hpp"
#include "alphanav/runtime/context.hpp"
#include "alphanav/runtime/endpoint_owner.hpp"
#include "alphanav/runtime/logging.hpp"
#include "alphanav/runtime/parameters.hpp"
#include "alphanav/runtime/publisher.hpp"
#include "alphanav/runtime/qos.hpp"
#include "alphanav/runtime/serialized_client.hpp"
#include "alphanav/runtime/serialized_publisher.hpp"
#include "alphanav/runtime/serialized_subscription.hpp"
#include "alphanav/runtime/service.hpp"
#include "alphanav/runtime/strand.hpp"
#include "alphanav/runtime/subscription.hpp"
#include "alphanav/runtime/time.hpp"
#include "alphanav/runtime/worker.hpp"

namespace alphanav::runtime {

struct Remap {
  std::string from;
  std::string to;
};

struct NodeOptions {
  std::string name;
  std::string ns = "/";
  ParameterOverrides parameters;
  std::vector<Remap> remaps;
  std::shared_ptr<Context> context;  ///< null: the process' default context
};

/// A cancellable periodic callback on the node's strand (cancelled when destroyed).
class Timer {
 public:
  Timer(std::shared_ptr<Strand> strand, int id) : strand_(std::move(strand)), id_(id) {}
  ~Timer() { cancel(); }
  Timer(const Timer&) = delete;
  Timer& operator=(const Timer&) = delete;
  void cancel() {
    if (id_ != 0) strand_->cancel_timer(id_);
    id_ = 0;
  }

 private:
  std::shared_ptr<Strand> strand_;
  int id_;
};

class Rosout;
class ParameterServices;

class Node {
 public:
  explicit Node(NodeOptions options);
  virtual ~Node();
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  const std::string& name() const { return name_; }
  const std::string& get_namespace() const { return ns_; }
  std::string fqn() const;
  const Logger& logger() const { return logger_; }
  Context& context() { return *context_; }
  ParameterStore& parameters() { return params_; }

  template <class T>
  T declare_parameter(const std::string& name, T default_value, const ParameterDescriptor& desc = {}) {
    return params_.declare<T>(name, std::move(default_value), desc);
  }

  /// Applies the changes a set_parameters (each parameter alone) or
  /// set_parameters_atomically (all at once) request asks for, on the strand,
  /// after they passed the declared checks; only parameters declared
  /// dynamic() reach it. Return "" to take them (then stored, and announced
  /// on /parameter_events) or the reason to refuse, before changing anything.
  /// Without one, a valid set of a dynamic parameter is stored (for a node
  /// that reads it as it runs). Keep the handle as the component's last
  /// member: calls end when it goes.
  [[nodiscard]] SetParametersHandle on_set_parameters(SetParametersCallback callback);

  /// Expands `name` against this node and applies the remappings.
  std::string resolve_name(const std::string& name) const;

  template <class M>
  std::shared_ptr<Publisher<M>> create_publisher(const std::string& topic, const QoS& qos) {
    return std::make_shared<Publisher<M>>(owner(), resolve_name(topic), qos);
  }

  template <class M>
  std::shared_ptr<Subscription<M>> create_subscription(const std::string& topic, const QoS& qos,
                                                       std::function<void(const M&)> callback) {
    auto sub = std::make_shared<Subscription<M>>(owner(), resolve_name(topic), qos, std::move(callback));
    sub->init();
    return sub;
  }
  /// The same with the sample's MessageInfo (who sent it).
  template <class M>
  std::shared_ptr<Subscription<M>> create_subscription(const std::string& topic, const QoS& qos,
                                                       std::function<void(const M&, const MessageInfo&)> callback) {
    auto sub = std::make_shared<Subscription<M>>(owner(), resolve_name(topic), qos, std::move(callback));
    sub->init();
    return sub;
  }

  /// A reader of `topic` handing over each sample's serialized bytes, for a
  /// type named by its DDS name (serialized_subscription.hpp). The node's
  /// context must hold no typed endpoint of that type.
  std::shared_ptr<SerializedSubscription> create_serialized_subscription(const std::string& topic,
                                                                         const std::string& dds_type_name,
                                                                         const QoS& qos,
                                                                         SerializedSubscription::Callback callback) {
    auto sub =
        std::make_shared<SerializedSubscription>(owner(), resolve_name(topic), dds_type_name, qos, std::move(callback));
    sub->init();
    return sub;
  }

  /// For a callback that drops a message it cannot use: one warning per topic
  /// and publisher every 10 s (with the count dropped meanwhile), naming the
  /// topic, the publisher (its node when the graph knows it) and `problem`.
  void warn_dropped(const std::string& topic, const MessageInfo& info, const std::string& problem);
  /// "/ns/name" of the node that owns `writer` (this process' or one the
  /// graph announced), or "" while it is not known.
  std::string publisher_node(const Gid& writer) const;
  /// "/node_name (writer 01.0f…)", or the writer alone while its node is not known.
  std::string describe_publisher(const Gid& writer) const;

  /// A writer of `topic` sending serialized bytes of the type named
  /// `dds_type_name` (serialized_publisher.hpp); the same rule as above.
  std::shared_ptr<SerializedPublisher> create_serialized_publisher(const std::string& topic,
                                                                   const std::string& dds_type_name, const QoS& qos) {
    return std::make_shared<SerializedPublisher>(owner(), resolve_name(topic), dds_type_name, qos);
  }

  /// A client of service `name` sending serialized requests (serialized_client.hpp).
  std::shared_ptr<SerializedClient> create_serialized_client(const std::string& name,
                                                             const std::string& request_dds_type,
                                                             const std::string& response_dds_type) {
    auto client = std::make_shared<SerializedClient>(owner(), resolve_name(name), request_dds_type, response_dds_type);
    client->init();
    add_client(client);
    return client;
  }

  template <class S>
  std::shared_ptr<Service<S>> create_service(const std::string& name, typename Service<S>::Handler handler) {
    auto srv = std::make_shared<Service<S>>(owner(), resolve_name(name), std::move(handler));
    srv->init();
    return srv;
  }

  /// An action server on `name` (resolved as a topic name is, then
  /// rcl_action's /_action/… suffixes); its callbacks run on this node's
  /// strand. `result_timeout` [s]: how long a finished goal's result is kept.
  template <class A>
  std::unique_ptr<ActionServer<A>> create_action_server(const std::string& name,
                                                        typename ActionServer<A>::Callbacks callbacks,
                                                        double result_timeout) {
    return std::make_unique<ActionServer<A>>(
        owner(), resolve_name(name), std::move(callbacks), [this] { return now(); }, result_timeout);
  }

  /// A service client; its asynchronous calls' callbacks run on this node's
  /// strand, and stop() ends them (no callback runs after it).
  template <class S>
  std::shared_ptr<Client<S>> create_client(const std::string& name) {
    auto client = std::make_shared<Client<S>>(owner(), resolve_name(name));
    client->init();
    add_client(client);
    return client;
  }

  /// The node time now: for stamps, ages and deadlines.
  Time now() const;

  /// A periodic callback on the strand every `period` of node time (it follows
  /// time_scale and /clock). Periods count from start().
  template <class Rep, class Period>
  std::unique_ptr<Timer> create_timer(std::chrono::duration<Rep, Period> period, std::function<void()> callback) {
    const auto p = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(period));
    return std::make_unique<Timer>(strand_, strand_->add_node_timer(p, std::move(callback)));
  }
  /// The same on the steady (wall) clock: for waits that must not shrink with
  /// time_scale (allowances for a loaded machine).
  template <class Rep, class Period>
  std::unique_ptr<Timer> create_wall_timer(std::chrono::duration<Rep, Period> period, std::function<void()> callback) {
    const auto p = std::chrono::duration_cast<Strand::Clock::duration>(period);
    return std::make_unique<Timer>(strand_, strand_->add_timer(p, std::move(callback)));
  }

  /// A thread of this node that start() starts and stop() stops and joins
  /// (runtime/worker.hpp). `name` names it in logs. An exception escaping `fn`
  /// is fatal, as one escaping a callback is.
  void create_worker(const std::string& name, Worker::Function fn);

  /// Runs `task` on this node's strand.
  void post(std::function<void()> task) { strand_->post(std::move(task)); }

  /// Begins running callbacks (queued ones first) and starts the workers.
  void start();
  /// Called once by the container before stop(): components put hardware in a
  /// safe state here (motors off). Runs on the caller's thread, while the
  /// callbacks and workers still run.
  virtual void on_shutdown() {}
  /// Stops callbacks and workers and joins them; ends the clients' calls; no
  /// callback runs after it returns. Safe to call twice.
  void stop();
  /// True from the moment stop() begins: a callback in a long computation
  /// passes it on (planner_core::SearchLimits::cancel) so that stopping the
  /// node never waits for the computation to finish.
  const std::atomic<bool>& stop_requested() const { return stop_requested_; }

 private:
  EndpointOwner owner() const { return {context_, strand_, ns_, name_}; }
  void add_client(const std::shared_ptr<ClientBase>& client);

  std::shared_ptr<Context> context_;
  std::string name_;
  std::string ns_;
  std::vector<Remap> remaps_;  // `from` already expanded
  Logger logger_;
  ParameterStore params_;
  std::shared_ptr<Strand> strand_;
  std::unique_ptr<Rosout> rosout_;  // this node's lines on /rosout
  std::shared_ptr<SetParametersSlot> on_set_parameters_ = std::make_shared<SetParametersSlot>();
  std::unique_ptr<ParameterServices> parameter_services_;  // <node>/*_parameters, /parameter_events
  std::mutex mutex_;                                       // guards what follows
  bool started_ = false, stopped_ = false;
  std::atomic<bool> stop_requested_{false};
  ThrottledLog dropped_log_{std::chrono::seconds(10)};
  std::vector<std::unique_ptr<Worker>> workers_;
  std::vector<std::weak_ptr<ClientBase>> clients_;
};

/// `options` with a Context of its own, made like the given one (discovery,
/// enclave): for a node that reads every topic (a bridge, a recorder), whose
/// matching the other nodes of its process should not share.
NodeOptions with_own_context(NodeOptions options);

/// Process-wide shutdown request (signals, a callback's uncaught exception, or
/// a component that finished its job). The container waits on it.
void request_shutdown(const std::string& reason, int exit_code = 0);
bool shutdown_requested();
/// Blocks until request_shutdown; returns {reason, exit code}.
std::pair<std::string, int> wait_for_shutdown();
/// Clears a previous request (tests).
void reset_shutdown();

}  // namespace alphanav::runtime

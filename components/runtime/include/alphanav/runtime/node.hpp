// A ROS 2-style node: a name and namespace, parameters, remappings, a logger and
// a strand that runs its callbacks one at a time. Components derive from Node.
//
// Lifecycle: construct (declare parameters, create endpoints) -> start()
// (callbacks begin) -> on_shutdown() (e.g. zero the motors) -> stop() -> destroy.
// The container drives it; tests can too.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "alphanav/runtime/clock.hpp"
#include "alphanav/runtime/context.hpp"
#include "alphanav/runtime/endpoint_owner.hpp"
#include "alphanav/runtime/logging.hpp"
#include "alphanav/runtime/parameters.hpp"
#include "alphanav/runtime/publisher.hpp"
#include "alphanav/runtime/qos.hpp"
#include "alphanav/runtime/service.hpp"
#include "alphanav/runtime/strand.hpp"
#include "alphanav/runtime/subscription.hpp"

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

/// A cancellable periodic callback on the node's strand.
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

  template <class S>
  std::shared_ptr<Service<S>> create_service(const std::string& name, typename Service<S>::Handler handler) {
    auto srv = std::make_shared<Service<S>>(owner(), resolve_name(name), std::move(handler));
    srv->init();
    return srv;
  }

  template <class S>
  std::shared_ptr<Client<S>> create_client(const std::string& name) {
    auto client = std::make_shared<Client<S>>(owner(), resolve_name(name));
    client->init();
    return client;
  }

  template <class Rep, class Period>
  std::unique_ptr<Timer> create_timer(std::chrono::duration<Rep, Period> period, std::function<void()> callback) {
    const auto p = node_clock::to_wall(std::chrono::duration<double>(period));
    return std::make_unique<Timer>(strand_, strand_->add_timer(p, std::move(callback)));
  }

  /// Runs `task` on this node's strand.
  void post(std::function<void()> task) { strand_->post(std::move(task)); }

  /// Begins running callbacks (queued ones first).
  void start() { strand_->start(); }
  /// Called once by the container before stop(): components put hardware in a
  /// safe state here (motors off). Runs on the caller's thread.
  virtual void on_shutdown() {}
  /// Stops callbacks and joins the strand; no callback runs after it returns.
  void stop() { strand_->stop(); }

 private:
  EndpointOwner owner() const { return {context_, strand_, ns_, name_}; }

  std::shared_ptr<Context> context_;
  std::string name_;
  std::string ns_;
  std::vector<Remap> remaps_;  // `from` already expanded
  Logger logger_;
  ParameterStore params_;
  std::shared_ptr<Strand> strand_;
};

/// Process-wide shutdown request (signals, a callback's uncaught exception, or
/// a component that finished its job). The container waits on it.
void request_shutdown(const std::string& reason, int exit_code = 0);
bool shutdown_requested();
/// Blocks until request_shutdown; returns {reason, exit code}.
std::pair<std::string, int> wait_for_shutdown();
/// Clears a previous request (tests).
void reset_shutdown();

}  // namespace alphanav::runtime

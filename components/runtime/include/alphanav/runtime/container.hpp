// The component container: builds components from a launch description in one
// process (one participant), starts them, and shuts them down in order:
// on_shutdown() in reverse creation order (motors off first), then every
// strand stopped, then destruction (all DDS entities deleted).
#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "alphanav/runtime/launch.hpp"
#include "alphanav/runtime/node.hpp"

namespace alphanav::runtime {

class Container {
 public:
  explicit Container(std::shared_ptr<Context> context = nullptr);
  ~Container();
  Container(const Container&) = delete;
  Container& operator=(const Container&) = delete;

  /// Creates one component; checks that every given parameter was declared.
  /// Throws (UnknownComponent, ParameterError, ...) with the spec's source.
  Node& add(const ComponentSpec& spec, const std::vector<ParamsFileEntry>& extra_params = {});
  void start();
  /// False when a component's on_shutdown threw (logged, naming the node):
  /// the run did not end cleanly, whatever the shutdown reason said.
  bool shutdown();
  const std::vector<std::unique_ptr<Node>>& nodes() const { return nodes_; }

 private:
  std::shared_ptr<Context> context_;
  std::vector<std::unique_ptr<Node>> nodes_;
};

/// Blocks SIGINT/SIGTERM in the calling thread (call first in main, before any
/// thread starts, so every thread inherits the mask) and starts a watcher that
/// turns them into request_shutdown(). A second signal exits at once (130).
class SignalWatcher {
 public:
  SignalWatcher();
  ~SignalWatcher();
  SignalWatcher(const SignalWatcher&) = delete;
  SignalWatcher& operator=(const SignalWatcher&) = delete;

 private:
  std::thread thread_;
  std::atomic<bool> done_{false};
};

}  // namespace alphanav::runtime

#include "alphanav/runtime/container.hpp"

#include <chrono>

#include <csignal>
#include <cstdlib>
#include <ctime>

#include "alphanav/runtime/component.hpp"
#include "alphanav/runtime/emergency_stop.hpp"
#include "alphanav/runtime/errors.hpp"

namespace alphanav::runtime {

Container::Container(std::shared_ptr<Context> context)
    : context_(context ? std::move(context) : Context::default_context()) {}

Container::~Container() {
  shutdown();
}

Node& Container::add(const ComponentSpec& spec, const std::vector<ParamsFileEntry>& extra_params) {
  NodeOptions options;
  options.name = spec.name;
  options.ns = spec.ns;
  options.parameters = overrides_for(spec, extra_params);
  options.remaps = spec.remaps;
  options.context = context_;
  std::unique_ptr<Node> node;
  try {
    node = ComponentRegistry::instance().create(spec.type, std::move(options));
    node->parameters().check_all_overrides_declared();
  } catch (const RuntimeError& e) {
    if (node) node->stop();
    throw ConfigError(spec.source + " (" + spec.type + " '" + spec.name + "'): " + e.what());
  } catch (const std::exception& e) {
    if (node) node->stop();
    throw ConfigError(spec.source + " (" + spec.type + " '" + spec.name + "') failed to start: " + e.what());
  }
  nodes_.push_back(std::move(node));
  return *nodes_.back();
}

void Container::start() {
  for (auto& n : nodes_) n->start();
}

bool Container::shutdown() {
  bool clean = true;
  for (auto it = nodes_.rbegin(); it != nodes_.rend(); ++it) {
    try {
      (*it)->on_shutdown();
    } catch (const std::exception& e) {
      (*it)->logger().error(std::string("on_shutdown failed: ") + e.what());
      clean = false;
    }
  }
  for (auto& n : nodes_) n->stop();
  while (!nodes_.empty()) nodes_.pop_back();  // reverse order of creation
  return clean;
}

SignalWatcher::SignalWatcher() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  thread_ = std::thread([this, set] {
    bool first = true;
    auto first_at = std::chrono::steady_clock::now();
    while (!done_.load()) {
      timespec timeout{0, 100 * 1000 * 1000};
      const int sig = sigtimedwait(&set, nullptr, &timeout);
      if (sig <= 0) continue;
      // One Ctrl-C can arrive twice (a terminal signals the process group, and
      // wrappers such as `timeout` forward it too): only a signal a while after
      // the first means "stop waiting for a clean shutdown".
      if (!first && std::chrono::steady_clock::now() - first_at < std::chrono::milliseconds(500)) continue;
      if (!first) {
        log_message(LogLevel::Fatal, "alphanav", "second signal: exiting immediately");
        run_emergency_stops("second signal");  // motors off even when the shutdown hangs
        std::_Exit(130);
      }
      first = false;
      first_at = std::chrono::steady_clock::now();
      log_message(LogLevel::Info, "alphanav",
                  std::string(sig == SIGINT ? "SIGINT" : "SIGTERM") + " received: shutting down");
      request_shutdown(sig == SIGINT ? "SIGINT" : "SIGTERM", 0);
    }
  });
}

SignalWatcher::~SignalWatcher() {
  done_.store(true);
  if (thread_.joinable()) thread_.join();
}

}  // namespace alphanav::runtime

#include "alphanav/runtime/node.hpp"

#include <condition_variable>

#include "alphanav/runtime/graph.hpp"
#include "alphanav/runtime/names.hpp"

namespace alphanav::runtime {

namespace {
struct ShutdownState {
  std::mutex mutex;
  std::condition_variable cv;
  bool requested = false;
  std::string reason;
  int exit_code = 0;
};
ShutdownState& shutdown_state() {
  static ShutdownState s;
  return s;
}

std::shared_ptr<Context> pick_context(const std::shared_ptr<Context>& given) {
  return given ? given : Context::default_context();
}

std::string checked_name(const std::string& name) {
  validate_node_name(name);
  return name;
}
}  // namespace

void request_shutdown(const std::string& reason, int exit_code) {
  auto& s = shutdown_state();
  {
    std::lock_guard<std::mutex> lock(s.mutex);
    if (s.requested) return;  // the first reason wins
    s.requested = true;
    s.reason = reason;
    s.exit_code = exit_code;
  }
  s.cv.notify_all();
}

bool shutdown_requested() {
  auto& s = shutdown_state();
  std::lock_guard<std::mutex> lock(s.mutex);
  return s.requested;
}

std::pair<std::string, int> wait_for_shutdown() {
  auto& s = shutdown_state();
  std::unique_lock<std::mutex> lock(s.mutex);
  s.cv.wait(lock, [&] { return s.requested; });
  return {s.reason, s.exit_code};
}

void reset_shutdown() {
  auto& s = shutdown_state();
  std::lock_guard<std::mutex> lock(s.mutex);
  s.requested = false;
  s.reason.clear();
  s.exit_code = 0;
}

Node::Node(NodeOptions options)
    : context_(pick_context(options.context)),
      name_(checked_name(options.name)),
      ns_(normalize_namespace(options.ns)),
      logger_(name_),
      params_(node_fqn(ns_, name_), std::move(options.parameters)) {
  for (const auto& r : options.remaps)
    remaps_.push_back({expand_topic_name(r.from, name_, ns_), expand_topic_name(r.to, name_, ns_)});
  const Logger logger = logger_;
  strand_ = std::make_shared<Strand>(fqn(), [logger](const std::string& what) {
    logger.fatal("uncaught exception in a callback: " + what + "; shutting down");
    request_shutdown("uncaught exception in node " + logger.name() + ": " + what, 1);
  });
  context_->graph().add_node(ns_, name_);
}

Node::~Node() {
  strand_->stop();
  context_->graph().remove_node(ns_, name_);
}

std::string Node::fqn() const {
  return node_fqn(ns_, name_);
}

std::string Node::resolve_name(const std::string& name) const {
  const std::string expanded = expand_topic_name(name, name_, ns_);
  for (const auto& r : remaps_)
    if (r.from == expanded) return r.to;
  return expanded;
}

}  // namespace alphanav::runtime

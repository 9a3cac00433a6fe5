#include "alphanav/runtime/node.hpp"

#include <condition_variable>

#include "alphanav/runtime/clock.hpp"

#include "alphanav/runtime/graph.hpp"
#include "alphanav/runtime/names.hpp"
#include "parameter_services.hpp"
#include "rosout.hpp"

namespace alphanav::runtime {

NodeOptions with_own_context(NodeOptions options) {
  options.context = std::make_shared<Context>(options.context ? options.context->options() : ContextOptions{});
  return options;
}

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
      logger_(node_logger_name(ns_, name_)),
      params_(node_fqn(ns_, name_), std::move(options.parameters)) {
  for (const auto& r : options.remaps)
    remaps_.push_back({expand_topic_name(r.from, name_, ns_), expand_topic_name(r.to, name_, ns_)});
  const Logger logger = logger_;
  strand_ = std::make_shared<Strand>(fqn(), [logger](const std::string& what) {
    logger.fatal("uncaught exception in a callback: " + what + "; shutting down");
    request_shutdown("uncaught exception in node " + logger.name() + ": " + what, 1);
  });
  context_->graph().add_node(ns_, name_);
  rosout_ = std::make_unique<Rosout>(owner(), logger_.name());
  parameter_services_ = std::make_unique<ParameterServices>(owner(), fqn(), params_, on_set_parameters_);
}

SetParametersHandle Node::on_set_parameters(SetParametersCallback callback) {
  on_set_parameters_->set(std::move(callback));
  return SetParametersHandle(on_set_parameters_);
}

Node::~Node() {
  stop();
  parameter_services_.reset();
  rosout_.reset();
  context_->graph().remove_node(ns_, name_);
}

Time Node::now() const {
  return Time(node_clock::now_ns());
}

void Node::add_client(const std::shared_ptr<ClientBase>& client) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (stopped_) client->shutdown();
  clients_.push_back(client);
}

void Node::create_worker(const std::string& name, Worker::Function fn) {
  const Logger logger = logger_;
  auto worker = std::make_unique<Worker>(name, std::move(fn), [logger, name](const std::string& what) {
    logger.fatal("uncaught exception in worker " + name + ": " + what + "; shutting down");
    request_shutdown("uncaught exception in node " + logger.name() + " (worker " + name + "): " + what, 1);
  });
  std::lock_guard<std::mutex> lock(mutex_);
  if (started_ && !stopped_) worker->start();
  workers_.push_back(std::move(worker));
}

void Node::start() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (started_ || stopped_) return;
  started_ = true;
  parameter_services_->announce_declared();  // the component declared them all by now
  strand_->start();
  for (auto& w : workers_) w->start();
}

void Node::stop() {
  std::vector<std::shared_ptr<ClientBase>> clients;
  std::vector<Worker*> workers;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopped_ = true;
    stop_requested_.store(true);
    // First: no callback starts any more, so none can make a call on a client shut down below.
    strand_->request_stop();
    for (auto& w : workers_) {
      w->request_stop();  // all at once: they stop in parallel
      workers.push_back(w.get());
    }
    for (auto& c : clients_)
      if (auto client = c.lock()) clients.push_back(std::move(client));
  }
  for (auto& c : clients) c->shutdown();  // wakes blocking calls, which a callback or worker may be in
  strand_->stop();
  for (auto* w : workers) w->stop();  // joins
}

std::string Node::publisher_node(const Gid& writer) const {
  // Our own nodes first: the graph cache hears of them only once ros_discovery_info has looped back.
  std::string node = context_->graph().node_of_writer(writer);
  return node.empty() ? context_->graph_cache().node_of_writer(writer) : node;
}

std::string Node::describe_publisher(const Gid& writer) const {
  const std::string node = publisher_node(writer);
  const std::string w = "writer " + gid_text(writer);
  return node.empty() ? w + " (node not known)" : node + " (" + w + ")";
}

void Node::warn_dropped(const std::string& topic, const MessageInfo& info, const std::string& problem) {
  dropped_log_.log(logger_, LogLevel::Warn, topic + '|' + gid_text(info.publisher),
                   "dropped a message on " + topic + " from " + describe_publisher(info.publisher) + ": " + problem);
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

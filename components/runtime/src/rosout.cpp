#include "rosout.hpp"

#include <map>
#include <mutex>

#include "alphanav/runtime/logging.hpp"
#include "alphanav/runtime/qos.hpp"
#include "alphanav/runtime/time.hpp"

namespace alphanav::runtime {

namespace {
// Every node's Rosout by logger name, and one log sink that sends a line to
// the node whose logger wrote it, or else to the node with the longest name
// it is a dotted child of (rcl's sub-loggers, "node.child"): once, never to
// a node of a parent namespace as well ("nav" for "nav.planner_server").
struct Registry {
  std::mutex mutex;  // held while a line is published: ~Rosout waits for it
  std::map<std::string, Rosout*, std::less<>> nodes;
  int sink = 0;
};
Registry& registry() {
  static Registry r;
  return r;
}

void dispatch(const LogRecord& r) {
  Registry& reg = registry();
  std::lock_guard<std::mutex> lock(reg.mutex);
  std::string_view name = r.logger;
  while (true) {
    const auto it = reg.nodes.find(name);
    if (it != reg.nodes.end()) return it->second->publish(r);
    const auto dot = name.rfind('.');
    if (dot == std::string_view::npos) return;  // no node's logger: the process' own lines
    name = name.substr(0, dot);
  }
}
}  // namespace

Rosout::Rosout(EndpointOwner owner, std::string logger_name)
    : logger_name_(std::move(logger_name)),
      publisher_(std::make_shared<Publisher<rcl_interfaces::msg::Log>>(std::move(owner), "/rosout", QoS::rosout())) {
  Registry& reg = registry();
  std::lock_guard<std::mutex> lock(reg.mutex);
  reg.nodes[logger_name_] = this;
  if (reg.sink == 0) reg.sink = add_log_sink(dispatch);
}

Rosout::~Rosout() {
  Registry& reg = registry();
  int sink = 0;
  {
    std::lock_guard<std::mutex> lock(reg.mutex);  // after a line being published now
    reg.nodes.erase(logger_name_);
    if (reg.nodes.empty()) std::swap(sink, reg.sink);
  }
  if (sink != 0) remove_log_sink(sink);  // outside the lock: it waits for a dispatch running now
}

void Rosout::publish(const LogRecord& r) {
  rcl_interfaces::msg::Log m;
  m.stamp(Time(r.stamp_ns).to_msg());
  m.level(static_cast<std::uint8_t>(r.level));  // 10 DEBUG … 50 FATAL, as rcl_interfaces/msg/Log's
  m.name(std::string(r.logger));
  m.msg(std::string(r.message));
  m.file(r.location.file);
  m.function(r.location.function);
  m.line(static_cast<std::uint32_t>(r.location.line));
  publisher_->publish(m);
}

}  // namespace alphanav::runtime

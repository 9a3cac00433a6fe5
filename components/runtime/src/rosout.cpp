#include "rosout.hpp"

#include "alphanav/runtime/logging.hpp"
#include "alphanav/runtime/qos.hpp"

namespace alphanav::runtime {

Rosout::Rosout(EndpointOwner owner, std::string logger_name)
    : logger_name_(std::move(logger_name)),
      publisher_(std::make_shared<Publisher<rcl_interfaces::msg::Log>>(std::move(owner), "/rosout", QoS::rosout())) {
  sink_ = add_log_sink([this](const LogRecord& r) {
    const std::string_view name = r.logger;
    const bool ours = name == logger_name_ ||
                      (name.size() > logger_name_.size() && name.compare(0, logger_name_.size(), logger_name_) == 0 &&
                       name[logger_name_.size()] == '.');
    if (!ours) return;
    rcl_interfaces::msg::Log m;
    m.stamp().sec(static_cast<std::int32_t>(r.stamp_ns / 1000000000));
    m.stamp().nanosec(static_cast<std::uint32_t>(r.stamp_ns % 1000000000));
    m.level(static_cast<std::uint8_t>(r.level));  // 10 DEBUG … 50 FATAL, as rcl_interfaces/msg/Log's
    m.name(std::string(name));
    m.msg(std::string(r.message));
    m.file(r.location.file);
    m.function(r.location.function);
    m.line(static_cast<std::uint32_t>(r.location.line));
    publisher_->publish(m);
  });
}

Rosout::~Rosout() {
  remove_log_sink(sink_);  // waits for a sink running now: none runs after this
}

}  // namespace alphanav::runtime

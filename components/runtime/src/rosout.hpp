// A node's /rosout, as rcl_logging_rosout gives every rclcpp node: each line
// its logger (or a child logger, "<node logger>.<child>", when no node has
// that name) emits is published
// as rcl_interfaces/msg/Log (stamp, level, logger name, message, file,
// function, line) with QoS::rosout(), so rqt_console and Foxglove's log panel
// show it, and `ros2 topic echo /rosout` on any distribution.
#pragma once

#include <rcl_interfaces/msg/Log.h>

#include <memory>
#include <string>

#include "alphanav/runtime/endpoint_owner.hpp"
#include "alphanav/runtime/logging.hpp"
#include "alphanav/runtime/publisher.hpp"

namespace alphanav::runtime {

class Rosout {
 public:
  Rosout(EndpointOwner owner, std::string logger_name);
  ~Rosout();
  Rosout(const Rosout&) = delete;
  Rosout& operator=(const Rosout&) = delete;
  /// Publishes one line (the log sink's dispatch calls it).
  void publish(const LogRecord& record);

 private:
  std::string logger_name_;
  std::shared_ptr<Publisher<rcl_interfaces::msg::Log>> publisher_;
};

}  // namespace alphanav::runtime

// PlannerClient: calls a planner_server's GetPlan and tells failures apart.
// GetPlan has no error field, so an empty plan is explained by the server's
// PlannerStats for that request (published just before the reply). With
// several clients on one server the stats are matched by time, so give each
// client its own server or accept that a concurrent failure may be reported.
// Call plan() from a thread other than `node`'s callbacks: the stats arrive
// through the node's strand, which a blocked callback would hold.
#pragma once

#include <alphanav_msgs/msg/PlannerStats.h>
#include <nav_msgs/srv/GetPlan.h>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>

#include "alphanav/runtime/node.hpp"

namespace alphanav::components {

/// The server answered with an empty plan; code and message from its stats
/// (code 0 / "unknown" when no stats arrived in time).
class PlanningFailed : public std::runtime_error {
 public:
  PlanningFailed(int code, const std::string& message) : std::runtime_error(message), code_(code) {}
  int code() const { return code_; }

 private:
  int code_;
};

class PlannerClient {
 public:
  /// Endpoints are created on `node` (its namespace and remappings apply).
  explicit PlannerClient(runtime::Node& node, const std::string& service = "plan",
                         const std::string& stats_topic = "planner/stats");

  struct Result {
    nav_msgs::msg::Path path;
    alphanav_msgs::msg::PlannerStats stats;  ///< empty() when none arrived in time
    bool has_stats = false;
  };

  /// Throws runtime::ServiceUnavailable / runtime::ServiceTimeout, or
  /// PlanningFailed when the server returned no path.
  Result plan(const geometry_msgs::msg::PoseStamped& start, const geometry_msgs::msg::PoseStamped& goal,
              float tolerance, std::chrono::milliseconds timeout);
  bool wait_for_service(std::chrono::milliseconds timeout) const { return client_->wait_for_service(timeout); }

 private:
  std::shared_ptr<runtime::Client<nav_msgs::srv::GetPlan>> client_;
  std::shared_ptr<runtime::Subscription<alphanav_msgs::msg::PlannerStats>> stats_sub_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<alphanav_msgs::msg::PlannerStats> stats_;
  std::optional<std::uint64_t> last_request_id_;  // of the stats the last plan() returned
};

}  // namespace alphanav::components

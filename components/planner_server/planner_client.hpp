// PlannerClient: calls a planner_server's GetPlan and tells failures apart.
// GetPlan has no error field, so an empty plan is explained by the server's
// PlannerStats for that request (published just before the reply). With
// several clients on one server the stats are matched by time, so give each
// client its own server or accept that a concurrent failure may be reported.
//
// Two ways to call: async_plan (for a node's own callbacks: it returns at
// once and its callback runs on the node's strand, so no planning thread is
// needed), and the blocking plan() for code outside the node's callbacks (a
// CLI, a test): the stats arrive through the node's strand, which a blocked
// callback would hold.
#pragma once

#include <alphanav_msgs/msg/PlannerStats.h>
#include <nav_msgs/srv/GetPlan.h>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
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
  /// Endpoints are created on `node` (its namespace and remappings apply);
  /// the node outlives the client.
  explicit PlannerClient(runtime::Node& node, const std::string& service = "plan",
                         const std::string& stats_topic = "planner/stats");

  struct Result {
    nav_msgs::msg::Path path;
    alphanav_msgs::msg::PlannerStats stats;  ///< empty() when none arrived in time
    bool has_stats = false;
  };

  /// How an asynchronous plan ended.
  struct Outcome {
    Result result;  ///< the path (empty on failure) and the request's stats, if they arrived
    runtime::CallStatus call = runtime::CallStatus::kOk;  ///< how the GetPlan call itself ended
    int error_code = 0;                                   ///< the planner's code when it returned no path (0: unknown)
    std::string error;                                    ///< what went wrong, for a log line; empty when ok()
    bool ok() const { return error.empty(); }
  };
  using Callback = std::function<void(Outcome&&)>;

  /// Sends the request and returns at once; `done` runs on the node's strand
  /// with the path, or with why there is none: the call failed (no server,
  /// no reply within `timeout` of node time, server gone) or the planner
  /// found no path (error_code from its stats). One request at a time: throws
  /// std::logic_error while one is in flight. Nothing runs after the node stopped.
  void async_plan(const geometry_msgs::msg::PoseStamped& start, const geometry_msgs::msg::PoseStamped& goal,
                  float tolerance, std::chrono::duration<double> timeout, Callback done);
  bool in_flight() const { return in_flight_; }

  /// Blocking: throws runtime::ServiceUnavailable / runtime::ServiceTimeout,
  /// or PlanningFailed when the server returned no path. `timeout` is wall time.
  Result plan(const geometry_msgs::msg::PoseStamped& start, const geometry_msgs::msg::PoseStamped& goal,
              float tolerance, std::chrono::milliseconds timeout);
  bool wait_for_service(std::chrono::milliseconds timeout) const { return client_->wait_for_service(timeout); }

 private:
  static nav_msgs::srv::GetPlan::Request request(const geometry_msgs::msg::PoseStamped& start,
                                                 const geometry_msgs::msg::PoseStamped& goal, float tolerance);
  // The stats of the request sent at `called` [s node time], if they are in; the caller holds mutex_.
  const alphanav_msgs::msg::PlannerStats* find_stats(double called) const;
  // Attaches the stats (if in) and explains an empty path; the caller holds mutex_.
  void complete_locked(Outcome& out, double called);
  void on_stats(const alphanav_msgs::msg::PlannerStats& s);
  void on_reply(runtime::Client<nav_msgs::srv::GetPlan>::Result&& r);
  void deliver();  // on the strand

  runtime::Node& node_;
  std::shared_ptr<runtime::Client<nav_msgs::srv::GetPlan>> client_;
  std::shared_ptr<runtime::Subscription<alphanav_msgs::msg::PlannerStats>> stats_sub_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<alphanav_msgs::msg::PlannerStats> stats_;
  std::optional<std::uint64_t> last_request_id_;  // of the stats the last plan returned
  // The asynchronous request (strand only).
  bool in_flight_ = false;
  double called_ = 0;               // [s] node time it was sent at
  std::optional<Outcome> replied_;  // its reply, waiting for the stats
  std::unique_ptr<runtime::Timer> stats_wait_;
  Callback done_;
};

}  // namespace alphanav::components

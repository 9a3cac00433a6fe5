#include "planner_client.hpp"

#include "alphanav/ros_conversions/conversions.hpp"

namespace alphanav::components {

PlannerClient::PlannerClient(runtime::Node& node, const std::string& service, const std::string& stats_topic)
    : client_(node.create_client<nav_msgs::srv::GetPlan>(service)) {
  // Stats are taken on the DDS thread's hand-off to the node's strand; the
  // caller may block in plan() on another thread.
  stats_sub_ = node.create_subscription<alphanav_msgs::msg::PlannerStats>(
      stats_topic, runtime::QoS::default_profile(), [this](const alphanav_msgs::msg::PlannerStats& s) {
        std::lock_guard<std::mutex> lock(mutex_);
        stats_.push_back(s);
        if (stats_.size() > 64) stats_.pop_front();
        cv_.notify_all();
      });
}

PlannerClient::Result PlannerClient::plan(const geometry_msgs::msg::PoseStamped& start,
                                          const geometry_msgs::msg::PoseStamped& goal, float tolerance,
                                          std::chrono::milliseconds timeout) {
  const double called = ros_conversions::to_seconds(ros_conversions::now());
  {
    // Stats already here belong to earlier requests.
    std::lock_guard<std::mutex> lock(mutex_);
    stats_.clear();
  }
  nav_msgs::srv::GetPlan::Request req;
  req.start(start);
  req.goal(goal);
  req.tolerance(tolerance);
  Result out;
  out.path = client_->call(req, timeout).plan();
  {
    // The stats message was sent before the reply; allow it a moment to land.
    std::unique_lock<std::mutex> lock(mutex_);
    auto newest = [&]() -> const alphanav_msgs::msg::PlannerStats* {
      for (auto it = stats_.rbegin(); it != stats_.rend(); ++it)
        // The slack allows for another machine's clock; the id check for the previous request's
        // stats arriving late (its reply came first: different topics).
        if (ros_conversions::to_seconds(it->header().stamp()) >= called - 0.05 &&
            !(last_request_id_ && it->request_id() == *last_request_id_))
          return &*it;
      return nullptr;
    };
    // Only an alphanav planner publishes stats: without a matched stats writer
    // (e.g. Nav2's planner_server) do not wait at all; with one, allow for a
    // loaded machine (the wait ends as soon as the message is in).
    const bool stats_writer = stats_sub_->publisher_count() > 0;
    cv_.wait_for(lock, std::chrono::milliseconds(stats_writer ? 1000 : 0), [&] { return newest() != nullptr; });
    if (const auto* s = newest()) {
      out.stats = *s;
      out.has_stats = true;
      last_request_id_ = s->request_id();
    }
  }
  if (out.path.poses().empty())
    throw PlanningFailed(out.has_stats ? out.stats.error_code() : 0,
                         out.has_stats ? out.stats.error_message() : "empty plan (no planner stats received)");
  return out;
}

}  // namespace alphanav::components

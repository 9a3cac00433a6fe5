#include "planner_client.hpp"

namespace alphanav::components {
namespace {

// The stats message is sent before the reply, on another topic: allow it this
// long [wall] to land after the reply (a loaded machine), but only when an
// alphanav planner (a stats writer) is matched: Nav2's planner_server sends none.
constexpr std::chrono::milliseconds kStatsWait{1000};

}  // namespace

PlannerClient::PlannerClient(runtime::Node& node, const std::string& service, const std::string& stats_topic)
    : node_(node), client_(node.create_client<nav_msgs::srv::GetPlan>(service)) {
  stats_sub_ = node.create_subscription<alphanav_msgs::msg::PlannerStats>(
      stats_topic, runtime::QoS::default_profile(), [this](const alphanav_msgs::msg::PlannerStats& s) { on_stats(s); });
}

nav_msgs::srv::GetPlan::Request PlannerClient::request(const geometry_msgs::msg::PoseStamped& start,
                                                       const geometry_msgs::msg::PoseStamped& goal, float tolerance) {
  nav_msgs::srv::GetPlan::Request req;
  req.start(start);
  req.goal(goal);
  req.tolerance(tolerance);
  return req;
}

const alphanav_msgs::msg::PlannerStats* PlannerClient::find_stats(double called) const {
  for (auto it = stats_.rbegin(); it != stats_.rend(); ++it)
    // The slack allows for another machine's clock; the id check for the previous request's
    // stats arriving late (its reply came first: different topics).
    if (runtime::Time::from_msg(it->header().stamp()).seconds() >= called - 0.05 &&
        !(last_request_id_ && it->request_id() == *last_request_id_))
      return &*it;
  return nullptr;
}

void PlannerClient::complete_locked(Outcome& out, double called) {
  if (const auto* s = find_stats(called)) {
    out.result.stats = *s;
    out.result.has_stats = true;
    last_request_id_ = s->request_id();
  }
  if (out.error.empty() && out.result.path.poses().empty()) {
    out.error_code = out.result.has_stats ? out.result.stats.error_code() : 0;
    out.error = out.result.has_stats ? out.result.stats.error_message() : "empty plan (no planner stats received)";
    if (out.error.empty()) out.error = "empty plan (error code " + std::to_string(out.error_code) + ")";
  }
}

void PlannerClient::on_stats(const alphanav_msgs::msg::PlannerStats& s) {
  // On the strand; plan() may wait for these on another thread.
  bool deliver_now = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stats_.push_back(s);
    if (stats_.size() > 64) stats_.pop_front();
    deliver_now = replied_ && find_stats(called_) != nullptr;
  }
  cv_.notify_all();
  if (deliver_now) deliver();
}

void PlannerClient::async_plan(const geometry_msgs::msg::PoseStamped& start,
                               const geometry_msgs::msg::PoseStamped& goal, float tolerance,
                               std::chrono::duration<double> timeout, Callback done) {
  if (in_flight_) throw std::logic_error("PlannerClient::async_plan: a request is still in flight");
  in_flight_ = true;
  done_ = std::move(done);
  called_ = node_.now().seconds();
  {
    // Stats already here belong to earlier requests.
    std::lock_guard<std::mutex> lock(mutex_);
    stats_.clear();
  }
  client_->async_send_request(request(start, goal, tolerance), timeout,
                              [this](runtime::Client<nav_msgs::srv::GetPlan>::Result&& r) { on_reply(std::move(r)); });
}

void PlannerClient::on_reply(runtime::Client<nav_msgs::srv::GetPlan>::Result&& r) {
  Outcome out;
  out.call = r.status;
  if (!r.ok()) {
    out.error = r.message;
  } else {
    out.result.path = std::move(r.response.plan());
  }
  bool wait = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    wait = r.ok() && find_stats(called_) == nullptr && stats_sub_->publisher_count() > 0;
  }
  replied_ = std::move(out);
  if (!wait) {
    deliver();
    return;
  }
  // on_stats delivers as soon as they are in; this timer when they are not.
  stats_wait_ = node_.create_wall_timer(kStatsWait, [this] { deliver(); });
}

void PlannerClient::deliver() {
  if (!replied_) return;
  Outcome out = std::move(*replied_);
  replied_.reset();
  stats_wait_.reset();
  if (out.call == runtime::CallStatus::kOk) {
    std::lock_guard<std::mutex> lock(mutex_);
    complete_locked(out, called_);
  }
  in_flight_ = false;
  Callback done = std::move(done_);
  done_ = nullptr;
  done(std::move(out));
}

PlannerClient::Result PlannerClient::plan(const geometry_msgs::msg::PoseStamped& start,
                                          const geometry_msgs::msg::PoseStamped& goal, float tolerance,
                                          std::chrono::milliseconds timeout) {
  const double called = node_.now().seconds();
  {
    // Stats already here belong to earlier requests.
    std::lock_guard<std::mutex> lock(mutex_);
    stats_.clear();
  }
  Outcome out;
  out.result.path = client_->call(request(start, goal, tolerance), timeout).plan();
  {
    std::unique_lock<std::mutex> lock(mutex_);
    const bool stats_writer = stats_sub_->publisher_count() > 0;
    cv_.wait_for(lock, stats_writer ? kStatsWait : std::chrono::milliseconds(0),
                 [&] { return find_stats(called) != nullptr; });
    complete_locked(out, called);
  }
  if (!out.ok()) throw PlanningFailed(out.error_code, out.error);
  return std::move(out.result);
}

}  // namespace alphanav::components

// A ROS 2 action server over DDS, as rcl_action + rclcpp_action put one on
// the wire, so an rclcpp_action client (Nav2's bt_navigator) uses it:
//
//   <action>/_action/send_goal     service  <A>_SendGoal_{Request,Response}
//   <action>/_action/cancel_goal   service  action_msgs/srv/CancelGoal
//   <action>/_action/get_result    service  <A>_GetResult_{Request,Response}
//   <action>/_action/feedback      topic    <A>_FeedbackMessage   reliable, volatile, keep last 10
//   <action>/_action/status        topic    action_msgs/GoalStatusArray  reliable, transient local, keep last 1
//
// The services are rmw_fastrtps-correlated (service.hpp). A goal the server
// accepts is stamped with the node's time and goes straight to EXECUTING
// (rclcpp's ACCEPT_AND_EXECUTE); the status array (every goal held, finished
// ones until they expire) is published on each change. get_result for a goal
// still running is answered when it ends, for an unknown goal at once with
// STATUS_UNKNOWN. Finished goals are forgotten result_timeout after they
// finished. The bookkeeping is action_goals.hpp's; everything runs on the
// node's strand, so the callbacks and succeed()/abort()/canceled() must too.
#pragma once

#include <action_msgs/msg/GoalStatusArray.h>
#include <action_msgs/srv/CancelGoal.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <functional>
#include <iterator>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "alphanav/runtime/action_goals.hpp"
#include "alphanav/runtime/publisher.hpp"
#include "alphanav/runtime/service.hpp"
#include "alphanav/runtime/strand.hpp"
#include "alphanav/runtime/time.hpp"

namespace alphanav::runtime {

inline GoalId to_goal_id(const unique_identifier_msgs::msg::UUID& u) {
  return u.uuid();
}
inline unique_identifier_msgs::msg::UUID to_uuid(const GoalId& id) {
  unique_identifier_msgs::msg::UUID u;
  u.uuid(id);
  return u;
}

template <class A>
class ActionServer {
 public:
  using Goal = typename A::Goal;
  using Result = typename A::Result;
  using Feedback = typename A::Feedback;
  struct Callbacks {
    /// Whether to accept a new goal (false: the client hears accepted = false).
    std::function<bool(const GoalId&, const Goal&)> accept_goal;
    /// The goal was accepted and is EXECUTING: end it later with succeed(),
    /// abort() or canceled().
    std::function<void(const GoalId&, const Goal&)> execute;
    /// Whether to accept canceling this goal (then it is CANCELING until canceled()).
    std::function<bool(const GoalId&)> accept_cancel;
  };

  /// `action_fqn`: the resolved action name; `now`: the node's clock;
  /// `result_timeout` [s] how long a finished goal's result is kept (< 0: forever).
  ActionServer(EndpointOwner owner, std::string action_fqn, Callbacks callbacks, std::function<Time()> now,
               double result_timeout)
      : owner_(owner),
        name_(std::move(action_fqn)),
        callbacks_(std::move(callbacks)),
        now_(std::move(now)),
        result_timeout_ns_(result_timeout < 0 ? -1 : static_cast<std::int64_t>(result_timeout * 1e9)) {
    const std::string base = name_ + "/_action/";
    feedback_ =
        std::make_shared<Publisher<typename A::FeedbackMessage>>(owner_, base + "feedback", QoS::default_profile());
    status_ = std::make_shared<Publisher<action_msgs::msg::GoalStatusArray>>(owner_, base + "status",
                                                                             QoS().keep_last(1).transient_local());
    send_goal_ = std::make_shared<Service<typename A::SendGoal>>(
        owner_, base + "send_goal",
        [this](const typename A::SendGoal::Request& req, typename A::SendGoal::Response& res) {
          on_send_goal(req, res);
        });
    cancel_goal_ = std::make_shared<Service<action_msgs::srv::CancelGoal>>(
        owner_, base + "cancel_goal",
        [this](const action_msgs::srv::CancelGoal::Request& req, action_msgs::srv::CancelGoal::Response& res) {
          on_cancel(req, res);
        });
    get_result_ = std::make_shared<DeferredService<typename A::GetResult>>(
        owner_, base + "get_result",
        [this](const typename A::GetResult::Request& req,
               typename DeferredService<typename A::GetResult>::Responder respond) {
          on_get_result(req, std::move(respond));
        });
    send_goal_->init();
    cancel_goal_->init();
    get_result_->init();
    if (result_timeout_ns_ >= 0) {
      // Expiry needs no precision: a finished goal is kept at least result_timeout.
      const auto period = std::chrono::nanoseconds(std::max<std::int64_t>(result_timeout_ns_ / 4, 10'000'000));
      expiry_timer_ = owner_.strand->add_node_timer(std::min(period, std::chrono::nanoseconds(1'000'000'000)),
                                                    [this] { expire(); });
    }
    publish_status();  // an empty array: a late-joining client's status reader matches and reads it
  }
  ~ActionServer() {
    if (expiry_timer_ != 0) owner_.strand->cancel_timer(expiry_timer_);
  }
  ActionServer(const ActionServer&) = delete;
  ActionServer& operator=(const ActionServer&) = delete;

  const std::string& name() const { return name_; }
  GoalState state(const GoalId& id) const { return goals_.state(id); }

  /// Serves the send_goal and cancel_goal requests that arrived while the
  /// strand was busy, from inside a long execute (a plan's cancel check): a
  /// cancel then shows in state(), a newer goal in newer_goal_than(). Their
  /// executions are posted, as always, to run after the current task.
  void serve_arrived() {
    cancel_goal_->serve_arrived();
    send_goal_->serve_arrived();
  }
  /// Whether a goal accepted after `id` is still active: `id` is preempted
  /// (Nav2's SimpleActionServer keeps the newest waiting goal only).
  bool newer_goal_than(const GoalId& id) const {
    const auto& all = goals_.goals();  // oldest accepted first
    auto it = std::find_if(all.begin(), all.end(), [&](const ActionGoals::Goal& g) { return g.id == id; });
    if (it == all.end()) return false;
    return std::any_of(std::next(it), all.end(), [](const ActionGoals::Goal& g) { return is_active(g.state); });
  }

  void succeed(const GoalId& id, const Result& r) { finish(id, GoalEvent::kSucceed, r); }
  void abort(const GoalId& id, const Result& r) { finish(id, GoalEvent::kAbort, r); }
  void canceled(const GoalId& id, const Result& r) { finish(id, GoalEvent::kCanceled, r); }
  void publish_feedback(const GoalId& id, const Feedback& f) {
    typename A::FeedbackMessage m;
    m.goal_id(to_uuid(id));
    m.feedback(f);
    feedback_->publish(m);
  }

 private:
  void on_send_goal(const typename A::SendGoal::Request& req, typename A::SendGoal::Response& res) {
    const GoalId id = to_goal_id(req.goal_id());
    res.accepted(false);
    // A duplicate id is refused (rcl_action_accept_new_goal fails on it).
    if (goals_.find(id) != nullptr || !callbacks_.accept_goal(id, req.goal())) return;
    const Time stamp = now_();
    goals_.accept(id, stamp.nanoseconds());
    goals_.apply(id, GoalEvent::kExecute, stamp.nanoseconds());
    res.accepted(true);
    res.stamp(stamp.to_msg());
    // After the reply is on its way (a client waits for it: Nav2 20 ms): the
    // status, then the execution, as rclcpp orders them.
    const typename A::Goal goal = req.goal();
    owner_.strand->post([this, alive = std::weak_ptr<int>(alive_), id, goal] {
      if (alive.expired()) return;
      publish_status();
      if (is_active(goals_.state(id))) callbacks_.execute(id, goal);  // not ended (aborted, say) meanwhile
    });
  }

  void on_cancel(const action_msgs::srv::CancelGoal::Request& req, action_msgs::srv::CancelGoal::Response& res) {
    const GoalId id = to_goal_id(req.goal_info().goal_id());
    const std::int64_t stamp = Time::from_msg(req.goal_info().stamp()).nanoseconds();
    const auto outcome = goals_.cancel(
        id, stamp, [this](const ActionGoals::Goal& g) { return callbacks_.accept_cancel(g.id); }, now_().nanoseconds());
    res.return_code(static_cast<std::int8_t>(outcome.code));
    for (const auto& g : outcome.canceling) {
      action_msgs::msg::GoalInfo info;
      info.goal_id(to_uuid(g.id));
      info.stamp(Time(g.accepted_ns).to_msg());
      res.goals_canceling().push_back(info);
    }
    if (!outcome.canceling.empty()) publish_status();  // before the reply, as rclcpp
  }

  void on_get_result(const typename A::GetResult::Request& req,
                     typename DeferredService<typename A::GetResult>::Responder respond) {
    const GoalId id = to_goal_id(req.goal_id());
    const GoalState s = goals_.state(id);
    if (s == GoalState::kUnknown) {
      typename A::GetResult::Response unknown;
      unknown.status(static_cast<std::int8_t>(GoalState::kUnknown));
      respond(unknown);
    } else if (!is_active(s)) {
      const auto it = results_.find(id);
      if (it == results_.end())  // finish() stores one for every goal it ends: a bug if missing
        throw std::logic_error("action " + name_ + ": goal " + goal_id_text(id) + " ended without a result");
      respond(it->second);
    } else {
      waiting_[id].push_back(std::move(respond));
    }
  }

  void finish(const GoalId& id, GoalEvent event, const Result& r) {
    const GoalState s = goals_.apply(id, event, now_().nanoseconds());
    typename A::GetResult::Response res;
    res.status(static_cast<std::int8_t>(s));
    res.result(r);
    results_[id] = res;
    if (auto it = waiting_.find(id); it != waiting_.end()) {
      for (auto& respond : it->second) respond(res);
      waiting_.erase(it);
    }
    publish_status();
  }

  void expire() {
    for (const GoalId& id : goals_.expire(now_().nanoseconds(), result_timeout_ns_)) results_.erase(id);
  }

  void publish_status() {
    action_msgs::msg::GoalStatusArray a;
    for (const auto& g : goals_.goals()) {
      action_msgs::msg::GoalStatus s;
      s.goal_info().goal_id(to_uuid(g.id));
      s.goal_info().stamp(Time(g.accepted_ns).to_msg());
      s.status(static_cast<std::int8_t>(g.state));
      a.status_list().push_back(s);
    }
    status_->publish(a);
  }

  EndpointOwner owner_;
  std::string name_;
  Callbacks callbacks_;
  std::function<Time()> now_;
  std::int64_t result_timeout_ns_;
  ActionGoals goals_;
  std::map<GoalId, typename A::GetResult::Response> results_;
  std::map<GoalId, std::vector<typename DeferredService<typename A::GetResult>::Responder>> waiting_;
  std::shared_ptr<Publisher<typename A::FeedbackMessage>> feedback_;
  std::shared_ptr<Publisher<action_msgs::msg::GoalStatusArray>> status_;
  std::shared_ptr<Service<typename A::SendGoal>> send_goal_;
  std::shared_ptr<Service<action_msgs::srv::CancelGoal>> cancel_goal_;
  std::shared_ptr<DeferredService<typename A::GetResult>> get_result_;
  int expiry_timer_ = 0;
  std::shared_ptr<int> alive_ = std::make_shared<int>(0);  // tasks posted by this server check it
};

}  // namespace alphanav::runtime

// navigator: goal → plan requests at planner_frequency (the paper's 2 Hz) →
// path following for a step-driven robot → cmd_vel.
//
// Goal from `goal_pose` (geometry_msgs/PoseStamped, RViz's 2D Goal Pose) or
// the `goal` parameter. Following: rotate in place while the heading error to
// the lookahead point exceeds rotate_threshold, else pure pursuit. Stops (zero
// cmd_vel) when the planner fails or is silent, the pose is stale, or the goal
// is reached (within xy_goal_tolerance, then turned to the goal's yaw within
// yaw_goal_tolerance); with exit_on_goal the process then shuts down. The end
// of each goal is published on navigator/result (latched) for recorders.
//
// The node only adapts messages: the goal checker and pure pursuit are
// path_follower.hpp (pure, unit-tested). Plan requests are asynchronous
// (PlannerClient::async_plan), so a slow planner never stalls control and no
// thread of its own is needed: everything runs on the node's strand.
#include <alphanav_msgs/msg/NavigationResult.h>
#include <alphanav_msgs/msg/PlannerStats.h>
#include <geometry_msgs/msg/PoseStamped.h>
#include <geometry_msgs/msg/Twist.h>
#include <nav_msgs/msg/Path.h>
#include <tf2_msgs/msg/TFMessage.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <optional>

#include "alphanav/ros_conversions/conversions.hpp"
#include "alphanav/runtime/component.hpp"
#include "alphanav/runtime/errors.hpp"
#include "alphanav/tf_buffer/transform_buffer.hpp"
#include "path_follower.hpp"
#include "planner_server/planner_client.hpp"

namespace alphanav::components {
namespace {

// Why the planner answered a request as it did (PlannerStats::reason), in the
// order the goal summary lists them.
enum class PlanReason { kDeviation, kError, kInitial, kReplan, kReuse, kOther };
constexpr std::array<const char*, 6> kPlanReasonNames = {"deviation", "error", "initial", "replan", "reuse", "other"};

// The one place that reads PlannerStats' strings.
PlanReason plan_reason(const alphanav_msgs::msg::PlannerStats& s) {
  const std::string& r = s.reason();
  if (r == "initial") return PlanReason::kInitial;
  if (r == "replan") return PlanReason::kReplan;
  if (r == "reuse") return PlanReason::kReuse;
  if (r == "deviation") return PlanReason::kDeviation;
  if (r == "error") return PlanReason::kError;
  return PlanReason::kOther;
}

navigation::Path to_path(const nav_msgs::msg::Path& p) {
  navigation::Path out;
  out.reserve(p.poses().size());
  for (const auto& pose : p.poses()) out.push_back({pose.pose().position().x(), pose.pose().position().y()});
  return out;
}

std::string fixed(double v, int digits = 2) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

class Navigator : public runtime::Node {
 public:
  explicit Navigator(runtime::NodeOptions options) : Node(std::move(options)) {
    const auto goal =
        declare_parameter<std::vector<double>>("goal", {}, {"x, y [m], yaw [rad] in map (empty: from goal_pose)"});
    planner_frequency_ = declare_parameter("planner_frequency", 2.0, {"plan requests [Hz]", 0.1, 50.0, {}});
    const double control_frequency = declare_parameter("control_frequency", 10.0, {"cmd_vel [Hz]", 1.0, 100.0, {}});
    params_.xy_tolerance = declare_parameter("xy_goal_tolerance", 0.15, {"[m]", 0.01, 5.0, {}});
    params_.yaw_tolerance = declare_parameter(
        "yaw_goal_tolerance", 0.25, {"[rad] at the goal, turn in place to its yaw until within this", 0.01, 7.0, {}});
    params_.max_linear = declare_parameter("max_linear", 0.15, {"[m/s]", 0.01, 5.0, {}});
    params_.max_angular = declare_parameter("max_angular", 1.2, {"[rad/s]", 0.05, 10.0, {}});
    params_.lookahead = declare_parameter("lookahead", 0.3, {"pure pursuit lookahead [m]", 0.05, 5.0, {}});
    params_.rotate_threshold =
        declare_parameter("rotate_threshold", 0.6, {"heading error that turns in place [rad]", 0.05, 3.2, {}});
    follower_ = navigation::PathFollower(params_);
    pose_timeout_ = declare_parameter("pose_timeout", 0.5, {"[s]", 0.05, 10.0, {}});
    plan_timeout_ = declare_parameter("plan_timeout", 1.0, {"GetPlan call timeout [s]", 0.05, 30.0, {}});
    exit_on_goal_ = declare_parameter("exit_on_goal", false, {"shut the process down when the goal is reached"});
    goal_timeout_ = declare_parameter("goal_timeout", 0.0, {"give up after this long [s] (0: never)", 0.0, 1e6, {}});
    global_frame_ = declare_parameter<std::string>("global_frame", "map");
    base_frame_ = declare_parameter<std::string>("robot_base_frame", "base_link");
    if (!goal.empty() && goal.size() != 3)
      throw runtime::ParameterError("node " + fqn() + ": goal needs 3 numbers (x, y, yaw) or none");
    if (goal.size() == 3) set_goal(goal[0], goal[1], goal[2]);

    cmd_pub_ = create_publisher<geometry_msgs::msg::Twist>("cmd_vel", runtime::QoS::default_profile());
    result_pub_ = create_publisher<alphanav_msgs::msg::NavigationResult>("navigator/result", runtime::QoS::latched());
    tf_sub_ = create_subscription<tf2_msgs::msg::TFMessage>(
        "/tf", runtime::QoS::default_profile(), [this](const tf2_msgs::msg::TFMessage& m) { tf_.set(m, false); });
    tf_static_sub_ = create_subscription<tf2_msgs::msg::TFMessage>(
        "/tf_static", runtime::QoS::latched(), [this](const tf2_msgs::msg::TFMessage& m) { tf_.set(m, true); });
    goal_sub_ = create_subscription<geometry_msgs::msg::PoseStamped>(
        "goal_pose", runtime::QoS::default_profile(), [this](const geometry_msgs::msg::PoseStamped& g) { on_goal(g); });
    client_ = std::make_unique<PlannerClient>(*this);
    control_timer_ = create_timer(std::chrono::duration<double>(1.0 / control_frequency), [this] { control(); });
    plan_timer_ = create_timer(std::chrono::duration<double>(1.0 / planner_frequency_), [this] { plan_tick(); });
  }

  void on_shutdown() override { cmd_pub_->publish(geometry_msgs::msg::Twist()); }

 private:
  double seconds() const { return now().seconds(); }

  // A goal in another frame (odom, base_link: "1 m ahead") is brought into the
  // global frame with the latest transform; without one it is refused, loudly.
  void on_goal(const geometry_msgs::msg::PoseStamped& g) {
    const std::string frame = g.header().frame_id().empty() ? global_frame_ : g.header().frame_id();
    const auto& p = g.pose().position();
    const double yaw = ros_conversions::yaw_from_quaternion(g.pose().orientation());
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(yaw)) {
      logger().warn("ignoring a goal_pose that is not finite");
      return;
    }
    if (frame == global_frame_) {
      set_goal(p.x(), p.y(), yaw);
      logger().info("new goal from goal_pose: (" + fixed(p.x()) + ", " + fixed(p.y()) + ", yaw " + fixed(yaw) + ")");
      return;
    }
    try {
      const Eigen::Isometry3d t = tf_.lookup(global_frame_, frame, seconds(), pose_timeout_);
      const Eigen::Vector3d q = t * Eigen::Vector3d(p.x(), p.y(), p.z());
      const double gyaw = yaw + std::atan2(t.linear()(1, 0), t.linear()(0, 0));
      set_goal(q.x(), q.y(), std::remainder(gyaw, 2 * M_PI));
      logger().info("new goal from goal_pose in " + frame + ": (" + fixed(q.x()) + ", " + fixed(q.y()) + ", yaw " +
                    fixed(gyaw) + ") in " + global_frame_);
    } catch (const tf_buffer::TransformError& e) {
      logger().warn("ignoring a goal_pose in frame '" + frame + "': " + e.what());
    }
  }

  void set_goal(double x, double y, double yaw) {
    goal_ = navigation::Pose2D{x, y, yaw};
    ++goal_generation_;  // a plan in flight for the previous goal is dropped when it lands
    reached_ = false;
    follower_.reset();
    travelled_at_goal_ = travelled_;
    reasons_ = {};
    plan_failures_ = 0;
    path_.reset();
    goal_time_ = seconds();
  }

  std::optional<navigation::Pose2D> pose() {
    try {
      const auto t = tf_.lookup(global_frame_, base_frame_, seconds(), pose_timeout_);
      return navigation::Pose2D{t.translation().x(), t.translation().y(),
                                std::atan2(t.linear()(1, 0), t.linear()(0, 0))};
    } catch (const tf_buffer::TransformError& e) {
      throttled_.log(logger(), runtime::LogLevel::Warn, "pose", std::string("no robot pose: ") + e.what());
      return std::nullopt;
    }
  }

  geometry_msgs::msg::PoseStamped stamped(const navigation::Pose2D& p) const {
    geometry_msgs::msg::PoseStamped s;
    s.header().frame_id(global_frame_);
    s.pose().position().x(p.x);
    s.pose().position().y(p.y);
    s.pose().orientation(ros_conversions::quaternion_from_yaw(p.yaw));
    return s;
  }

  // Plans at planner_frequency, one request at a time: a tick that finds one
  // in flight makes the next start as soon as it lands.
  void plan_tick() {
    if (client_->in_flight()) {
      plan_due_ = true;
      return;
    }
    request_plan();
  }

  void request_plan() {
    plan_due_ = false;
    if (!goal_ || reached_) return;
    const auto robot = pose();
    if (!robot) return;
    const std::uint64_t generation = goal_generation_;
    client_->async_plan(stamped(*robot), stamped(*goal_), static_cast<float>(params_.xy_tolerance),
                        std::chrono::duration<double>(plan_timeout_),
                        [this, generation](PlannerClient::Outcome&& o) { on_plan(generation, std::move(o)); });
  }

  void on_plan(std::uint64_t generation, PlannerClient::Outcome&& o) {
    if (generation == goal_generation_) {
      if (o.ok()) {
        if (o.result.has_stats) ++reasons_[static_cast<std::size_t>(plan_reason(o.result.stats))];
        path_ = to_path(o.result.path);
        path_time_ = seconds();
        ++plans_;
      } else {
        path_.reset();  // stop: no valid plan
        ++plan_failures_;
        throttled_.log(logger(), runtime::LogLevel::Warn, "plan", "planning failed, stopping: " + o.error);
      }
    }
    if (plan_due_) request_plan();
  }

  std::size_t count(PlanReason r) const { return reasons_[static_cast<std::size_t>(r)]; }

  void control() {
    geometry_msgs::msg::Twist cmd;  // zero unless everything is fresh
    const auto robot = pose();
    if (robot) {
      if (last_) travelled_ += std::hypot(robot->x - last_->x, robot->y - last_->y);
      last_ = robot;
    }
    const double t = seconds();
    if (goal_ && !reached_ && robot) {
      // A plan older than two planning periods and a call timeout is stale: stop rather than follow it.
      const bool fresh = path_ && t - path_time_ <= 2.0 / planner_frequency_ + plan_timeout_;
      const auto step = follower_.step(*robot, *goal_, fresh ? &*path_ : nullptr);
      if (step.status == navigation::PathFollower::Status::kReached) {
        reached_ = true;
        finish(true, t, step.distance_to_goal);
      } else if (goal_timeout_ > 0 && t - goal_time_ > goal_timeout_) {
        reached_ = true;
        finish(false, t, step.distance_to_goal);
      } else {
        cmd.linear().x(step.cmd.linear);
        cmd.angular().z(step.cmd.angular);
        if (step.status == navigation::PathFollower::Status::kFollowing) log_progress(*robot, t, step.distance_to_goal);
      }
    }
    cmd_pub_->publish(cmd);
  }

  void log_progress(const navigation::Pose2D& robot, double t, double to_goal) {
    if (t - last_progress_ <= 2.0) return;
    last_progress_ = t;
    // ETA from the path still to drive at the speed made good so far (max_linear until there is one).
    const double remaining = navigation::remaining_length(*path_, robot.x, robot.y);
    const double elapsed = t - goal_time_, made_good = travelled_ - travelled_at_goal_;
    const double speed = elapsed > 1.0 && made_good > 0.05 ? made_good / elapsed : params_.max_linear;
    logger().info("distance to goal " + fixed(remaining) + " m along the path (" + fixed(to_goal) +
                  " m straight) at (" + fixed(robot.x) + ", " + fixed(robot.y) + ", yaw " + fixed(robot.yaw) +
                  "), ETA " + fixed(remaining / speed, 1) + " s, plans " + std::to_string(plans_) + " (replans " +
                  std::to_string(count(PlanReason::kReplan)) + "), failures " + std::to_string(plan_failures_));
  }

  void finish(bool reached, double t, double remaining) {
    std::string reasons;
    for (std::size_t i = 0; i < reasons_.size(); ++i)
      if (reasons_[i] > 0)
        reasons += (reasons.empty() ? "" : ", ") + std::string(kPlanReasonNames[i]) + " " + std::to_string(reasons_[i]);
    const double driven = travelled_ - travelled_at_goal_;
    logger().info(std::string(reached ? "goal reached" : "goal NOT reached (goal_timeout)") + " after " +
                  std::to_string(t - goal_time_) + " s, driven " + std::to_string(driven) + " m, plan requests: " +
                  (reasons.empty() ? "none" : reasons) + ", failures " + std::to_string(plan_failures_));
    alphanav_msgs::msg::NavigationResult res;
    res.header().stamp(now().to_msg());
    res.header().frame_id(global_frame_);
    res.reached(reached);
    res.outcome(reached ? "reached" : "goal_timeout");
    res.duration_s(t - goal_time_);
    res.distance_m(driven);
    res.remaining_m(remaining);
    auto n = [&](PlanReason r) { return static_cast<std::uint32_t>(count(r)); };
    res.plans_initial(n(PlanReason::kInitial));
    res.plans_replan(n(PlanReason::kReplan));
    res.plans_reuse(n(PlanReason::kReuse));
    res.plans_deviation(n(PlanReason::kDeviation));
    res.plans_error(static_cast<std::uint32_t>(plan_failures_) + n(PlanReason::kError));
    result_pub_->publish(res);
    if (exit_on_goal_)
      runtime::request_shutdown(reached ? "navigator reached the goal" : "navigator gave up", reached ? 0 : 3);
  }

  // Everything below is used on the strand only.
  navigation::FollowerParams params_;
  navigation::PathFollower follower_{params_};
  std::unique_ptr<PlannerClient> client_;
  tf_buffer::TransformBuffer tf_;
  std::optional<navigation::Pose2D> goal_, last_;
  std::optional<navigation::Path> path_;
  std::uint64_t goal_generation_ = 0;
  bool plan_due_ = false;
  double path_time_ = 0, goal_time_ = 0, last_progress_ = 0, travelled_ = 0, travelled_at_goal_ = 0;  // [s], [m]
  bool reached_ = false, exit_on_goal_ = false;
  std::size_t plans_ = 0, plan_failures_ = 0;
  std::array<std::size_t, kPlanReasonNames.size()> reasons_{};
  double planner_frequency_ = 2, pose_timeout_ = 0.5, plan_timeout_ = 1.0, goal_timeout_ = 0;
  std::string global_frame_, base_frame_;
  runtime::ThrottledLog throttled_{std::chrono::seconds(3)};
  std::shared_ptr<runtime::Publisher<geometry_msgs::msg::Twist>> cmd_pub_;
  std::shared_ptr<runtime::Publisher<alphanav_msgs::msg::NavigationResult>> result_pub_;
  std::shared_ptr<runtime::Subscription<tf2_msgs::msg::TFMessage>> tf_sub_, tf_static_sub_;
  std::shared_ptr<runtime::Subscription<geometry_msgs::msg::PoseStamped>> goal_sub_;
  std::unique_ptr<runtime::Timer> control_timer_, plan_timer_;
};

}  // namespace alphanav::components

ALPHANAV_REGISTER_COMPONENT(alphanav::components::Navigator, "navigator")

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
//
// Parameters: navigator_params.hpp.
#include <alphanav_msgs/msg/NavigationResult.h>
#include <alphanav_msgs/msg/PlannerStats.h>
#include <geometry_msgs/msg/PoseStamped.h>
#include <geometry_msgs/msg/Twist.h>
#include <nav_msgs/msg/Path.h>
#include <tf2_msgs/msg/TFMessage.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>

#include "alphanav/ros_conversions/conversions.hpp"
#include "alphanav/ros_conversions/message_checks.hpp"
#include "alphanav/ros_conversions/planner_stats.hpp"
#include "alphanav/runtime/component.hpp"
#include "alphanav/runtime/errors.hpp"
#include "alphanav/tf_buffer/transform_buffer.hpp"
#include "navigator_params.hpp"
#include "path_follower.hpp"
#include "planner_server/planner_client.hpp"
#include "shared/tf_intake.hpp"

namespace alphanav::components {
namespace {

namespace codes = ros_conversions::stats_codes;

// The reasons (PlannerStats::reason_code) in the order the goal summary lists
// them; a code not among them counts as "other".
constexpr std::array<std::uint8_t, 5> kSummaryReasons = {
    codes::REASON_DEVIATION, codes::REASON_ERROR, codes::REASON_INITIAL, codes::REASON_REPLAN, codes::REASON_REUSE};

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
    const NavigatorParams p = declare_navigator_params(parameters().scope());
    planner_frequency_ = p.planner_frequency;
    params_ = p.follower;
    follower_ = navigation::PathFollower(params_);
    // The speed limits change while driving (`ros2 param set /navigator max_linear 0.1`): from the next command on.
    on_set_ = on_set_parameters([this](const std::vector<runtime::ParameterChange>& changes) {
      for (const auto& c : changes) {
        if (c.name == "max_linear") params_.max_linear = std::get<double>(c.value);
        if (c.name == "max_angular") params_.max_angular = std::get<double>(c.value);
      }
      follower_.set_params(params_);
      return std::string();
    });
    transform_tolerance_ = p.transform_tolerance;
    plan_timeout_ = p.plan_timeout;
    exit_on_goal_ = p.exit_on_goal;
    goal_timeout_ = p.goal_timeout;
    global_frame_ = p.global_frame;
    base_frame_ = p.robot_base_frame;
    if (p.goal.size() == 3) set_goal(p.goal[0], p.goal[1], p.goal[2]);

    // Reliable as rmw's default (matches every reader), but only the newest command is kept and
    // none outlives its lifespan: after a lost link the writer does not replay old commands.
    runtime::QoS cmd_qos = runtime::QoS::default_profile().keep_last(1);
    cmd_qos.lifespan = p.cmd_vel_lifespan;
    cmd_pub_ = create_publisher<geometry_msgs::msg::Twist>("cmd_vel", cmd_qos);
    result_pub_ = create_publisher<alphanav_msgs::msg::NavigationResult>("navigator/result", runtime::QoS::latched());
    tf_intake_.subscribe();
    goal_sub_ = create_subscription<geometry_msgs::msg::PoseStamped>(
        "goal_pose", runtime::QoS::default_profile(),
        [this](const geometry_msgs::msg::PoseStamped& g, const runtime::MessageInfo& i) { on_goal(g, i); });
    client_ = std::make_unique<PlannerClient>(*this);
    control_timer_ = create_timer(std::chrono::duration<double>(1.0 / p.control_frequency), [this] { control(); });
    plan_timer_ = create_timer(std::chrono::duration<double>(1.0 / planner_frequency_), [this] { plan_tick(); });
  }

  void on_shutdown() override { cmd_pub_->publish(geometry_msgs::msg::Twist()); }

 private:
  double seconds() const { return now().seconds(); }

  // A goal in another frame (odom, base_link: "1 m ahead") is brought into the
  // global frame with the latest transform; without one it is refused, loudly.
  void on_goal(const geometry_msgs::msg::PoseStamped& g, const runtime::MessageInfo& info) {
    const std::string frame = g.header().frame_id().empty() ? global_frame_ : g.header().frame_id();
    const auto& p = g.pose().position();
    const double yaw = ros_conversions::yaw_from_quaternion(g.pose().orientation());
    if (const std::string bad = ros_conversions::non_finite_field(g.pose()); !bad.empty()) {
      warn_dropped(goal_sub_->topic(), info, "the goal's " + bad + " is not finite");
      return;
    }
    if (frame == global_frame_) {
      set_goal(p.x(), p.y(), yaw);
      logger().info("new goal from goal_pose: (" + fixed(p.x()) + ", " + fixed(p.y()) + ", yaw " + fixed(yaw) + ")");
      return;
    }
    try {
      const Eigen::Isometry3d t = tf_.lookup(global_frame_, frame, seconds(), transform_tolerance_);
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
      const auto t = tf_.lookup(global_frame_, base_frame_, seconds(), transform_tolerance_);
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
        if (o.result.has_stats) ++reasons_[o.result.stats.reason_code()];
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

  std::size_t count(std::uint8_t reason_code) const {
    const auto it = reasons_.find(reason_code);
    return it == reasons_.end() ? 0 : it->second;
  }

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
                  std::to_string(count(codes::REASON_REPLAN)) + "), failures " + std::to_string(plan_failures_));
  }

  void finish(bool reached, double t, double remaining) {
    std::string reasons;
    auto add = [&](const std::string& name, std::size_t n) {
      if (n > 0) reasons += (reasons.empty() ? "" : ", ") + name + " " + std::to_string(n);
    };
    for (const auto code : kSummaryReasons) add(ros_conversions::reason_text(code), count(code));
    std::size_t other = 0;
    for (const auto& [code, n] : reasons_)
      if (std::find(kSummaryReasons.begin(), kSummaryReasons.end(), code) == kSummaryReasons.end()) other += n;
    add("other", other);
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
    auto n = [&](std::uint8_t code) { return static_cast<std::uint32_t>(count(code)); };
    res.plans_initial(n(codes::REASON_INITIAL));
    res.plans_replan(n(codes::REASON_REPLAN));
    res.plans_reuse(n(codes::REASON_REUSE));
    res.plans_deviation(n(codes::REASON_DEVIATION));
    res.plans_error(static_cast<std::uint32_t>(plan_failures_) + n(codes::REASON_ERROR));
    result_pub_->publish(res);
    if (exit_on_goal_)
      runtime::request_shutdown(reached ? "navigator reached the goal" : "navigator gave up", reached ? 0 : 3);
  }

  // Everything below is used on the strand only.
  navigation::FollowerParams params_;
  navigation::PathFollower follower_{params_};
  std::unique_ptr<PlannerClient> client_;
  tf_buffer::TransformBuffer tf_;
  TfIntake tf_intake_{*this, tf_};
  std::optional<navigation::Pose2D> goal_, last_;
  std::optional<navigation::Path> path_;
  std::uint64_t goal_generation_ = 0;
  bool plan_due_ = false;
  double path_time_ = 0, goal_time_ = 0, last_progress_ = 0, travelled_ = 0, travelled_at_goal_ = 0;  // [s], [m]
  bool reached_ = false, exit_on_goal_ = false;
  std::size_t plans_ = 0, plan_failures_ = 0;
  std::map<std::uint8_t, std::size_t> reasons_;  // plan requests answered, by PlannerStats::reason_code
  double planner_frequency_ = 2, transform_tolerance_ = 0.5, plan_timeout_ = 1.0, goal_timeout_ = 0;
  std::string global_frame_, base_frame_;
  runtime::ThrottledLog throttled_{std::chrono::seconds(3)};
  std::shared_ptr<runtime::Publisher<geometry_msgs::msg::Twist>> cmd_pub_;
  std::shared_ptr<runtime::Publisher<alphanav_msgs::msg::NavigationResult>> result_pub_;
  std::shared_ptr<runtime::Subscription<geometry_msgs::msg::PoseStamped>> goal_sub_;
  std::unique_ptr<runtime::Timer> control_timer_, plan_timer_;
  runtime::SetParametersHandle on_set_;  // last: no set reaches the members after they are gone
};

}  // namespace alphanav::components

ALPHANAV_REGISTER_COMPONENT(alphanav::components::Navigator, "navigator")

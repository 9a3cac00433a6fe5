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
// Planning runs on its own thread so a slow planner never stalls control.
#include <alphanav_msgs/msg/NavigationResult.h>
#include <geometry_msgs/msg/PoseStamped.h>
#include <geometry_msgs/msg/Twist.h>
#include <nav_msgs/msg/Path.h>
#include <tf2_msgs/msg/TFMessage.h>

#include <atomic>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <map>
#include <optional>
#include <thread>

#include "alphanav/ros_conversions/conversions.hpp"
#include "alphanav/runtime/component.hpp"
#include "alphanav/runtime/errors.hpp"
#include "alphanav/tf_buffer/transform_buffer.hpp"
#include "planner_server/planner_client.hpp"

namespace alphanav::components {

class Navigator : public runtime::Node {
 public:
  explicit Navigator(runtime::NodeOptions options) : Node(std::move(options)) {
    const auto goal =
        declare_parameter<std::vector<double>>("goal", {}, {"x, y [m], yaw [rad] in map (empty: from goal_pose)"});
    planner_frequency_ = declare_parameter("planner_frequency", 2.0, {"plan requests [Hz]", 0.1, 50.0, {}});
    const double control_frequency = declare_parameter("control_frequency", 10.0, {"cmd_vel [Hz]", 1.0, 100.0, {}});
    xy_tolerance_ = declare_parameter("xy_goal_tolerance", 0.15, {"[m]", 0.01, 5.0, {}});
    yaw_tolerance_ = declare_parameter(
        "yaw_goal_tolerance", 0.25, {"[rad] at the goal, turn in place to its yaw until within this", 0.01, 7.0, {}});
    max_linear_ = declare_parameter("max_linear", 0.15, {"[m/s]", 0.01, 5.0, {}});
    max_angular_ = declare_parameter("max_angular", 1.2, {"[rad/s]", 0.05, 10.0, {}});
    lookahead_ = declare_parameter("lookahead", 0.3, {"pure pursuit lookahead [m]", 0.05, 5.0, {}});
    rotate_threshold_ =
        declare_parameter("rotate_threshold", 0.6, {"heading error that turns in place [rad]", 0.05, 3.2, {}});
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
    planning_ = std::thread([this] { planning_loop(); });
  }

  ~Navigator() override { stop_planning(); }
  void on_shutdown() override {
    stop_planning();
    cmd_pub_->publish(geometry_msgs::msg::Twist());
  }

 private:
  static double now() { return ros_conversions::to_seconds(ros_conversions::now()); }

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
      const Eigen::Isometry3d t = tf_.lookup(global_frame_, frame, now(), pose_timeout_);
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
    std::lock_guard<std::mutex> lock(mutex_);
    goal_ = {x, y, yaw};
    reached_ = false;
    xy_reached_ = false;
    travelled_at_goal_ = travelled_;
    reasons_.clear();
    plan_failures_ = 0;
    path_.reset();
    goal_time_ = now();
  }

  bool pose(double& x, double& y, double& yaw) {
    try {
      const auto t = tf_.lookup(global_frame_, base_frame_, now(), pose_timeout_);
      x = t.translation().x();
      y = t.translation().y();
      yaw = std::atan2(t.linear()(1, 0), t.linear()(0, 0));
      return true;
    } catch (const tf_buffer::TransformError& e) {
      throttled_.log(logger(), runtime::LogLevel::Warn, "pose", std::string("no robot pose: ") + e.what());
      return false;
    }
  }

  void stop_planning() {
    running_ = false;
    cv_.notify_all();
    if (planning_.joinable()) planning_.join();
  }

  void planning_loop() {
    const auto period = std::chrono::duration<double>(1.0 / planner_frequency_);
    auto next = std::chrono::steady_clock::now();
    while (running_) {
      {
        std::unique_lock<std::mutex> lock(mutex_);
        cv_.wait_until(lock, next, [&] { return !running_.load(); });
      }
      next += runtime::node_clock::to_wall(period);  // the rate is in node time (time_scale)
      if (!running_) break;
      std::optional<std::array<double, 3>> goal;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!reached_) goal = goal_;
      }
      double x = 0, y = 0, yaw = 0;
      if (!goal || !pose(x, y, yaw)) continue;
      geometry_msgs::msg::PoseStamped s, g;
      s.header().frame_id(global_frame_);
      s.pose().position().x(x);
      s.pose().position().y(y);
      s.pose().orientation(ros_conversions::quaternion_from_yaw(yaw));
      g.header().frame_id(global_frame_);
      g.pose().position().x((*goal)[0]);
      g.pose().position().y((*goal)[1]);
      g.pose().orientation(ros_conversions::quaternion_from_yaw((*goal)[2]));
      try {
        auto r = client_->plan(s, g, static_cast<float>(xy_tolerance_),
                               std::chrono::duration_cast<std::chrono::milliseconds>(
                                   runtime::node_clock::to_wall(std::chrono::duration<double>(plan_timeout_))));
        std::lock_guard<std::mutex> lock(mutex_);
        if (r.has_stats) ++reasons_[r.stats.reason()];  // the client already matched this request's stats
        path_ = std::move(r.path);
        path_time_ = now();
        ++plans_;
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(mutex_);
        path_.reset();  // stop: no valid plan
        ++plan_failures_;
        throttled_.log(logger(), runtime::LogLevel::Warn, "plan",
                       std::string("planning failed, stopping: ") + e.what());
      }
    }
  }

  void control() {
    geometry_msgs::msg::Twist cmd;  // zero unless everything is fresh
    double x = 0, y = 0, yaw = 0;
    const bool have_pose = pose(x, y, yaw);
    std::lock_guard<std::mutex> lock(mutex_);
    if (have_pose) {
      if (last_x_) travelled_ += std::hypot(x - *last_x_, y - *last_y_);
      last_x_ = x;
      last_y_ = y;
    }
    const double t = now();
    if (goal_ && !reached_ && have_pose) {
      const double to_goal = std::hypot((*goal_)[0] - x, (*goal_)[1] - y);
      // Once inside the xy tolerance it counts as reached in xy (Nav2's
      // stateful goal checker): turning to the goal yaw may shift the robot a little.
      if (to_goal <= xy_tolerance_) xy_reached_ = true;
      const double yaw_error = std::remainder((*goal_)[2] - yaw, 2 * M_PI);
      if (xy_reached_ && std::abs(yaw_error) <= yaw_tolerance_) {
        reached_ = true;
        finish(true, t, to_goal);
      } else if (goal_timeout_ > 0 && t - goal_time_ > goal_timeout_) {
        reached_ = true;
        finish(false, t, to_goal);
      } else if (xy_reached_) {
        // Slower near the goal yaw, but never below what a step-driven robot turns with.
        const double w = std::clamp(2.0 * std::abs(yaw_error), 0.4 * max_angular_, max_angular_);
        cmd.angular().z(yaw_error > 0 ? w : -w);
      } else if (path_ && t - path_time_ <= 2.0 / planner_frequency_ + plan_timeout_ && path_->poses().size() >= 2) {
        follow(x, y, yaw, cmd);
        if (t - last_progress_ > 2.0) {
          last_progress_ = t;
          // ETA from the path still to drive at the speed made good so far (max_linear until there is one).
          const double remaining = remaining_path(x, y);
          const double elapsed = t - goal_time_, made_good = travelled_ - travelled_at_goal_;
          const double speed = elapsed > 1.0 && made_good > 0.05 ? made_good / elapsed : max_linear_;
          logger().info("distance to goal " + fixed(remaining) + " m along the path (" + fixed(to_goal) +
                        " m straight) at (" + fixed(x) + ", " + fixed(y) + ", yaw " + fixed(yaw) + "), ETA " +
                        fixed(remaining / speed, 1) + " s, plans " + std::to_string(plans_) + " (replans " +
                        std::to_string(reasons_.count("replan") ? reasons_.at("replan") : 0) + "), failures " +
                        std::to_string(plan_failures_));
        }
      }
    }
    cmd_pub_->publish(cmd);
  }

  // The path pose closest to (x, y) and its distance [m]; the caller holds the mutex.
  std::pair<std::size_t, double> closest_pose(double x, double y) const {
    const auto& p = path_->poses();
    std::size_t closest = 0;
    double best = INFINITY;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double d = std::hypot(p[i].pose().position().x() - x, p[i].pose().position().y() - y);
      if (d < best) {
        best = d;
        closest = i;
      }
    }
    return {closest, best};
  }

  void follow(double x, double y, double yaw, geometry_msgs::msg::Twist& cmd) {
    const auto& p = path_->poses();
    const std::size_t closest = closest_pose(x, y).first;
    std::size_t target = closest;
    while (target + 1 < p.size() &&
           std::hypot(p[target].pose().position().x() - x, p[target].pose().position().y() - y) < lookahead_)
      ++target;
    const double dx = p[target].pose().position().x() - x, dy = p[target].pose().position().y() - y;
    const double alpha = std::remainder(std::atan2(dy, dx) - yaw, 2 * M_PI);
    // Turn toward the path first; once turning, keep going until well aligned
    // (hysteresis), so a plan that flips between two equal detours cannot make
    // the robot dither in place.
    if (std::abs(alpha) > rotate_threshold_ || (rotating_ && std::abs(alpha) > rotate_threshold_ / 3)) {
      if (!rotating_) turn_sign_ = alpha > 0 ? 1.0 : -1.0;
      rotating_ = true;
      cmd.angular().z(turn_sign_ * max_angular_);
      return;
    }
    rotating_ = false;
    const double dist = std::max(std::hypot(dx, dy), 1e-3);
    const double v = max_linear_ * std::max(0.3, std::cos(alpha));
    const double w = std::clamp(2.0 * v * std::sin(alpha) / dist, -max_angular_, max_angular_);
    cmd.linear().x(v);
    cmd.angular().z(w);
  }

  static std::string fixed(double v, int digits = 2) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
  }

  // Path length [m] from the path point closest to (x, y) to its end; the caller holds the mutex.
  double remaining_path(double x, double y) const {
    const auto& p = path_->poses();
    const auto [closest, best] = closest_pose(x, y);
    double len = best;
    for (std::size_t i = closest + 1; i < p.size(); ++i)
      len += std::hypot(p[i].pose().position().x() - p[i - 1].pose().position().x(),
                        p[i].pose().position().y() - p[i - 1].pose().position().y());
    return len;
  }

  void finish(bool reached, double t, double remaining) {
    std::string reasons;
    for (const auto& [r, n] : reasons_) reasons += (reasons.empty() ? "" : ", ") + r + " " + std::to_string(n);
    const double driven = travelled_ - travelled_at_goal_;
    logger().info(std::string(reached ? "goal reached" : "goal NOT reached (goal_timeout)") + " after " +
                  std::to_string(t - goal_time_) + " s, driven " + std::to_string(driven) + " m, plan requests: " +
                  (reasons.empty() ? "none" : reasons) + ", failures " + std::to_string(plan_failures_));
    alphanav_msgs::msg::NavigationResult res;
    res.header().stamp(ros_conversions::now());
    res.header().frame_id(global_frame_);
    res.reached(reached);
    res.outcome(reached ? "reached" : "goal_timeout");
    res.duration_s(t - goal_time_);
    res.distance_m(driven);
    res.remaining_m(remaining);
    auto count = [&](const char* r) {
      const auto it = reasons_.find(r);
      return static_cast<std::uint32_t>(it == reasons_.end() ? 0 : it->second);
    };
    res.plans_initial(count("initial"));
    res.plans_replan(count("replan"));
    res.plans_reuse(count("reuse"));
    res.plans_deviation(count("deviation"));
    res.plans_error(static_cast<std::uint32_t>(plan_failures_) + count("error"));
    result_pub_->publish(res);
    if (exit_on_goal_)
      runtime::request_shutdown(reached ? "navigator reached the goal" : "navigator gave up", reached ? 0 : 3);
  }

  std::unique_ptr<PlannerClient> client_;
  tf_buffer::TransformBuffer tf_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::atomic<bool> running_{true};
  std::thread planning_;
  std::optional<std::array<double, 3>> goal_;
  std::optional<nav_msgs::msg::Path> path_;
  double path_time_ = 0, goal_time_ = 0, last_progress_ = 0, travelled_ = 0, travelled_at_goal_ = 0;
  std::optional<double> last_x_, last_y_;
  bool reached_ = false, xy_reached_ = false, exit_on_goal_ = false, rotating_ = false;
  double turn_sign_ = 1.0;
  std::size_t plans_ = 0, plan_failures_ = 0;
  std::map<std::string, std::size_t> reasons_;
  double planner_frequency_ = 2, xy_tolerance_ = 0.15, yaw_tolerance_ = 0.25, max_linear_ = 0.15, max_angular_ = 1.2,
         lookahead_ = 0.3, rotate_threshold_ = 0.6, pose_timeout_ = 0.5, plan_timeout_ = 1.0, goal_timeout_ = 0;
  std::string global_frame_, base_frame_;
  runtime::ThrottledLog throttled_{std::chrono::seconds(3)};
  std::shared_ptr<runtime::Publisher<geometry_msgs::msg::Twist>> cmd_pub_;
  std::shared_ptr<runtime::Publisher<alphanav_msgs::msg::NavigationResult>> result_pub_;
  std::shared_ptr<runtime::Subscription<tf2_msgs::msg::TFMessage>> tf_sub_, tf_static_sub_;
  std::shared_ptr<runtime::Subscription<geometry_msgs::msg::PoseStamped>> goal_sub_;
  std::unique_ptr<runtime::Timer> control_timer_;
};

}  // namespace alphanav::components

ALPHANAV_REGISTER_COMPONENT(alphanav::components::Navigator, "navigator")

// motor_step_controller: cmd_vel (geometry_msgs/Twist) → step movements on
// the AlphaBot2's motors (TB6612 on libgpiod) or the simulated motors, and
// dead-reckoned odometry of the executed steps on `odom` (+ optional /tf).
// Motors go off on a stale command (cmd_timeout), a zero Twist, shutdown and
// any exception; see step_controller.hpp for the step model, and
// motor_step_controller_params.hpp for the parameters.
#include <geometry_msgs/msg/TransformStamped.h>
#include <geometry_msgs/msg/Twist.h>
#include <nav_msgs/msg/Odometry.h>
#include <tf2_msgs/msg/TFMessage.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "alphanav/hardware/ir_sensors.hpp"
#include "alphanav/hardware/sim_hardware.hpp"
#include "alphanav/hardware/tb6612.hpp"
#include "alphanav/ros_conversions/conversions.hpp"
#include "alphanav/ros_conversions/message_checks.hpp"
#include "alphanav/runtime/component.hpp"
#include "alphanav/runtime/emergency_stop.hpp"
#include "alphanav/runtime/errors.hpp"
#include "motor_step_controller_params.hpp"
#include "step_controller.hpp"

namespace alphanav::components {

class MotorStepController : public runtime::Node {
 public:
  explicit MotorStepController(runtime::NodeOptions options)
      : Node(std::move(options)), params_(declare_motor_step_controller_params(parameters().scope())) {
    if (params_.driver == "tb6612") {
      if (runtime::node_clock::time_scale() != 1.0)
        throw runtime::ConfigError("node " + fqn() + ": driver tb6612 drives real motors in wall time; time_scale " +
                                   std::to_string(runtime::node_clock::time_scale()) + " is for simulation only");
      const hardware::Tb6612Config c = declare_tb6612_params(parameters().scope("tb6612"));
      try {
        driver_ = std::make_unique<hardware::Tb6612Driver>(c);
      } catch (const hardware::HardwareError& e) {
        throw runtime::ConfigError("node " + fqn() + ": driver tb6612: " + e.what());
      }
    } else {
      // The simulated motors' true model (what the calibration tries to
      // match): declared here, where the backend is chosen, as tb6612.* is.
      // The simulator attaches to the robot by the same name (its sim.robot).
      const SimMotorsParams sp = declare_sim_motors_params(parameters().scope("sim"), params_.step);
      sim_name_ = sp.robot;
      try {
        sim_owner_ = hardware::own_sim_motors(sim_name_, sp.model, "node " + fqn());
      } catch (const hardware::SimMotorsConflict& e) {
        std::string keys;
        for (const auto& d : e.differences())
          keys += std::string(keys.empty() ? "" : "; ") + "sim." + d.field + " " +
                  runtime::parameter_value_text(runtime::ParameterValue(d.a)) + " here, " +
                  runtime::parameter_value_text(runtime::ParameterValue(d.b)) + " there";
        throw runtime::ConfigError("node " + fqn() + ": sim.robot '" + sim_name_ + "' is already driven by " +
                                   e.other_owner() + " with another motor model (" + keys +
                                   "); one simulated robot has one motor model: give both the same sim.* or "
                                   "another sim.robot");
      }
      sim_motors_ = sim_owner_->robot().motors;
      driver_ = std::make_unique<SharedDriver>(sim_motors_);
    }
    if (params_.estop == "ir_gpio") {
      const IrGpioParams ir = declare_ir_gpio_params(parameters().scope());
      try {
        estop_ = hardware::open_gpiod_ir_sensors(ir.chip, ir.left_line, ir.right_line);
      } catch (const hardware::HardwareError& e) {
        throw runtime::ConfigError("node " + fqn() + ": estop ir_gpio: " + e.what());
      }
    } else if (params_.estop == "sim") {
      sim_ir_ = hardware::sim_robot(sim_name_.empty() ? "alphabot2" : sim_name_).ir;
    }
    controller_ = std::make_unique<StepController>(params_.step, *driver_);
    // The driver's stop, for the ways out that skip on_shutdown (a second signal).
    emergency_stop_ = std::make_unique<runtime::EmergencyStop>(fqn() + " motors", [this] { driver_->stop(); });
    odom_pub_ = create_publisher<nav_msgs::msg::Odometry>("odom", runtime::QoS::default_profile());
    if (params_.publish_tf)
      tf_pub_ = create_publisher<tf2_msgs::msg::TFMessage>("/tf", runtime::QoS::default_profile());
    cmd_sub_ = create_subscription<geometry_msgs::msg::Twist>(
        "cmd_vel", runtime::QoS::default_profile(),
        [this](const geometry_msgs::msg::Twist& t, const runtime::MessageInfo& info) {
          // A command that is not finite stops the motors: the last good one is stale by now.
          if (const std::string bad = ros_conversions::non_finite_field(t); !bad.empty()) {
            controller_->stop();
            warn_dropped(cmd_sub_->topic(), info, bad + " is not finite; motors off");
            return;
          }
          // Twist has no stamp; DDS's source timestamp says when the navigator wrote it. A
          // command older than cmd_max_age (a partition's backlog, a link that delays) was
          // decided on a world that has moved on: dropped, and the watchdog counts from
          // when it was written, not from when it arrived.
          double age = 0;
          if (info.source_ns > 0) {
            const auto wall_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                     std::chrono::system_clock::now().time_since_epoch())
                                     .count();
            age =
                std::max(0.0, static_cast<double>(wall_ns - info.source_ns) * 1e-9) * runtime::node_clock::time_scale();
          }
          if (params_.cmd_max_age > 0 && age > params_.cmd_max_age) {
            ++stale_commands_;
            char why[160];
            std::snprintf(why, sizeof why,
                          "written %.3f s ago, more than cmd_max_age %.3f s (%zu so far; if every command is "
                          "this old, the two hosts' clocks disagree)",
                          age, params_.cmd_max_age, stale_commands_);
            warn_dropped(cmd_sub_->topic(), info, why);
            return;
          }
          controller_->command(t.linear().x(), t.angular().z(), now() - age);
          ++executed_commands_;
          oldest_executed_ = std::max(oldest_executed_, age);
        });
    timer_ = create_timer(std::chrono::duration<double>(params_.tick_period), [this] { on_tick(); });
  }

  ~MotorStepController() override { controller_->stop(); }
  void on_shutdown() override {
    controller_->stop();
    char line[200];
    std::snprintf(line, sizeof line,
                  "motors stopped (shutdown); cmd_vel executed %zu, oldest when executed %.3f s, dropped as older "
                  "than cmd_max_age %zu",
                  executed_commands_, oldest_executed_, stale_commands_);
    logger().info(line);
  }

 private:
  // Drives a motor set shared with the simulator (hardware::sim_robot).
  struct SharedDriver : hardware::MotorDriver {
    explicit SharedDriver(std::shared_ptr<hardware::SimMotorDriver> m) : motors(std::move(m)) {}
    ~SharedDriver() override { motors->stop(); }
    void set(double l, double r) override { motors->set(l, r); }
    void stop() override { motors->stop(); }
    std::shared_ptr<hardware::SimMotorDriver> motors;
  };

  static double now() { return runtime::node_clock::now_s(); }

  void on_tick() {
    if ((estop_ && estop_->obstacle()) || (sim_ir_ && sim_ir_->obstacle())) {
      if (!estopped_) logger().warn("emergency stop: obstacle at the front IR sensors; motors off");
      estopped_ = true;
      controller_->stop();
      return;
    }
    if (estopped_) logger().info("emergency stop cleared; waiting for a new cmd_vel");
    estopped_ = false;
    // The watchdog, said once per silence: the motors go off cmd_timeout after the last command was written.
    const double t = now();
    const bool driving = controller_->fresh(t) && controller_->commanded_motion();
    if (driving_ && !driving && controller_->commanded_motion()) {
      char line[120];
      std::snprintf(line, sizeof line, "no cmd_vel for %.3f s (cmd_timeout %.3f s): motors off",
                    t - controller_->command_time(), params_.step.cmd_timeout);
      logger().warn(line);
    } else if (!driving_ && driving) {
      logger().info("cmd_vel: driving");
    }
    driving_ = driving;
    ExecutedStep s;
    if (!controller_->tick(t, s)) return;
    // Dead reckoning of the executed pulse (midpoint heading).
    const double d = s.v * s.duration, dth = s.w * s.duration;
    x_ += d * std::cos(yaw_ + dth / 2);
    y_ += d * std::sin(yaw_ + dth / 2);
    yaw_ = std::remainder(yaw_ + dth, 2 * M_PI);
    distance_ += std::abs(d);
    rotation_ += std::abs(dth);
    publish_odom(s);
  }

  void publish_odom(const ExecutedStep& s) {
    nav_msgs::msg::Odometry o;
    o.header().stamp(ros_conversions::now());
    o.header().frame_id(params_.odom_frame);
    o.child_frame_id(params_.robot_base_frame);
    o.pose().pose().position().x(x_);
    o.pose().pose().position().y(y_);
    o.pose().pose().orientation(ros_conversions::quaternion_from_yaw(yaw_));
    // Open loop: uncertainty grows with distance (5 %) and rotation (10 %).
    auto& c = o.pose().covariance();
    const double sxy = 0.05 * distance_ + 1e-3, syaw = 0.1 * rotation_ + 0.02 * distance_ + 1e-3;
    c[0] = c[7] = sxy * sxy;
    c[35] = syaw * syaw;
    c[14] = c[21] = c[28] = 1e6;  // z, roll, pitch: not estimated
    o.twist().twist().linear().x(s.v);
    o.twist().twist().angular().z(s.w);
    odom_pub_->publish(o);
    if (tf_pub_) {
      geometry_msgs::msg::TransformStamped t;
      t.header() = o.header();
      t.child_frame_id(params_.robot_base_frame);
      t.transform().translation().x(x_);
      t.transform().translation().y(y_);
      t.transform().rotation(o.pose().pose().orientation());
      tf2_msgs::msg::TFMessage m;
      m.transforms({t});
      tf_pub_->publish(m);
    }
  }

  const MotorStepControllerParams params_;
  std::unique_ptr<hardware::MotorDriver> driver_;
  std::unique_ptr<StepController> controller_;
  std::unique_ptr<runtime::EmergencyStop> emergency_stop_;  // after the driver: unregistered before it goes
  std::unique_ptr<hardware::ObstacleSensors> estop_;
  std::string sim_name_;
  std::unique_ptr<hardware::SimMotorsOwnership> sim_owner_;
  std::shared_ptr<hardware::SimMotorDriver> sim_motors_;
  std::shared_ptr<hardware::SimObstacleSensors> sim_ir_;
  bool estopped_ = false;
  bool driving_ = false;            // at the last tick: a fresh command asked for motion
  std::size_t stale_commands_ = 0;  // dropped for cmd_max_age
  std::size_t executed_commands_ = 0;
  double oldest_executed_ = 0;  // [s] the largest age of a command given to the controller
  double x_ = 0, y_ = 0, yaw_ = 0, distance_ = 0, rotation_ = 0;
  std::shared_ptr<runtime::Publisher<nav_msgs::msg::Odometry>> odom_pub_;
  std::shared_ptr<runtime::Publisher<tf2_msgs::msg::TFMessage>> tf_pub_;
  std::shared_ptr<runtime::Subscription<geometry_msgs::msg::Twist>> cmd_sub_;
  std::unique_ptr<runtime::Timer> timer_;
};

}  // namespace alphanav::components

ALPHANAV_REGISTER_COMPONENT(alphanav::components::MotorStepController, "motor_step_controller")

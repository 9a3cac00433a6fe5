// motor_step_controller: cmd_vel (geometry_msgs/Twist) → step movements on
// the AlphaBot2's motors (TB6612 on libgpiod) or the simulated motors, and
// dead-reckoned odometry of the executed steps on `odom` (+ optional /tf).
// Motors go off on a stale command (cmd_timeout), a zero Twist, shutdown and
// any exception; see step_controller.hpp for the step model.
#include <geometry_msgs/msg/TransformStamped.h>
#include <geometry_msgs/msg/Twist.h>
#include <nav_msgs/msg/Odometry.h>
#include <tf2_msgs/msg/TFMessage.h>

#include <chrono>
#include <cmath>

#include "alphanav/hardware/ir_sensors.hpp"
#include "alphanav/hardware/sim_hardware.hpp"
#include "alphanav/hardware/tb6612.hpp"
#include "alphanav/ros_conversions/conversions.hpp"
#include "alphanav/runtime/component.hpp"
#include "alphanav/runtime/errors.hpp"
#include "step_controller.hpp"

namespace alphanav::components {

class MotorStepController : public runtime::Node {
 public:
  explicit MotorStepController(runtime::NodeOptions options) : Node(std::move(options)) {
    StepParams p;
    p.max_linear = declare_parameter("max_linear", p.max_linear, {"[m/s]", 0.0, 5.0, {}});
    p.max_angular = declare_parameter("max_angular", p.max_angular, {"[rad/s]", 0.0, 20.0, {}});
    p.max_linear_accel = declare_parameter("max_linear_accel", p.max_linear_accel, {"[m/s^2]", 0.01, 100.0, {}});
    p.max_angular_accel = declare_parameter("max_angular_accel", p.max_angular_accel, {"[rad/s^2]", 0.01, 500.0, {}});
    p.step_duration = declare_parameter("step_duration", p.step_duration, {"pulse [s]", 0.005, 5.0, {}});
    p.step_pause = declare_parameter("step_pause", p.step_pause, {"pause between pulses [s]", 0.0, 5.0, {}});
    p.wheel_separation = declare_parameter("wheel_separation", p.wheel_separation, {"[m]", 0.01, 2.0, {}});
    p.max_wheel_speed = declare_parameter("max_wheel_speed", p.max_wheel_speed, {"at full duty [m/s]", 0.01, 10.0, {}});
    p.min_duty = declare_parameter("min_duty", p.min_duty, {"deadband", 0.0, 0.95, {}});
    p.trim_left = declare_parameter("trim_left", p.trim_left, {"left duty factor", 0.5, 1.5, {}});
    p.trim_right = declare_parameter("trim_right", p.trim_right, {"right duty factor", 0.5, 1.5, {}});
    p.rotation_duty_scale = declare_parameter("rotation_duty_scale", p.rotation_duty_scale, {"", 0.05, 1.0, {}});
    p.cmd_timeout = declare_parameter("cmd_timeout", p.cmd_timeout, {"[s]", 0.01, 10.0, {}});
    const double tick = declare_parameter("tick_period", 0.005, {"step machine period [s]", 0.001, 0.1, {}});
    const auto driver = declare_parameter<std::string>("driver", "sim", {"motor backend", {}, {}, {"sim", "tb6612"}});
    publish_tf_ = declare_parameter("publish_tf", false, {"also publish odom -> base_link on /tf"});
    odom_frame_ = declare_parameter<std::string>("odom_frame", "odom");
    base_frame_ = declare_parameter<std::string>("base_frame", "base_link");
    if (driver == "tb6612") {
      if (runtime::node_clock::time_scale() != 1.0)
        throw runtime::ConfigError("node " + fqn() + ": driver tb6612 drives real motors in wall time; time_scale " +
                                   std::to_string(runtime::node_clock::time_scale()) + " is for simulation only");
      hardware::Tb6612Config c;
      c.chip = declare_parameter<std::string>("tb6612.chip", c.chip, {"gpiochip0 on a Pi 4, gpiochip4 on a Pi 5"});
      auto pin = [&](const char* name, unsigned def) {
        return static_cast<unsigned>(declare_parameter<std::int64_t>(name, def, {"BCM line", 0.0, 511.0, {}}));
      };
      c.ain1 = pin("tb6612.ain1", c.ain1);
      c.ain2 = pin("tb6612.ain2", c.ain2);
      c.pwma = pin("tb6612.pwma", c.pwma);
      c.bin1 = pin("tb6612.bin1", c.bin1);
      c.bin2 = pin("tb6612.bin2", c.bin2);
      c.pwmb = pin("tb6612.pwmb", c.pwmb);
      c.left_is_channel_a = declare_parameter("tb6612.left_is_channel_a", c.left_is_channel_a);
      c.invert_left = declare_parameter("tb6612.invert_left", c.invert_left);
      c.invert_right = declare_parameter("tb6612.invert_right", c.invert_right);
      c.pwm_frequency = declare_parameter("tb6612.pwm_frequency", c.pwm_frequency, {"[Hz]", 10.0, 20000.0, {}});
      c.hw_pwm_chip = static_cast<int>(declare_parameter<std::int64_t>(
          "tb6612.hw_pwm_chip", -1, {"sysfs pwmchip for PWMA/PWMB (-1: software PWM)", -1.0, 64.0, {}}));
      c.hw_pwm_channel_a =
          static_cast<int>(declare_parameter<std::int64_t>("tb6612.hw_pwm_channel_a", 0, {"", 0.0, 64.0, {}}));
      c.hw_pwm_channel_b =
          static_cast<int>(declare_parameter<std::int64_t>("tb6612.hw_pwm_channel_b", 1, {"", 0.0, 64.0, {}}));
      try {
        driver_ = std::make_unique<hardware::Tb6612Driver>(c);
      } catch (const hardware::HardwareError& e) {
        throw runtime::ConfigError("node " + fqn() + ": driver tb6612: " + e.what());
      }
    } else {
      // The simulated motors' true model (what the calibration above tries to
      // match): declared here, where the backend is chosen, as tb6612.* is.
      // The simulator only attaches to the robot by name (its sim_robot).
      hardware::SimMotorParams sp;
      sp.max_wheel_speed = declare_parameter("sim.max_wheel_speed", p.max_wheel_speed,
                                             {"true speed at full duty [m/s]", 0.01, 10.0, {}});
      sp.deadband = declare_parameter("sim.deadband", p.min_duty, {"true deadband (duty)", 0.0, 0.95, {}});
      sp.time_constant = declare_parameter("sim.time_constant", sp.time_constant, {"[s]", 1e-4, 5.0, {}});
      sp.gain_left = declare_parameter("sim.gain_left", sp.gain_left, {"true/ideal left speed", 0.1, 2.0, {}});
      sp.gain_right = declare_parameter("sim.gain_right", sp.gain_right, {"true/ideal right speed", 0.1, 2.0, {}});
      sim_name_ = declare_parameter<std::string>("sim.robot", "alphabot2", {"the simulated robot to drive"});
      try {
        sim_owner_ = hardware::own_sim_motors(sim_name_, sp, "node " + fqn());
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
    const auto estop = declare_parameter<std::string>(
        "estop", "none", {"emergency stop input: the front IR sensors", {}, {}, {"none", "ir_gpio", "sim"}});
    if (estop == "ir_gpio") {
      const auto chip = declare_parameter<std::string>("estop_chip", "gpiochip0");
      const auto left =
          static_cast<unsigned>(declare_parameter<std::int64_t>("estop_left_line", 19, {"BCM", 0.0, 511.0, {}}));
      const auto right =
          static_cast<unsigned>(declare_parameter<std::int64_t>("estop_right_line", 16, {"BCM", 0.0, 511.0, {}}));
      try {
        estop_ = hardware::open_gpiod_ir_sensors(chip, left, right);
      } catch (const hardware::HardwareError& e) {
        throw runtime::ConfigError("node " + fqn() + ": estop ir_gpio: " + e.what());
      }
    } else if (estop == "sim") {
      sim_ir_ = hardware::sim_robot(sim_name_.empty() ? "alphabot2" : sim_name_).ir;
    }
    controller_ = std::make_unique<StepController>(p, *driver_);
    odom_pub_ = create_publisher<nav_msgs::msg::Odometry>("odom", runtime::QoS::default_profile());
    if (publish_tf_) tf_pub_ = create_publisher<tf2_msgs::msg::TFMessage>("/tf", runtime::QoS::default_profile());
    cmd_sub_ = create_subscription<geometry_msgs::msg::Twist>(
        "cmd_vel", runtime::QoS::default_profile(), [this](const geometry_msgs::msg::Twist& t) {
          if (!controller_->command(t.linear().x(), t.angular().z(), now()))
            throttled_.log(logger(), runtime::LogLevel::Warn, "nan", "ignoring a non-finite cmd_vel; motors off");
        });
    timer_ = create_timer(std::chrono::duration<double>(tick), [this] { on_tick(); });
  }

  ~MotorStepController() override { controller_->stop(); }
  void on_shutdown() override { controller_->stop(); }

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
    ExecutedStep s;
    if (!controller_->tick(now(), s)) return;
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
    o.header().frame_id(odom_frame_);
    o.child_frame_id(base_frame_);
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
      t.child_frame_id(base_frame_);
      t.transform().translation().x(x_);
      t.transform().translation().y(y_);
      t.transform().rotation(o.pose().pose().orientation());
      tf2_msgs::msg::TFMessage m;
      m.transforms({t});
      tf_pub_->publish(m);
    }
  }

  std::unique_ptr<hardware::MotorDriver> driver_;
  std::unique_ptr<StepController> controller_;
  std::unique_ptr<hardware::ObstacleSensors> estop_;
  std::string sim_name_;
  std::unique_ptr<hardware::SimMotorsOwnership> sim_owner_;
  std::shared_ptr<hardware::SimMotorDriver> sim_motors_;
  std::shared_ptr<hardware::SimObstacleSensors> sim_ir_;
  bool estopped_ = false;
  bool publish_tf_ = false;
  std::string odom_frame_, base_frame_;
  double x_ = 0, y_ = 0, yaw_ = 0, distance_ = 0, rotation_ = 0;
  runtime::ThrottledLog throttled_{std::chrono::seconds(5)};
  std::shared_ptr<runtime::Publisher<nav_msgs::msg::Odometry>> odom_pub_;
  std::shared_ptr<runtime::Publisher<tf2_msgs::msg::TFMessage>> tf_pub_;
  std::shared_ptr<runtime::Subscription<geometry_msgs::msg::Twist>> cmd_sub_;
  std::unique_ptr<runtime::Timer> timer_;
};

}  // namespace alphanav::components

ALPHANAV_REGISTER_COMPONENT(alphanav::components::MotorStepController, "motor_step_controller")

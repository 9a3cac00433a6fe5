// alphanav motor calibrate: drives a step pattern with the step controller and
// says what to measure to fit the calibration (max_wheel_speed, trim,
// wheel_separation). On the robot: --driver tb6612; on a laptop --driver sim
// shows the same pattern against the simulated motors.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "alphanav/hardware/sim_motor_driver.hpp"
#include "alphanav/hardware/tb6612.hpp"
#include "commands.hpp"
#include "options.hpp"
#include "step_controller.hpp"

namespace alphanav::cli {

int motor_command(const Args& args) {
  if (args.empty() || args[0] != "calibrate")
    throw UsageError("usage: alphanav motor calibrate --pattern forward|spin [--steps N] [--driver sim|tb6612] ...");
  const Options o(Args(args.begin() + 1, args.end()),
                  {"--pattern", "--steps", "--driver", "--chip", "--max-wheel-speed", "--wheel-separation",
                   "--min-duty", "--trim-left", "--trim-right", "--speed"},
                  {});
  const std::string pattern = o.get("--pattern", "forward");
  if (pattern != "forward" && pattern != "spin") throw UsageError("--pattern must be forward or spin");
  const int steps = static_cast<int>(o.integer("--steps", 20));
  if (steps < 1 || steps > 1000) throw UsageError("--steps must be 1..1000");
  components::StepParams p;
  p.max_wheel_speed = o.number("--max-wheel-speed", p.max_wheel_speed);
  p.wheel_separation = o.number("--wheel-separation", p.wheel_separation);
  p.min_duty = o.number("--min-duty", p.min_duty);
  p.trim_left = o.number("--trim-left", p.trim_left);
  p.trim_right = o.number("--trim-right", p.trim_right);
  p.max_linear_accel = 100;  // calibration wants constant pulses
  p.max_angular_accel = 1000;
  const double speed = o.number("--speed", pattern == "forward" ? 0.15 : 1.5);  // [m/s] or [rad/s]
  std::unique_ptr<hardware::MotorDriver> driver;
  hardware::SimMotorDriver* sim = nullptr;
  const std::string which = o.get("--driver", "sim");
  if (which == "tb6612") {
    hardware::Tb6612Config c;
    c.chip = o.get("--chip", c.chip);
    driver = std::make_unique<hardware::Tb6612Driver>(c);
  } else if (which == "sim") {
    hardware::SimMotorParams sp;
    sp.max_wheel_speed = p.max_wheel_speed;
    sp.deadband = p.min_duty;
    auto s = std::make_unique<hardware::SimMotorDriver>(sp);
    sim = s.get();
    driver = std::move(s);
  } else {
    throw UsageError("--driver must be sim or tb6612");
  }
  components::StepController controller(p, *driver);
  const double v = pattern == "forward" ? speed : 0.0, w = pattern == "spin" ? speed : 0.0;
  std::printf("driving %d %s steps (%.3f %s, pulse %.3f s, pause %.3f s) on the %s driver...\n", steps, pattern.c_str(),
              speed, pattern == "forward" ? "m/s" : "rad/s", p.step_duration, p.step_pause, which.c_str());
  double dist = 0, angle = 0, sim_dist = 0, sim_angle = 0;
  int done = 0;
  const auto t0 = std::chrono::steady_clock::now();
  auto now = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  while (done < steps) {
    const double t = now();
    controller.command(v, w, t);
    components::ExecutedStep s;
    if (controller.tick(t, s)) {
      ++done;
      dist += s.v * s.duration;
      angle += s.w * s.duration;
    }
    if (sim) {
      sim->advance(0.002);
      double l, r;
      sim->wheel_speeds(l, r);
      sim_dist += (l + r) / 2 * 0.002;
      sim_angle += (r - l) / p.wheel_separation * 0.002;
    }
    std::this_thread::sleep_until(std::chrono::steady_clock::now() + std::chrono::milliseconds(2));
  }
  controller.stop();
  if (pattern == "forward") {
    std::printf("by the calibration the robot went %.3f m straight ahead.\n", dist);
    if (sim) std::printf("the simulated motors went %.3f m.\n", sim_dist);
    std::printf(
        "measure the distance d [m] and the sideways drift:\n"
        "  max_wheel_speed := %.4f * %.3f / d\n"
        "  drifting left means the right wheel is faster: lower trim_right (or raise trim_left) by about\n"
        "  drift_angle_rad * wheel_separation / (2 * d) per unit of duty, and repeat.\n",
        p.max_wheel_speed, dist);
  } else {
    std::printf("by the calibration the robot turned %.1f deg in place.\n", angle * 180 / M_PI);
    if (sim) std::printf("the simulated motors turned %.1f deg.\n", sim_angle * 180 / M_PI);
    std::printf("measure the angle a [deg]:\n  wheel_separation := %.4f * %.1f / a\n", p.wheel_separation,
                angle * 180 / M_PI);
  }
  return 0;
}

}  // namespace alphanav::cli

// alphanav motor calibrate: drives a step pattern with the step controller and
// says what to measure to fit the calibration (max_wheel_speed, trim,
// wheel_separation). On the robot: --driver tb6612; on a laptop --driver sim
// shows the same pattern against the simulated motors.
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <thread>

#include "alphanav/hardware/sim_motor_driver.hpp"
#include "alphanav/hardware/tb6612.hpp"
#include "alphanav/hardware/trace_motor_driver.hpp"
#include "commands.hpp"
#include "options.hpp"
#include "step_controller.hpp"

namespace alphanav::cli {
namespace {

constexpr const char* kCalibrateUsage =
    "usage: alphanav motor calibrate --pattern forward|spin [--steps N] [--driver sim|tb6612|trace] [--speed S]\n"
    "       [--max-wheel-speed V] [--wheel-separation L] [--min-duty D] [--trim-left T] [--trim-right T]\n"
    "       [--trace-out FILE.csv] (the trace driver records every duty change there)";

// SIGINT/SIGTERM while the pattern drives: the loop ends and the motors stop.
volatile std::sig_atomic_t g_stop_signal = 0;
void on_signal(int sig) {
  g_stop_signal = sig;
}

// Restores the previous handlers when the command ends, however it ends.
class SignalScope {
 public:
  SignalScope() {
    g_stop_signal = 0;
    old_int_ = std::signal(SIGINT, on_signal);
    old_term_ = std::signal(SIGTERM, on_signal);
  }
  ~SignalScope() {
    std::signal(SIGINT, old_int_);
    std::signal(SIGTERM, old_term_);
  }
  SignalScope(const SignalScope&) = delete;
  SignalScope& operator=(const SignalScope&) = delete;

 private:
  void (*old_int_)(int) = SIG_DFL;
  void (*old_term_)(int) = SIG_DFL;
};

// Motors off on every way out of the command (return, exception), said at INFO.
class MotorsOffGuard {
 public:
  explicit MotorsOffGuard(hardware::MotorDriver& driver) : driver_(driver) {}
  ~MotorsOffGuard() {
    driver_.stop();
    std::fprintf(stderr, "[INFO] [motor calibrate]: motors stopped (both duties 0)\n");
  }
  MotorsOffGuard(const MotorsOffGuard&) = delete;
  MotorsOffGuard& operator=(const MotorsOffGuard&) = delete;

 private:
  hardware::MotorDriver& driver_;
};

}  // namespace

int motor_command(const Args& args) {
  if (args.empty() || args[0] != "calibrate") throw UsageError(kCalibrateUsage);
  const Options o(Args(args.begin() + 1, args.end()),
                  {"--pattern", "--steps", "--driver", "--chip", "--max-wheel-speed", "--wheel-separation",
                   "--min-duty", "--trim-left", "--trim-right", "--speed", "--trace-out"},
                  {});
  if (!o.has("--pattern")) throw UsageError(std::string("--pattern is required\n") + kCalibrateUsage);
  const std::string pattern = o.get("--pattern", "");
  if (pattern != "forward" && pattern != "spin")
    throw UsageError("--pattern must be forward or spin (got '" + pattern + "')");
  const long long steps_given = o.integer("--steps", 20);
  if (steps_given < 1 || steps_given > 1000)
    throw UsageError("--steps must be 1..1000 (got " + std::to_string(steps_given) + ")");
  const int steps = static_cast<int>(steps_given);
  components::StepParams p;
  // The ranges motor_step_controller declares for the same parameters.
  p.max_wheel_speed = o.number_in("--max-wheel-speed", p.max_wheel_speed, 0.01, 10.0, "[m/s]");
  p.wheel_separation = o.number_in("--wheel-separation", p.wheel_separation, 0.01, 2.0, "[m]");
  p.min_duty = o.number_in("--min-duty", p.min_duty, 0.0, 0.95, "(duty)");
  p.trim_left = o.number_in("--trim-left", p.trim_left, 0.5, 1.5, "(duty factor)");
  p.trim_right = o.number_in("--trim-right", p.trim_right, 0.5, 1.5, "(duty factor)");
  p.max_linear_accel = 100;  // calibration wants constant pulses
  p.max_angular_accel = 1000;
  // The step controller clamps to max_linear / max_angular: a faster pattern would not be what it says.
  const bool forward = pattern == "forward";
  const double limit = forward ? p.max_linear : p.max_angular;
  const double speed = o.number_in("--speed", forward ? 0.15 : 1.5, -limit, limit, forward ? "[m/s]" : "[rad/s]");
  if (speed == 0.0) throw UsageError("--speed must not be 0 (nothing would move)");
  const std::string trace_out = o.get("--trace-out", "");
  hardware::TraceMotorDriver* trace = nullptr;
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
  } else if (which == "trace") {
    auto t = std::make_unique<hardware::TraceMotorDriver>();
    trace = t.get();
    driver = std::move(t);
  } else {
    throw UsageError("--driver must be sim, tb6612 or trace (got '" + which + "')");
  }
  if (!trace_out.empty() && trace == nullptr) throw UsageError("--trace-out goes with --driver trace");
  // Written last, after the guard below has stopped the motors: the file shows the final zero.
  struct TraceWriter {
    hardware::TraceMotorDriver* trace;
    std::string path;
    ~TraceWriter() {
      if (trace == nullptr || path.empty()) return;
      std::ofstream out(path);
      out << "t,left,right\n";
      for (const auto& e : trace->trace()) out << e.t << "," << e.left << "," << e.right << "\n";
      if (!out) std::fprintf(stderr, "[ERROR] [motor calibrate]: cannot write the trace to %s\n", path.c_str());
    }
  } trace_writer{trace, trace_out};
  const MotorsOffGuard motors_off(*driver);
  const SignalScope signals;
  components::StepController controller(p, *driver);
  const double v = pattern == "forward" ? speed : 0.0, w = pattern == "spin" ? speed : 0.0;
  std::printf("driving %d %s steps (%.3f %s, pulse %.3f s, pause %.3f s) on the %s driver...\n", steps, pattern.c_str(),
              speed, pattern == "forward" ? "m/s" : "rad/s", p.step_duration, p.step_pause, which.c_str());
  std::fflush(stdout);  // a supervisor (or a test) waits for this line before it may interrupt
  double dist = 0, angle = 0, sim_dist = 0, sim_angle = 0;
  int done = 0;
  const auto t0 = std::chrono::steady_clock::now();
  auto now = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  while (done < steps && g_stop_signal == 0) {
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
  if (g_stop_signal != 0) {
    std::printf("stopped by signal %d after %d of %d steps.\n", static_cast<int>(g_stop_signal), done, steps);
    return 128 + static_cast<int>(g_stop_signal);
  }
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

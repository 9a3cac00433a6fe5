// cmd_vel → duty/time patterns through the trace driver, with simulated time.
#include <catch2/catch.hpp>

#include "alphanav/hardware/sim_motor_driver.hpp"
#include "alphanav/hardware/trace_motor_driver.hpp"
#include "step_controller.hpp"

using namespace alphanav;
using components::ExecutedStep;
using components::StepController;
using components::StepParams;

namespace {
struct Rig {
  double t = 0;
  hardware::TraceMotorDriver trace;
  StepParams p;
  std::unique_ptr<StepController> c;
  std::vector<ExecutedStep> steps;
  explicit Rig(StepParams params = {}) : p(params) {
    trace.set_clock([this] { return t; });
    c = std::make_unique<StepController>(p, trace);
  }
  void run_until(double end, double v, double w, double cmd_every = 0.1) {
    double next_cmd = t;
    for (; t < end - 1e-12; t += 0.001) {
      if (cmd_every > 0 && t >= next_cmd - 1e-12) {
        c->command(v, w, t);
        next_cmd += cmd_every;
      }
      ExecutedStep s;
      if (c->tick(t, s)) steps.push_back(s);
    }
  }
};
}  // namespace

TEST_CASE("forward: pulses of step_duration at the calibrated duty, then pauses") {
  Rig r;
  r.run_until(0.6, 0.2, 0.0);
  const auto tr = r.trace.trace();
  REQUIRE(tr.size() >= 6);
  // duty = min_duty + (1 − min_duty)·|s|/max_wheel_speed = 0.2 + 0.8·0.2/0.5 (after the acceleration ramp)
  const double full = 0.2 + 0.8 * 0.2 / 0.5;
  CHECK(tr[0].t == Approx(0.0));
  CHECK(tr[0].left > 0);
  CHECK(tr[0].left == Approx(tr[0].right));
  CHECK(tr[1].left == 0.0);
  CHECK(tr[1].t - tr[0].t == Approx(0.1).margin(0.0015));   // the pulse
  CHECK(tr[2].t - tr[1].t == Approx(0.05).margin(0.0015));  // the pause
  CHECK(tr.back().left <= full + 1e-9);
  bool reached = false;
  for (const auto& e : tr) reached = reached || std::abs(e.left - full) < 1e-9;
  CHECK(reached);
}

TEST_CASE("the acceleration limit ramps the speed pulse by pulse") {
  StepParams p;
  p.max_linear_accel = 0.5;  // per 0.15 s step: +0.075 m/s
  Rig r(p);
  r.run_until(0.5, 0.3, 0.0);
  REQUIRE(r.steps.size() >= 3);
  CHECK(r.steps[0].v < r.steps[1].v);
  CHECK(r.steps[1].v < r.steps[2].v);
  CHECK(r.steps[0].v == Approx(0.075).margin(1e-6));
}

TEST_CASE("backward, turn in place (slower), arc, and clamping") {
  Rig back;
  back.run_until(0.05, -0.2, 0.0);
  CHECK(back.trace.trace()[0].left < 0);
  CHECK(back.trace.trace()[0].right < 0);

  StepParams p;
  p.max_angular_accel = 100;
  Rig spin(p);
  spin.run_until(0.05, 0.0, 2.0);
  const auto s = spin.trace.trace()[0];
  CHECK(s.left < 0);
  CHECK(s.right > 0);
  CHECK(-s.left == Approx(s.right));
  // wheel speed 2·0.044 = 0.088 m/s, × rotation_duty_scale 0.6, above the 0.2 deadband
  CHECK(s.right == Approx(0.2 + 0.8 * 0.088 * 0.6 / 0.5));

  StepParams q;
  q.max_linear_accel = 100;
  q.max_angular_accel = 100;
  Rig arc(q);
  arc.run_until(0.05, 0.2, 1.0);
  CHECK(arc.trace.trace()[0].right > arc.trace.trace()[0].left);
  CHECK(arc.trace.trace()[0].left > 0);

  Rig fast(q);
  fast.run_until(0.05, 5.0, 0.0);  // clamped to max_linear 0.3 → duty 0.2 + 0.8·0.6
  CHECK(fast.trace.trace()[0].left == Approx(0.2 + 0.8 * 0.6));
}

TEST_CASE("watchdog: a stale command stops the motors within one tick of cmd_timeout") {
  Rig r;
  r.c->command(0.2, 0.0, 0.0);
  ExecutedStep s;
  double off_at = -1;
  for (r.t = 0; r.t < 1.5; r.t += 0.001) {
    r.c->tick(r.t, s);  // no more commands after t = 0
    const auto tr = r.trace.trace();
    if (tr.back().left == 0.0 && r.t > 0.5 && off_at < 0) off_at = tr.back().t;
  }
  const auto tr = r.trace.trace();
  CHECK(tr.back().left == 0.0);
  CHECK(tr.back().t <= 0.5 + 0.001 + 1e-9);  // ≤ cmd_timeout + one tick
  for (const auto& e : tr)
    if (e.t > 0.501) CHECK(e.left == 0.0);
}

TEST_CASE("a zero Twist stops at once, NaN is rejected, the newest command wins") {
  Rig r;
  r.run_until(0.05, 0.2, 0.0);
  REQUIRE(r.c->moving());
  r.c->command(0.0, 0.0, r.t);
  CHECK_FALSE(r.c->moving());
  CHECK(r.trace.trace().back().left == 0.0);
  CHECK(r.trace.trace().back().t == Approx(r.t));
  r.run_until(0.3, 0.2, 0.0);
  REQUIRE(r.c->moving());
  CHECK_FALSE(r.c->command(std::nan(""), 0.0, r.t));
  CHECK(r.trace.trace().back().left == 0.0);
  CHECK_FALSE(r.c->command(0.1, INFINITY, r.t));
  // Many commands between two steps: only the last one counts.
  Rig q;
  for (int i = 0; i < 100; ++i) q.c->command(i % 2 ? 0.3 : -0.3, 0.0, 0.0);
  q.c->command(0.1, 0.0, 0.0);
  ExecutedStep s;
  q.c->tick(0.0, s);
  CHECK(q.trace.trace()[0].left > 0);
}

TEST_CASE("stop() and destruction leave the motors off") {
  hardware::TraceMotorDriver trace;
  {
    StepController c({}, trace);
    c.command(0.2, 0.0, 0.0);
    ExecutedStep s;
    c.tick(0.0, s);
    REQUIRE(trace.trace().back().left != 0.0);
  }
  CHECK(trace.trace().back().left == 0.0);
  CHECK(trace.trace().back().right == 0.0);
}

TEST_CASE("dead-reckoned steps match the simulated motors within 5 %") {
  // The calibration matches the sim's motor model (max speed, deadband); the
  // remaining difference is the motors' time constant at each pulse edge.
  hardware::SimMotorParams mp;
  mp.max_wheel_speed = 0.5;
  mp.deadband = 0.2;
  mp.time_constant = 0.002;
  hardware::SimMotorDriver sim(mp);
  StepController c({}, sim);
  double x_sim = 0, th_sim = 0, x_odo = 0, th_odo = 0;
  for (double t = 0; t < 3.0; t += 0.001) {
    c.command(0.2, 0.5, t);
    ExecutedStep s;
    if (c.tick(t, s)) {
      x_odo += s.v * s.duration;
      th_odo += s.w * s.duration;
    }
    sim.advance(0.001);
    double l, r;
    sim.wheel_speeds(l, r);
    x_sim += (l + r) / 2 * 0.001;
    th_sim += (r - l) / 0.088 * 0.001;
  }
  REQUIRE(x_sim > 0.2);
  CHECK(x_odo == Approx(x_sim).epsilon(0.05));
  CHECK(th_odo == Approx(th_sim).epsilon(0.05));
}

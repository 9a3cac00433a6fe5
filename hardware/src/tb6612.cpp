#include "alphanav/hardware/tb6612.hpp"

#include <chrono>
#include <cmath>

namespace alphanav::hardware {

Tb6612Driver::Tb6612Driver(Tb6612Config config, const OutputLinesFactory& open) : config_(std::move(config)) {
  if (!(config_.pwm_frequency >= 10.0 && config_.pwm_frequency <= 20000.0))
    throw HardwareError("pwm_frequency " + std::to_string(config_.pwm_frequency) + " Hz is outside 10..20000 Hz");
  lines_ = open(config_.chip, {config_.ain1, config_.ain2, config_.pwma, config_.bin1, config_.bin2, config_.pwmb});
  lines_->set_values(std::vector<int>(6, 0));
  if (config_.hw_pwm_chip >= 0) {
    hw_a_ = std::make_unique<SysfsPwmChannel>(config_.hw_pwm_chip, config_.hw_pwm_channel_a, config_.pwm_frequency,
                                              config_.sysfs_pwm_root);
    hw_b_ = std::make_unique<SysfsPwmChannel>(config_.hw_pwm_chip, config_.hw_pwm_channel_b, config_.pwm_frequency,
                                              config_.sysfs_pwm_root);
    return;  // no software PWM thread: the direction pins are set in set()
  }
  thread_ = std::thread([this] { pwm_loop(); });
}

Tb6612Driver::~Tb6612Driver() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    running_ = false;
    duty_a_ = duty_b_ = 0;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
  if (hw_a_) {
    hw_a_->set_duty(0);
    hw_b_->set_duty(0);
  }
  lines_->set_values(std::vector<int>(6, 0));  // both motors off, whatever happened before
}

void Tb6612Driver::set(double left, double right) {
  left = safe_duty(left);
  right = safe_duty(right);
  if (config_.invert_left) left = -left;
  if (config_.invert_right) right = -right;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    duty_a_ = config_.left_is_channel_a ? left : right;
    duty_b_ = config_.left_is_channel_a ? right : left;
    if (hw_a_) {
      // Hardware PWM: direction on the GPIO lines (PWM lines held low), duty in sysfs.
      auto v = levels(false, false);
      lines_->set_values(v);
      hw_a_->set_duty(duty_a_);
      hw_b_->set_duty(duty_b_);
    }
  }
  cv_.notify_all();
}

void Tb6612Driver::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    duty_a_ = duty_b_ = 0;
    lines_->set_values(std::vector<int>(6, 0));  // at once, not at the next PWM edge
    if (hw_a_) {
      hw_a_->set_duty(0);
      hw_b_->set_duty(0);
    }
  }
  cv_.notify_all();
}

// Levels for AIN1, AIN2, PWMA, BIN1, BIN2, PWMB. Forward (duty > 0) is IN1 = 0,
// IN2 = 1 as Waveshare's forward(); zero duty brakes to "all low" (stop()).
std::vector<int> Tb6612Driver::levels(bool pwm_a_on, bool pwm_b_on) const {
  auto dir = [](double d, int& in1, int& in2) {
    in1 = d < 0 ? 1 : 0;
    in2 = d > 0 ? 1 : 0;
  };
  std::vector<int> v(6, 0);
  dir(duty_a_, v[0], v[1]);
  dir(duty_b_, v[3], v[4]);
  v[2] = pwm_a_on && duty_a_ != 0 ? 1 : 0;
  v[5] = pwm_b_on && duty_b_ != 0 ? 1 : 0;
  return v;
}

void Tb6612Driver::pwm_loop() {
  using clock = std::chrono::steady_clock;
  const auto period =
      std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(1.0 / config_.pwm_frequency));
  auto cycle = clock::now();
  std::unique_lock<std::mutex> lock(mutex_);
  while (running_) {
    if (duty_a_ == 0 && duty_b_ == 0) {
      lines_->set_values(std::vector<int>(6, 0));
      cv_.wait(lock, [&] { return !running_ || duty_a_ != 0 || duty_b_ != 0; });
      cycle = clock::now();
      continue;
    }
    const double a = std::abs(duty_a_), b = std::abs(duty_b_);
    // One period: both PWM pins on, each off at its duty, then wait out the period.
    lines_->set_values(levels(true, true));
    const double first = std::min(a, b), second = std::max(a, b);
    const auto off1 = cycle + std::chrono::duration_cast<clock::duration>(period * first);
    const auto off2 = cycle + std::chrono::duration_cast<clock::duration>(period * second);
    cycle += period;
    if (first < 1.0) {
      if (cv_.wait_until(lock, off1, [&] { return !running_; })) break;
      lines_->set_values(levels(a > first, b > first));
    }
    if (second < 1.0) {
      if (cv_.wait_until(lock, off2, [&] { return !running_; })) break;
      lines_->set_values(levels(false, false));
    }
    if (cv_.wait_until(lock, cycle, [&] { return !running_; })) break;
    if (clock::now() > cycle + period) cycle = clock::now();  // fell behind (suspended): resynchronise
  }
}

}  // namespace alphanav::hardware

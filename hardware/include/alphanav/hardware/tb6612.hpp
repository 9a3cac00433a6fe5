// The AlphaBot2's TB6612FNG motor driver on GPIO, with software PWM.
//
// Pins (BCM), from Waveshare's AlphaBot2.py demo: AIN1 12, AIN2 13, PWMA 6,
// BIN1 20, BIN2 21, PWMB 26; its forward() sets AIN1 = 0, AIN2 = 1 (and BIN1 =
// 0, BIN2 = 1) with 500 Hz PWM on PWMA/PWMB; stop() zeroes the PWM and both
// direction pins. Which channel is the left wheel, and each side's direction,
// are configurable (Waveshare's own material disagrees).
//
// Software PWM: one thread, absolute deadlines (sleep_until), so jitter does
// not accumulate; at the default 500 Hz the period is 2 ms and Linux wake-up
// jitter (≈ 50–100 µs on a Pi 4 without RT) limits duty resolution to about
// 5 %. The Pi's hardware PWM pins (12/13/18/19) are not the speed pins here.
#pragma once

#include <array>
#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "alphanav/hardware/motor_driver.hpp"
#include "alphanav/hardware/output_lines.hpp"
#include "alphanav/hardware/sysfs_pwm.hpp"

namespace alphanav::hardware {

struct Tb6612Config {
  std::string chip = "gpiochip0";
  unsigned ain1 = 12, ain2 = 13, pwma = 6;
  unsigned bin1 = 20, bin2 = 21, pwmb = 26;
  bool left_is_channel_a = true;
  bool invert_left = false, invert_right = false;
  double pwm_frequency = 500.0;  ///< [Hz]
  /// Hardware PWM instead of the software thread: sysfs pwmchip and channels
  /// for PWMA and PWMB (-1: software PWM on the pwma/pwmb GPIO lines).
  int hw_pwm_chip = -1, hw_pwm_channel_a = 0, hw_pwm_channel_b = 1;
  std::string sysfs_pwm_root = "/sys/class/pwm";
};

class Tb6612Driver : public MotorDriver {
 public:
  /// Lines are requested in the order AIN1, AIN2, PWMA, BIN1, BIN2, PWMB.
  Tb6612Driver(Tb6612Config config, const OutputLinesFactory& open = open_gpiod_lines);
  ~Tb6612Driver() override;
  void set(double left, double right) override;
  void stop() override;

 private:
  void pwm_loop();
  std::vector<int> levels(bool pwm_a_on, bool pwm_b_on) const;
  Tb6612Config config_;
  std::unique_ptr<OutputLines> lines_;
  std::unique_ptr<SysfsPwmChannel> hw_a_, hw_b_;  // hardware PWM, when configured
  std::mutex mutex_;
  std::condition_variable cv_;
  double duty_a_ = 0, duty_b_ = 0;  // signed, per channel (after side mapping and inversion)
  bool running_ = true;
  std::thread thread_;
};

}  // namespace alphanav::hardware

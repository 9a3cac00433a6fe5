// Hardware PWM through the kernel's sysfs interface (/sys/class/pwm), where a
// PWM overlay is enabled (e.g. `dtoverlay=pwm-2chan` on a Pi: GPIO 18/19 or
// 12/13). On the AlphaBot2 the speed pins (6, 26) have no hardware PWM, so this
// needs rewiring PWMA/PWMB to PWM-capable pins; it gives jitter-free PWM at any
// frequency instead of the software thread.
#pragma once

#include <string>

namespace alphanav::hardware {

class SysfsPwmChannel {
 public:
  /// Exports `channel` of /sys/class/pwm/pwmchip<chip> (under `root`, for
  /// tests), sets the period and enables it at duty 0. Throws HardwareError.
  SysfsPwmChannel(int chip, int channel, double frequency, const std::string& root = "/sys/class/pwm");
  ~SysfsPwmChannel();  // duty 0, disabled, unexported
  SysfsPwmChannel(const SysfsPwmChannel&) = delete;
  SysfsPwmChannel& operator=(const SysfsPwmChannel&) = delete;
  /// Duty in [0, 1] (NaN → 0).
  void set_duty(double duty);

 private:
  void write(const std::string& file, const std::string& value) const;
  std::string chip_dir_, dir_;
  int channel_;
  long period_ns_;
};

}  // namespace alphanav::hardware

#include "alphanav/hardware/sysfs_pwm.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>

#include "alphanav/hardware/motor_driver.hpp"

namespace alphanav::hardware {

SysfsPwmChannel::SysfsPwmChannel(int chip, int channel, double frequency, const std::string& root)
    : chip_dir_(root + "/pwmchip" + std::to_string(chip)),
      dir_(chip_dir_ + "/pwm" + std::to_string(channel)),
      channel_(channel) {
  if (!(frequency >= 1.0 && frequency <= 1e6))
    throw HardwareError("PWM frequency " + std::to_string(frequency) + " Hz is outside 1..1e6 Hz");
  period_ns_ = static_cast<long>(std::lround(1e9 / frequency));
  if (!std::filesystem::is_directory(chip_dir_))
    throw HardwareError(chip_dir_ +
                        " does not exist: enable a PWM overlay (e.g. dtoverlay=pwm-2chan in "
                        "/boot/firmware/config.txt) or use the software PWM");
  if (!std::filesystem::is_directory(dir_)) write(chip_dir_ + "/export", std::to_string(channel));
  // The kernel creates pwmN asynchronously after export.
  for (int i = 0; i < 100 && !std::filesystem::exists(dir_ + "/period"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  write(dir_ + "/duty_cycle", "0");
  write(dir_ + "/period", std::to_string(period_ns_));
  write(dir_ + "/enable", "1");
}

SysfsPwmChannel::~SysfsPwmChannel() {
  try {
    write(dir_ + "/duty_cycle", "0");
    write(dir_ + "/enable", "0");
    write(chip_dir_ + "/unexport", std::to_string(channel_));
  } catch (...) {
  }
}

void SysfsPwmChannel::set_duty(double duty) {
  duty = std::abs(safe_duty(duty));
  write(dir_ + "/duty_cycle", std::to_string(static_cast<long>(std::lround(duty * static_cast<double>(period_ns_)))));
}

void SysfsPwmChannel::write(const std::string& file, const std::string& value) const {
  std::ofstream out(file);
  if (!out)
    throw HardwareError("cannot write " + file + " (permissions? the user needs write access to /sys/class/pwm)");
  out << value;
  if (!out.flush()) throw HardwareError("writing '" + value + "' to " + file + " failed");
}

}  // namespace alphanav::hardware

#include <gpiod.hpp>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "alphanav/hardware/motor_driver.hpp"
#include "alphanav/hardware/output_lines.hpp"

namespace alphanav::hardware {
namespace {

class GpiodLines : public OutputLines {
 public:
  GpiodLines(const std::string& chip_name, const std::vector<unsigned>& offsets) {
    try {
      chip_.open(chip_name, gpiod::chip::OPEN_LOOKUP);
    } catch (const std::exception& e) {
      throw HardwareError("cannot open GPIO chip '" + chip_name + "': " + e.what() +
                          " (is this a Raspberry Pi? gpiochip0 on a Pi 4, gpiochip4 on a Pi 5; the user needs the "
                          "gpio group or root; in docker pass --device /dev/" +
                          chip_name + ")");
    }
    for (unsigned o : offsets) {
      if (o >= chip_.num_lines())
        throw HardwareError("GPIO chip '" + chip_name + "' has " + std::to_string(chip_.num_lines()) +
                            " lines, there is no line " + std::to_string(o));
    }
    std::vector<unsigned int> off(offsets.begin(), offsets.end());
    lines_ = chip_.get_lines(off);
    try {
      lines_.request({"alphanav", gpiod::line_request::DIRECTION_OUTPUT, 0}, std::vector<int>(offsets.size(), 0));
    } catch (const std::exception& e) {
      throw HardwareError("cannot request GPIO lines on '" + chip_name + "': " + e.what() +
                          " (another process holds them? check with `gpioinfo " + chip_name + "`)");
    }
  }
  ~GpiodLines() override {
    try {
      lines_.set_values(std::vector<int>(lines_.size(), 0));
      lines_.release();
    } catch (...) {
    }
  }
  void set_values(const std::vector<int>& values) override { lines_.set_values(values); }

 private:
  gpiod::chip chip_;
  gpiod::line_bulk lines_;
};

}  // namespace

std::unique_ptr<OutputLines> open_gpiod_lines(const std::string& chip, const std::vector<unsigned>& offsets) {
  return std::make_unique<GpiodLines>(chip, offsets);
}

}  // namespace alphanav::hardware

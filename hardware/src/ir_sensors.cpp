#include <gpiod.hpp>

#include "alphanav/hardware/ir_sensors.hpp"
#include "alphanav/hardware/motor_driver.hpp"

namespace alphanav::hardware {
namespace {

class GpiodIrSensors : public ObstacleSensors {
 public:
  GpiodIrSensors(const std::string& chip_name, unsigned left, unsigned right) {
    try {
      chip_.open(chip_name, gpiod::chip::OPEN_LOOKUP);
      lines_ = chip_.get_lines({left, right});
      lines_.request({"alphanav-ir", gpiod::line_request::DIRECTION_INPUT, 0});
    } catch (const std::exception& e) {
      throw HardwareError("cannot open the IR sensor lines " + std::to_string(left) + "/" + std::to_string(right) +
                          " on GPIO chip '" + chip_name + "': " + e.what() +
                          " (gpio group or root needed; in docker pass --device /dev/" + chip_name + ")");
    }
  }
  bool obstacle() override {
    const auto v = lines_.get_values();
    return v[0] == 0 || v[1] == 0;  // active low
  }

 private:
  gpiod::chip chip_;
  gpiod::line_bulk lines_;
};

}  // namespace

std::unique_ptr<ObstacleSensors> open_gpiod_ir_sensors(const std::string& chip, unsigned left, unsigned right) {
  return std::make_unique<GpiodIrSensors>(chip, left, right);
}

}  // namespace alphanav::hardware

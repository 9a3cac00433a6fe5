// The AlphaBot2's front IR obstacle sensors (ST188 through an LM393: inputs
// with pull-up, 0 = obstacle) as an emergency stop. BCM lines: DR 16 (right),
// DL 19 (left). The libgpiod backend and a simulated twin share one interface.
#pragma once

#include <atomic>
#include <memory>
#include <string>

namespace alphanav::hardware {

class ObstacleSensors {
 public:
  virtual ~ObstacleSensors() = default;
  /// True while either sensor sees something close ahead.
  virtual bool obstacle() = 0;
};

/// libgpiod 1.6: requests `left`/`right` as inputs; HardwareError on failure.
std::unique_ptr<ObstacleSensors> open_gpiod_ir_sensors(const std::string& chip, unsigned left = 19,
                                                       unsigned right = 16);

/// The simulator's twin: whatever it last set.
class SimObstacleSensors : public ObstacleSensors {
 public:
  bool obstacle() override { return blocked_.load(); }
  void set(bool blocked) { blocked_.store(blocked); }

 private:
  std::atomic<bool> blocked_{false};
};

}  // namespace alphanav::hardware

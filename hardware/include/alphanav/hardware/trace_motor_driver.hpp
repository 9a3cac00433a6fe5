// Records every change of the commanded duties with its time, for tests.
#pragma once

#include <chrono>
#include <functional>
#include <mutex>
#include <vector>

#include "alphanav/hardware/motor_driver.hpp"

namespace alphanav::hardware {

class TraceMotorDriver : public MotorDriver {
 public:
  struct Entry {
    double t;  ///< [s] as given by the clock (set_clock) or steady time
    double left, right;
  };
  void set(double left, double right) override {
    std::lock_guard<std::mutex> lock(m_);
    left = safe_duty(left);
    right = safe_duty(right);
    if (!trace_.empty() && trace_.back().left == left && trace_.back().right == right) return;
    trace_.push_back({now(), left, right});
  }
  void stop() override { set(0, 0); }
  /// Times entries with `clock()` instead of the steady clock.
  void set_clock(std::function<double()> clock) {
    std::lock_guard<std::mutex> lock(m_);
    clock_ = std::move(clock);
  }
  std::vector<Entry> trace() const {
    std::lock_guard<std::mutex> lock(m_);
    return trace_;
  }

 private:
  double now() const {
    if (clock_) return clock_();
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  }
  mutable std::mutex m_;
  std::function<double()> clock_;
  std::vector<Entry> trace_;
};

}  // namespace alphanav::hardware

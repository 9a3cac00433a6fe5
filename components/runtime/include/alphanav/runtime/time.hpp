// A point in node time (ROS time: what stamps carry), as rclcpp::Time is: the
// value Node::now() returns. Node time is the process' node clock
// (runtime/clock.hpp); components take it from their node, never from the
// clock directly, so that what "now" means is the runtime's decision.
#pragma once

#include <builtin_interfaces/msg/Time.h>

#include <chrono>
#include <cstdint>

namespace alphanav::runtime {

class Time {
 public:
  constexpr Time() = default;
  /// `ns` [ns since the Unix epoch].
  constexpr explicit Time(std::int64_t ns) : ns_(ns) {}
  static Time from_msg(const builtin_interfaces::msg::Time& t) {
    return Time(static_cast<std::int64_t>(t.sec()) * 1'000'000'000 + static_cast<std::int64_t>(t.nanosec()));
  }

  /// [ns since the Unix epoch]
  constexpr std::int64_t nanoseconds() const { return ns_; }
  /// [s since the Unix epoch]
  constexpr double seconds() const { return static_cast<double>(ns_) * 1e-9; }
  builtin_interfaces::msg::Time to_msg() const {
    builtin_interfaces::msg::Time out;
    // Floor division: a time before the epoch keeps nanosec in [0, 1e9).
    std::int64_t sec = ns_ / 1'000'000'000, nsec = ns_ % 1'000'000'000;
    if (nsec < 0) {
      nsec += 1'000'000'000;
      --sec;
    }
    out.sec(static_cast<std::int32_t>(sec));
    out.nanosec(static_cast<std::uint32_t>(nsec));
    return out;
  }

  friend constexpr bool operator<(Time a, Time b) { return a.ns_ < b.ns_; }
  friend constexpr bool operator<=(Time a, Time b) { return a.ns_ <= b.ns_; }
  friend constexpr bool operator>(Time a, Time b) { return a.ns_ > b.ns_; }
  friend constexpr bool operator>=(Time a, Time b) { return a.ns_ >= b.ns_; }
  friend constexpr bool operator==(Time a, Time b) { return a.ns_ == b.ns_; }
  friend constexpr bool operator!=(Time a, Time b) { return a.ns_ != b.ns_; }
  /// The node-time span between two times.
  friend constexpr std::chrono::nanoseconds operator-(Time a, Time b) {
    return std::chrono::nanoseconds(a.ns_ - b.ns_);
  }
  template <class Rep, class Period>
  friend Time operator+(Time t, std::chrono::duration<Rep, Period> d) {
    return Time(t.ns_ + std::chrono::duration_cast<std::chrono::nanoseconds>(d).count());
  }

 private:
  std::int64_t ns_ = 0;
};

}  // namespace alphanav::runtime

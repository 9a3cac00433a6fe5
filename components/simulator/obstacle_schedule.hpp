// The simulator's dynamic obstacles: boxes that appear at a time or when the
// robot comes near, disappear at a time, and move at a constant velocity while
// present. Pure bookkeeping (no world, no DDS), so it is unit-tested alone; the
// simulator rebuilds its height map whenever advance() reports a change.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

namespace alphanav::components {

struct ScheduledBox {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  ///< [m] corners in map, where it appears
  double height = 0.2;                    ///< [m]
  double appear_after = -1;               ///< [s] since the start (< 0: not by time)
  double trigger_distance = 0;            ///< [m] appears when the robot's centre is this close to its centre (0: off)
  double disappear_after = -1;            ///< [s] since the start (< 0: never)
  double vx = 0, vy = 0;                  ///< [m/s] while present
};

class ObstacleSchedule {
 public:
  enum class State { kPending, kPresent, kGone };
  struct Event {
    bool appeared;      ///< else disappeared
    std::size_t index;  ///< into the boxes given
    double x, y;        ///< [m] its centre then
  };

  /// `min_shift` [m]: how far a moving box must travel before it counts as a change (half a cell, say).
  ObstacleSchedule(std::vector<ScheduledBox> boxes, double min_shift)
      : boxes_(std::move(boxes)),
        state_(boxes_.size(), State::kPending),
        offset_(boxes_.size()),
        shown_(boxes_.size()),
        min_shift_(min_shift) {}

  /// Advances to time `t` [s since the start], `dt` [s] after the last call, with the robot at
  /// (rx, ry) [m]. Appends what happened to `events`; true when the present boxes (or where
  /// they are, beyond min_shift) changed.
  bool advance(double t, double dt, double rx, double ry, std::vector<Event>& events) {
    bool changed = false;
    for (std::size_t i = 0; i < boxes_.size(); ++i) {
      const ScheduledBox& b = boxes_[i];
      if (state_[i] == State::kPending) {
        const double dist = std::hypot(cx(i) - rx, cy(i) - ry);
        if ((b.appear_after >= 0 && t >= b.appear_after) || (b.trigger_distance > 0 && dist <= b.trigger_distance)) {
          state_[i] = State::kPresent;
          shown_[i] = offset_[i];
          events.push_back({true, i, cx(i), cy(i)});
          changed = true;
        }
      }
      if (state_[i] == State::kPresent && b.disappear_after >= 0 && t >= b.disappear_after) {
        state_[i] = State::kGone;
        events.push_back({false, i, cx(i), cy(i)});
        changed = true;
      }
      if (state_[i] == State::kPresent && (b.vx != 0 || b.vy != 0)) {
        offset_[i].x += b.vx * dt;
        offset_[i].y += b.vy * dt;
        if (std::hypot(offset_[i].x - shown_[i].x, offset_[i].y - shown_[i].y) >= min_shift_ - 1e-9) {
          shown_[i] = offset_[i];
          changed = true;
        }
      }
    }
    return changed;
  }

  /// Calls f(x0, y0, x1, y1, height) for every present box where it is shown now.
  template <class F>
  void for_each_present(F&& f) const {
    for (std::size_t i = 0; i < boxes_.size(); ++i)
      if (state_[i] == State::kPresent) {
        const ScheduledBox& b = boxes_[i];
        f(b.x0 + shown_[i].x, b.y0 + shown_[i].y, b.x1 + shown_[i].x, b.y1 + shown_[i].y, b.height);
      }
  }

  State state(std::size_t i) const { return state_[i]; }
  std::size_t size() const { return boxes_.size(); }

 private:
  struct Offset {
    double x = 0, y = 0;
  };
  double cx(std::size_t i) const { return (boxes_[i].x0 + boxes_[i].x1) / 2 + offset_[i].x; }
  double cy(std::size_t i) const { return (boxes_[i].y0 + boxes_[i].y1) / 2 + offset_[i].y; }

  std::vector<ScheduledBox> boxes_;
  std::vector<State> state_;
  std::vector<Offset> offset_, shown_;
  double min_shift_;
};

}  // namespace alphanav::components

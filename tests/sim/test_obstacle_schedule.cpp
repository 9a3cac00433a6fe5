// The simulator's obstacle schedule: appear by time or proximity, disappear, move.
#include <catch2/catch.hpp>

#include "simulator/obstacle_schedule.hpp"

using namespace alphanav::components;

namespace {
int present(const ObstacleSchedule& s) {
  int n = 0;
  s.for_each_present([&](double, double, double, double, double) { ++n; });
  return n;
}
}  // namespace

TEST_CASE("boxes appear at their time or when the robot comes near, and disappear at theirs") {
  ScheduledBox timed{0, 0, 0.2, 0.2, 0.3};
  timed.appear_after = 2.0;
  timed.disappear_after = 5.0;
  ScheduledBox triggered{3, 0, 3.2, 0.2, 0.3};
  triggered.trigger_distance = 1.0;
  ObstacleSchedule s({timed, triggered}, 0.025);
  std::vector<ObstacleSchedule::Event> ev;
  CHECK_FALSE(s.advance(1.0, 1.0, 0.0, 0.0, ev));  // the robot far from the second box
  CHECK(present(s) == 0);
  CHECK(s.advance(2.0, 1.0, 1.0, 0.1, ev));
  REQUIRE(ev.size() == 1);
  CHECK(ev[0].appeared);
  CHECK(ev[0].index == 0);
  CHECK(s.advance(3.0, 1.0, 2.2, 0.1, ev));  // 0.9 m from the second box's centre
  CHECK(ev.size() == 2);
  CHECK(present(s) == 2);
  CHECK_FALSE(s.advance(4.0, 1.0, 2.2, 0.1, ev));
  CHECK(s.advance(5.0, 1.0, 2.2, 0.1, ev));
  CHECK_FALSE(ev.back().appeared);
  CHECK(s.state(0) == ObstacleSchedule::State::kGone);
  CHECK(present(s) == 1);
  CHECK_FALSE(s.advance(100.0, 1.0, 0.0, 0.0, ev));  // gone stays gone
}

TEST_CASE("a moving box is reported each time it has moved min_shift, and shown where it is") {
  ScheduledBox moving{0, 0, 0.2, 0.2, 0.3};
  moving.appear_after = 0.0;
  moving.vx = 0.5;  // [m/s]
  ObstacleSchedule s({moving}, 0.025);
  std::vector<ObstacleSchedule::Event> ev;
  CHECK(s.advance(0.0, 0.0, 5, 5, ev));  // appears
  int changes = 0;
  for (int i = 1; i <= 100; ++i) changes += s.advance(i * 0.01, 0.01, 5, 5, ev);  // 1 s: 0.5 m
  CHECK(changes == 20);                                                           // every 2.5 cm
  double x0 = 0;
  s.for_each_present([&](double a, double, double, double, double) { x0 = a; });
  CHECK(x0 == Approx(0.5).margin(1e-6));
}

// The process's node clock: the ROS time every stamp, timer and timeout of
// alphanav follows. It is the wall clock when time_scale = 1 (the default and
// the only choice on a real robot). With time_scale = s it runs s times as fast
// as the wall clock from the moment the scale was set, so a simulated run of
// 60 s takes 60 / s s of wall time where the CPU keeps up. In the process that
// runs the simulator this is the clock source, published on /clock (as Gazebo
// does); a process with `use_sim_time: true` follows /clock instead (see
// ClockFollower in the container), so split processes share one time.
#pragma once

#include <chrono>
#include <cstdint>

namespace alphanav::runtime::node_clock {

/// Sets the scale (0.1 … 100); node time stays continuous across the change.
/// Throws std::invalid_argument naming the value otherwise.
void set_time_scale(double scale);
double time_scale();

/// ROS time [ns since the Unix epoch].
std::int64_t now_ns();
/// ROS time [s since the Unix epoch].
double now_s();

/// Follows an external clock (/clock): `ros_ns` is the time now. Small
/// backward steps (< 0.5 s, transport latency) are ignored so that node time
/// never runs backwards; larger ones are taken (the source restarted).
void follow(std::int64_t ros_ns);
/// True once follow() was called: node time comes from /clock.
bool following();

/// The wall (steady) time a span of node time takes.
std::chrono::steady_clock::duration to_wall(std::chrono::duration<double> node_span);
/// The node time [s] a span of wall (steady) time stands for.
double to_node_seconds(std::chrono::steady_clock::duration wall_span);

}  // namespace alphanav::runtime::node_clock

// alphanav run LAUNCH.yaml: the component container.
#include <cstdlib>
#include <exception>
#include <iostream>
#include <optional>

#include "alphanav/runtime/clock.hpp"
#include "alphanav/runtime/clock_follower.hpp"
#include "alphanav/runtime/component.hpp"
#include "alphanav/runtime/container.hpp"
#include "alphanav/runtime/emergency_stop.hpp"
#include "alphanav/runtime/environment.hpp"
#include "alphanav/runtime/errors.hpp"
#include "alphanav/runtime/names.hpp"
#include "alphanav/runtime/ros_distro.hpp"
#include "commands.hpp"

namespace alphanav::cli {

namespace {
// --output DIR: every file a run writes goes into DIR. The run_recorder
// (run_report.json, run.png) and the recorder (the bag) write them, so DIR
// becomes their output_dir, applied after every params file (the command
// line wins); they create DIR and fail at start, naming it, if they cannot.
void direct_output_to(const std::string& dir, const runtime::LaunchDescription& launch,
                      std::vector<runtime::ParamsFileEntry>& extra) {
  std::size_t writers = 0;
  for (const auto& spec : launch.components) {
    const auto* info = runtime::ComponentRegistry::instance().find(spec.type);
    if (info == nullptr || (info->name != "run_recorder" && info->name != "recorder")) continue;
    runtime::ParamsFileEntry e;
    e.node_pattern = runtime::node_fqn(spec.ns, spec.name);
    e.params["output_dir"] = {dir, "--output"};
    extra.push_back(std::move(e));
    ++writers;
  }
  if (writers == 0)
    throw runtime::ConfigError("--output '" + dir + "': " + launch.path +
                               " has no run_recorder or recorder, so the run writes no files to put there");
}
}  // namespace

int run_command(const Args& args) {
  std::string launch_path;
  std::vector<runtime::ParamsFileEntry> extra;
  std::optional<double> time_scale;
  std::optional<std::string> output;
  std::optional<std::string> ros_distro;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](const char* flag) -> std::string {
      if (i + 1 >= args.size()) throw runtime::ConfigError(std::string(flag) + " needs a value");
      return args[++i];
    };
    if (a == "--params-file") {
      for (auto& e : runtime::load_params_file(value("--params-file"))) extra.push_back(std::move(e));
    } else if (a == "--log-level") {
      const std::string level = value("--log-level");
      auto parsed = runtime::parse_log_level(level);
      if (!parsed) throw runtime::ConfigError("--log-level '" + level + "': use debug, info, warn, error or fatal");
      runtime::set_log_level(*parsed);
    } else if (a == "--ros-distro") {
      ros_distro = value("--ros-distro");
      runtime::parse_ros_distro(*ros_distro);  // a bad name is an error before anything starts
    } else if (a == "--time-scale") {
      const std::string v = value("--time-scale");
      char* end = nullptr;
      const double s = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0' || !(s >= 0.1 && s <= 100.0))
        throw runtime::ConfigError("--time-scale '" + v + "': a number from 0.1 to 100");
      time_scale = s;
    } else if (a == "--output") {
      output = value("--output");
      if (output->empty()) throw runtime::ConfigError("--output needs a folder");
    } else if (!a.empty() && a[0] == '-') {
      throw runtime::ConfigError("unknown option '" + a + "' (see alphanav --help)");
    } else if (launch_path.empty()) {
      launch_path = a;
    } else {
      throw runtime::ConfigError("only one launch file may be given (got '" + launch_path + "' and '" + a + "')");
    }
  }
  if (launch_path.empty())
    throw runtime::ConfigError("usage: alphanav run LAUNCH.yaml [--params-file P.yaml]... [--output DIR]");
  const runtime::LaunchDescription launch = runtime::load_launch_file(launch_path);
  if (output) direct_output_to(*output, launch, extra);
  return run_launch(launch, extra, time_scale, ros_distro);
}

int run_launch(const runtime::LaunchDescription& launch, const std::vector<runtime::ParamsFileEntry>& extra,
               std::optional<double> time_scale, const std::optional<std::string>& ros_distro) {
  // Signals first: every thread created later inherits the blocked mask.
  runtime::SignalWatcher signals;
  // An exception nothing catches (or a noexcept breach) ends in std::terminate: motors off first.
  runtime::check_environment();
  std::set_terminate([] {
    runtime::run_emergency_stops("terminate");
    std::abort();
  });
  const std::string& launch_path = launch.path;
  // Before any participant exists: the graph's layout is fixed by the first.
  if (ros_distro) {
    runtime::set_ros_distro(*ros_distro, "--ros-distro");
  } else if (!launch.ros_distro.empty()) {
    runtime::set_ros_distro(launch.ros_distro, launch_path + ": ros_distro");
  }
  runtime::log_message(runtime::LogLevel::Info, "alphanav",
                       "speaking the ROS 2 graph of " + runtime::ros_distro_text(runtime::ros_distro()));
  // Before any node exists: timers take their wall periods from the scale.
  runtime::node_clock::set_time_scale(time_scale.value_or(launch.time_scale));

  int exit_code = 0;
  {
    std::unique_ptr<runtime::ClockFollower> follower;
    if (launch.use_sim_time) {
      follower = std::make_unique<runtime::ClockFollower>();
      follower->start();
    }
    runtime::Container container;
    for (const auto& spec : launch.components) container.add(spec, extra);
    runtime::log_message(runtime::LogLevel::Info, "alphanav",
                         "running " + std::to_string(launch.components.size()) + " component(s) from " + launch_path +
                             " (discovery " +
                             runtime::discovery_range_name(runtime::Context::default_context()->discovery().range) +
                             ", domain " + std::to_string(runtime::Context::default_context()->discovery().domain_id) +
                             (runtime::node_clock::time_scale() != 1.0
                                  ? ", time_scale " + std::to_string(runtime::node_clock::time_scale())
                                  : std::string()) +
                             (launch.use_sim_time ? ", use_sim_time" : "") + ")");
    // use_sim_time: no component runs before the first /clock (ROS 2's "time
    // not valid yet"), else a process started before the simulator would run
    // on its own clock until then and see the simulator's stamps as old.
    if (!follower || follower->wait_first()) container.start();
    const auto [reason, code] = runtime::wait_for_shutdown();
    runtime::log_message(runtime::LogLevel::Info, "alphanav", "shutdown: " + reason);
    exit_code = code;
    // A component that failed to finish its job at shutdown (the run report
    // not written, ...) has said why; the run must not look like a success.
    if (!container.shutdown() && exit_code == 0) exit_code = 1;
    if (follower) follower->stop();
  }
  runtime::Context::reset_default_context();
  return exit_code;
}

}  // namespace alphanav::cli

// alphanav run LAUNCH.yaml: the component container.
#include <iostream>

#include "alphanav/runtime/container.hpp"
#include "alphanav/runtime/errors.hpp"
#include "commands.hpp"

namespace alphanav::cli {

int run_command(const Args& args) {
  // Signals first: every thread created later inherits the blocked mask.
  runtime::SignalWatcher signals;
  std::string launch_path;
  std::vector<runtime::ParamsFileEntry> extra;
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
    } else if (!a.empty() && a[0] == '-') {
      throw runtime::ConfigError("unknown option '" + a + "' (see alphanav --help)");
    } else if (launch_path.empty()) {
      launch_path = a;
    } else {
      throw runtime::ConfigError("only one launch file may be given (got '" + launch_path + "' and '" + a + "')");
    }
  }
  if (launch_path.empty()) throw runtime::ConfigError("usage: alphanav run LAUNCH.yaml [--params-file P.yaml]...");
  const runtime::LaunchDescription launch = runtime::load_launch_file(launch_path);

  int exit_code = 0;
  {
    runtime::Container container;
    for (const auto& spec : launch.components) container.add(spec, extra);
    runtime::log_message(
        runtime::LogLevel::Info, "alphanav",
        "running " + std::to_string(launch.components.size()) + " component(s) from " + launch_path + " (discovery " +
            runtime::discovery_range_name(runtime::Context::default_context()->discovery().range) + ", domain " +
            std::to_string(runtime::Context::default_context()->discovery().domain_id) + ")");
    container.start();
    const auto [reason, code] = runtime::wait_for_shutdown();
    runtime::log_message(runtime::LogLevel::Info, "alphanav", "shutdown: " + reason);
    exit_code = code;
    container.shutdown();
  }
  runtime::Context::reset_default_context();
  return exit_code;
}

}  // namespace alphanav::cli

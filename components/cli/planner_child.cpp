#include "planner_child.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "alphanav/runtime/container.hpp"

namespace alphanav::cli {

int run_planner_child(const ChildServers& servers) {
  runtime::reset_shutdown();
  runtime::Container container;
  for (const auto& [ns, overrides] : servers) {
    runtime::ComponentSpec spec;
    spec.type = "planner_server";
    spec.name = "planner_server";
    spec.ns = ns;
    spec.source = "bench";
    runtime::ParamsFileEntry params;
    params.node_pattern = ns + "/planner_server";
    params.params["costmap_timeout"] = {0.0, "bench"};
    for (const auto& [key, value] : overrides) params.params[key] = {value, "bench"};
    spec.parameters.push_back(params);
    container.add(spec);
  }
  container.start();
  runtime::wait_for_shutdown();
  container.shutdown();
  return 0;
}

pid_t fork_planner_child(const ChildServers& servers) {
  const pid_t child = ::fork();
  if (child < 0) throw std::runtime_error("fork failed");
  if (child == 0) {
    // Only the child's own SIGTERM handler: leave through the container's shutdown.
    runtime::SignalWatcher signals;
    std::_Exit(run_planner_child(servers));
  }
  return child;
}

void stop_child(pid_t child) {
  ::kill(child, SIGTERM);
  int status = 0;
  ::waitpid(child, &status, 0);
}

std::uint64_t process_cpu_ns(pid_t pid) {
  // Its threads live as long as the bench; one that ended would drop out.
  std::uint64_t total = 0;
  std::error_code ec;
  for (const auto& task : std::filesystem::directory_iterator("/proc/" + std::to_string(pid) + "/task", ec)) {
    std::ifstream in(task.path() / "schedstat");
    std::uint64_t ns = 0;
    if (in >> ns) total += ns;
  }
  if (ec) throw std::runtime_error("cannot read /proc/" + std::to_string(pid) + "/task: " + ec.message());
  return total;
}

std::uint64_t process_rss_kb(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string key;
  while (in >> key) {
    if (key == "VmRSS:") {
      std::uint64_t kb = 0;
      in >> kb;
      return kb;
    }
    std::getline(in, key);
  }
  throw std::runtime_error("no VmRSS in /proc/" + std::to_string(pid) + "/status");
}

}  // namespace alphanav::cli

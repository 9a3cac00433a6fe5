// The planner_server child of the service benches (bench service, bench
// flood): forked, so the requests cross processes as a robot's do, and
// measured from outside through /proc.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <map>
#include <string>

#include "alphanav/runtime/parameters.hpp"

namespace alphanav::cli {

/// planner_servers by namespace, each with its parameters (over costmap_timeout 0).
using ChildServers = std::map<std::string, std::map<std::string, runtime::ParameterValue>>;

/// Runs the planner_servers until SIGTERM; the child's body.
int run_planner_child(const ChildServers& servers);

/// Forks a child that runs run_planner_child(servers); the child's pid.
pid_t fork_planner_child(const ChildServers& servers);
/// SIGTERM to the child and wait for it.
void stop_child(pid_t child);

/// [ns] The CPU time the threads of process `pid` have run so far.
std::uint64_t process_cpu_ns(pid_t pid);
/// [kB] The resident memory of process `pid` (VmRSS).
std::uint64_t process_rss_kb(pid_t pid);

}  // namespace alphanav::cli

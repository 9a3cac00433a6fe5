// alphanav: one CLI for the whole stack.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>

#include "alphanav/runtime/component.hpp"
#include "alphanav/runtime/ros_distro.hpp"
#include "commands.hpp"
#include "options.hpp"

namespace {

// One entry per command: `alphanav --help` prints them all, `alphanav COMMAND
// --help` (or `alphanav bench NAME --help`) the ones it names.
struct CommandHelp {
  const char* name;
  const char* text;
};

const CommandHelp kCommands[] = {
    {"run", R"(  run LAUNCH.yaml [--params-file P.yaml]... [--log-level L] [--time-scale S] [--output DIR]
      [--ros-distro D]
                  compose the launch file's components in this process and run
                  them until SIGINT/SIGTERM (or a component finishes its job);
                  --time-scale runs a simulation S times as fast as real time;
                  --output writes the run's files (run_report.json, run.png) into
                  DIR, created if missing; a run whose files cannot be written
                  exits non-zero; --ros-distro humble|jazzy|... the ROS 2 graph
                  to speak (else the launch file's ros_distro, else ROS_DISTRO)
)"},
    {"components", R"(  components      list the registered component types
)"},
    {"plan", R"(  plan --map MAP --start X,Y --goal X,Y [--cells] [--algo A] [--tolerance M]
       [--png F] [--json] [--no-inflation] [--robot-radius R] [--inflation-radius R]
                  one plan; MAP is a map_server .yaml (X,Y in metres, inflated as
                  Nav2) or a Moving AI .map (X,Y in cells); A = dstar_lite|astar|dijkstra
)"},
    {"motor calibrate",
     R"(  motor calibrate --pattern forward|spin [--steps N] [--driver sim|tb6612|trace] [--speed S] [--trace-out F]
                  [--max-wheel-speed V] [--wheel-separation L] [--min-duty D] [--trim-left T] [--trim-right T]
                  drive a step pattern and print what to measure to fit the motor calibration
)"},
    {"record", R"(  record -o DIR (--topics T... | --all) [--compression none|zstd|lz4] [--duration S] [--chunk-size B]
                  ros2 bag record: the graph's topics into the bag folder DIR (rosbag2's
                  MCAP layout with metadata.yaml), until SIGINT/SIGTERM or S seconds
)"},
    {"play", R"(  play BAG [--rate R] [--start-offset S] [--loop] [--topics T...] [--remap A:=B...] [--clock]
                  ros2 bag play: every message on its topic with its recorded QoS and timing
                  (scaled by R); --clock publishes /clock in bag time (for use_sim_time)
)"},
    {"bag info", R"(  bag info BAG     ros2 bag info: topics, types, counts, duration, compression of a
                  bag folder or an .mcap (ours or rosbag2's; says if it was not closed)
)"},
    {"bench movingai", R"(  bench movingai --map F.map [--scen F.map.scen] [--algo A] [--every N] [--last N] [--json]
                  a planner against Moving AI optimal lengths (exit 3 on a mismatch)
)"},
    {"bench replan",
     R"(  bench replan --map M.yaml --events E.tsv [--pairs N] [--threshold T] [--runs R,..] [--field-margin F]
               [--guided-budget B] [--catch-up-radius R] [--no-catch-up] [--full-diff] [--noisy-events]
               [--json] [--split]
                  the shared two-obstacle events as 2 Hz episodes, D* Lite vs A*/Dijkstra;
                  --full-diff: no snapshot windows, every diff reads the whole map;
                  --noisy-events: each event's snapshot carries fresh sub-threshold noise too;
                  --catch-up-radius R [m]: how far the catch-up reaches (negative: the whole map)
)"},
    {"bench paper", R"(  bench paper [--shared DIR] [--pairs N] [--json]
                  the seed paper's Tables II and III on tb3_sandbox
)"},
    {"bench costmap", R"(  bench costmap [--shared DIR] [--iterations N] [--stride S] [--json]
              [--bag BAG [--depth-topic T] [--info-topic T]]
                  per-frame costmap update time (640x480, 848x480, recorded frames);
                  --bag: over every depth frame of a bag (realsense-ros topic names by default)
)"},
    {"bench filters", R"(  bench filters [--shared DIR] [--frames N] [--runs N]
                [--filters decimation,disparity,spatial,temporal,speckle]
                  the depth filters: lethal-cell precision/recall and frame-to-frame flicker
                  on noisy rendered scenes at 1, 2, 3 m with and without them, their time
                  per frame, recorded frames
)"},
    {"bench service", R"(  bench service --map M.yaml [--requests N] [--paced N] [--json]
                  GetPlan round trips to a planner_server in a second process
)"},
    {"bench flood", R"(  bench flood --map M.yaml [--clients 4] [--requests 2000] [--in-flight 10] [--json]
                  the planning service under a flood of good and bad GetPlan requests
                  (NaN, inf, huge, wrong frame, start = goal) from several clients at once:
                  every one answered, latency p50/p99, the server's memory; exit 1 otherwise
)"},
};

const char* kHeader = R"(alphanav - a navigation stack for low-cost robots, ROS 2-compatible over Fast DDS

usage: alphanav <command> [options]

commands:
)";

const char* kFooter = R"(  --help          this text (COMMAND --help: that command's)
  --version       the version

environment: ROS_DOMAIN_ID, ROS_AUTOMATIC_DISCOVERY_RANGE (LOCALHOST|SUBNET|OFF|
SYSTEM_DEFAULT), ROS_STATIC_PEERS, FASTRTPS_DEFAULT_PROFILES_FILE, ROS_DISTRO, as in ROS 2.
)";

void print_usage(std::ostream& out) {
  out << kHeader;
  for (const auto& c : kCommands) out << c.text;
  out << kFooter;
  // Which graph layout a run would speak now (humble: 24-byte Gids, jazzy and later: 16).
  try {
    out << "ROS 2 graph: " << alphanav::runtime::ros_distro_text(alphanav::runtime::ros_distro()) << "\n";
  } catch (const std::exception& e) {
    out << "ROS 2 graph: " << e.what() << "\n";
  }
}

bool is_help(const std::string& a) {
  return a == "--help" || a == "-h";
}

// `prefix` is "run", "bench" or "bench replan": the commands it starts. False when it names none.
bool print_command_help(const std::string& prefix) {
  bool any = false;
  for (const auto& c : kCommands) {
    const std::string name = c.name;
    if (name == prefix || name.rfind(prefix + " ", 0) == 0) {
      if (!any) std::cout << "usage:\n";
      std::cout << c.text;
      any = true;
    }
  }
  return any;
}

}  // namespace

namespace alphanav::cli {

int components_command(const Args& args) {
  if (!args.empty()) {
    std::cerr << "alphanav components: takes no arguments (got '" << args.front() << "')\n";
    return 2;
  }
  for (const auto* info : runtime::ComponentRegistry::instance().list())
    std::cout << info->name << "\t" << info->class_name << "\n";
  return 0;
}

}  // namespace alphanav::cli

int main(int argc, char** argv) {
  alphanav::cli::Args args(argv + 1, argv + argc);
  if (args.empty() || is_help(args[0]) || args[0] == "help") {
    print_usage(args.empty() ? std::cerr : std::cout);
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "--version") {
    std::cout << "alphanav 0.1.0\n";
    return 0;
  }
  const std::string command = args[0];
  args.erase(args.begin());
  // `alphanav COMMAND [SUB] ... --help`: that command's usage, exit 0.
  if (std::any_of(args.begin(), args.end(), is_help)) {
    const bool sub =
        (command == "bench" || command == "motor" || command == "bag") && !args.empty() && !is_help(args[0]);
    if (print_command_help(sub ? command + " " + args[0] : command)) return 0;
    if (sub && print_command_help(command)) return 0;
    std::cerr << "alphanav: unknown command '" << command << "' (see alphanav --help)\n";
    return 2;
  }
  try {
    if (command == "run") return alphanav::cli::run_command(args);
    if (command == "components") return alphanav::cli::components_command(args);
    if (command == "plan") return alphanav::cli::plan_command(args);
    if (command == "motor") return alphanav::cli::motor_command(args);
    if (command == "record") return alphanav::cli::record_command(args);
    if (command == "bag") return alphanav::cli::bag_command(args);
    if (command == "play") return alphanav::cli::play_command(args);
    if (command == "bench") {
      const std::string what = args.empty() ? "" : args[0];
      const alphanav::cli::Args rest(args.begin() + (args.empty() ? 0 : 1), args.end());
      if (what == "movingai") return alphanav::cli::bench_movingai(rest);
      if (what == "replan") return alphanav::cli::bench_replan(rest);
      if (what == "paper") return alphanav::cli::bench_paper(rest);
      if (what == "costmap") return alphanav::cli::bench_costmap(rest);
      if (what == "service") return alphanav::cli::bench_service(rest);
      if (what == "filters") return alphanav::cli::bench_filters(rest);
      if (what == "flood") return alphanav::cli::bench_flood(rest);
      std::cerr << "alphanav bench: unknown benchmark '" << what
                << "' (movingai, replan, paper, costmap, service, filters, flood)\n";
      return 2;
    }
  } catch (const alphanav::cli::UsageError& e) {
    std::cerr << "alphanav " << command << ": " << e.what() << " (see alphanav --help)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "alphanav " << command << ": error: " << e.what() << "\n";
    return 1;
  }
  std::cerr << "alphanav: unknown command '" << command << "' (see alphanav --help)\n";
  return 2;
}

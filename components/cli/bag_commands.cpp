// alphanav record / alphanav bag info: ros2 bag's record and info, on our
// MCAP bags. `record` is a launch of one recorder component.
#include <filesystem>
#include <iostream>
#include <sstream>

#include "alphanav/bag/bag.hpp"
#include "alphanav/runtime/errors.hpp"
#include "commands.hpp"
#include "options.hpp"

namespace alphanav::cli {
namespace {

// A YAML double-quoted scalar: paths and topic names go into the launch text as they are.
std::string yaml_string(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

int record_command(const Args& args) {
  std::string out;
  std::vector<std::string> topics;
  bool all = false;
  std::string compression = "zstd";
  double duration = 0.0;
  long long chunk_size = 1 << 20;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
      return args[++i];
    };
    if (a == "-o" || a == "--output") {
      out = value();
    } else if (a == "--all" || a == "-a") {
      all = true;
    } else if (a == "--topics") {
      while (i + 1 < args.size() && args[i + 1].rfind("-", 0) != 0) topics.push_back(args[++i]);
      if (topics.empty()) throw UsageError("--topics needs at least one topic");
    } else if (a == "--compression") {
      compression = value();
      if (compression != "none" && compression != "zstd" && compression != "lz4")
        throw UsageError("--compression '" + compression + "': none, zstd or lz4");
    } else if (a == "--chunk-size") {
      const std::string v = value();
      char* end = nullptr;
      chunk_size = std::strtoll(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || chunk_size < 4096)
        throw UsageError("--chunk-size '" + v + "': bytes, 4096 or more");
    } else if (a == "--duration") {
      const std::string v = value();
      char* end = nullptr;
      duration = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0' || !(duration > 0)) throw UsageError("--duration '" + v + "': seconds, above 0");
    } else {
      throw UsageError("unknown argument '" + a + "'");
    }
  }
  if (out.empty()) throw UsageError("-o DIR is required (the bag folder to create)");
  if (!all && topics.empty()) throw UsageError("name --topics to record, or --all");
  const std::filesystem::path folder(out);
  std::ostringstream launch;
  launch << "description: alphanav record\ncomponents:\n  - type: recorder\n    parameters:\n      - output_dir: "
         << yaml_string(folder.has_parent_path() ? folder.parent_path().string() : ".")
         << "\n        bag_name: " << yaml_string(folder.filename().string())
         << "\n        all_topics: " << (all ? "true" : "false") << "\n        compression: " << compression
         << "\n        duration: " << duration << "\n        chunk_size: " << chunk_size << "\n        topics: [";
  for (std::size_t i = 0; i < topics.size(); ++i)
    launch << (i ? ", " : "") << yaml_string(topics[i].empty() || topics[i][0] == '/' ? topics[i] : "/" + topics[i]);
  launch << "]\n";
  return run_launch(runtime::parse_launch_yaml(launch.str(), "alphanav record"), {}, std::nullopt, std::nullopt);
}

int play_command(const Args& args) {
  std::string bag;
  std::vector<std::string> topics, remaps;
  double rate = 1.0, start_offset = 0.0;
  bool loop = false, clock = false;
  auto number = [](const std::string& flag, const std::string& v, double lo, double hi) {
    char* end = nullptr;
    const double d = std::strtod(v.c_str(), &end);
    if (v.empty() || *end != '\0' || !(d >= lo && d <= hi))
      throw UsageError(flag + " '" + v + "': a number from " + std::to_string(lo) + " to " + std::to_string(hi));
    return d;
  };
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
      return args[++i];
    };
    auto list = [&](std::vector<std::string>& into) {
      while (i + 1 < args.size() && args[i + 1].rfind("-", 0) != 0) into.push_back(args[++i]);
      if (into.empty()) throw UsageError(a + " needs at least one value");
    };
    if (a == "--rate" || a == "-r")
      rate = number(a, value(), 0.01, 100.0);
    else if (a == "--start-offset")
      start_offset = number(a, value(), 0.0, 1e9);
    else if (a == "--loop" || a == "-l")
      loop = true;
    else if (a == "--clock")
      clock = true;
    else if (a == "--topics")
      list(topics);
    else if (a == "--remap" || a == "-m")
      list(remaps);
    else if (!a.empty() && a[0] == '-')
      throw UsageError("unknown option '" + a + "'");
    else if (bag.empty())
      bag = a;
    else
      throw UsageError("one bag only (got '" + bag + "' and '" + a + "')");
  }
  if (bag.empty()) throw UsageError("usage: alphanav play BAG [--rate R] [--start-offset S] [--loop] ...");
  std::ostringstream launch;
  launch << "description: alphanav play\ncomponents:\n  - type: player\n    parameters:\n      - bag: "
         << yaml_string(std::filesystem::absolute(bag).string()) << "\n        rate: " << rate
         << "\n        start_offset: " << start_offset << "\n        loop: " << (loop ? "true" : "false")
         << "\n        clock: " << (clock ? "true" : "false") << "\n        topics: [";
  for (std::size_t i = 0; i < topics.size(); ++i) launch << (i ? ", " : "") << yaml_string(topics[i]);
  launch << "]\n        remap: [";
  for (std::size_t i = 0; i < remaps.size(); ++i) launch << (i ? ", " : "") << yaml_string(remaps[i]);
  launch << "]\n";
  return run_launch(runtime::parse_launch_yaml(launch.str(), "alphanav play"), {}, std::nullopt, std::nullopt);
}

int bag_command(const Args& args) {
  if (args.size() != 2 || args[0] != "info") throw UsageError("usage: alphanav bag info BAG");
  const bag::Reader reader(args[1]);
  std::cout << reader.info();
  return 0;
}

}  // namespace alphanav::cli

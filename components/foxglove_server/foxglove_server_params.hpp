// The foxglove_server's parameters (names as foxglove_bridge's where it has one).
#pragma once

#include <cstdint>
#include <regex>
#include <string>
#include <vector>

#include "alphanav/runtime/parameters.hpp"

namespace alphanav::components::foxglove_server {

struct FoxgloveServerParams {
  std::int64_t port = 8765;                             ///< 0: any free port (the log names it)
  std::string address = "127.0.0.1";                    ///< "0.0.0.0" on the robot: every interface
  std::int64_t send_buffer_limit = 10000000;            ///< [bytes] queued per client before old messages drop
  std::int64_t max_message_size = 16777216;             ///< [bytes] the largest message a client may send
  std::vector<std::string> topic_whitelist = {".*"};    ///< regexes over topic names offered
  std::vector<std::string> service_whitelist = {".*"};  ///< regexes over service names offered
  std::vector<std::string> client_topic_whitelist = {"/goal_pose", "/initialpose", "/cmd_vel"};  ///< clientPublish
  std::vector<std::string> capabilities = {"clientPublish", "parameters", "services", "time"};
  bool include_hidden = false;       ///< offer topics and services with a '_'-prefixed part
  double graph_update_period = 0.5;  ///< [s] wall: how often the DDS graph is compared
  double service_timeout = 5.0;      ///< [s] node time: a service call or parameter read, before it fails
  double time_period = 0.1;          ///< [s] wall: Time messages, when node time is not wall time
};

inline std::vector<std::regex> compile_patterns(const runtime::ParameterScope& p, const std::string& key,
                                                const std::vector<std::string>& patterns) {
  std::vector<std::regex> out;
  for (const auto& s : patterns) {
    try {
      out.emplace_back(s, std::regex::ECMAScript);
    } catch (const std::regex_error& e) {
      throw p.invalid(key, "'" + s + "' is not a regular expression: " + e.what());
    }
  }
  return out;
}

inline bool matches_any(const std::vector<std::regex>& patterns, const std::string& name) {
  for (const auto& r : patterns)
    if (std::regex_match(name, r)) return true;
  return false;
}

inline FoxgloveServerParams declare_foxglove_server_params(const runtime::ParameterScope& p) {
  using runtime::describe;
  FoxgloveServerParams out;
  out.port = p.declare("port", out.port,
                       describe("TCP port of the WebSocket server and the page (0: any free)").range(0, 65535));
  out.address = p.declare("address", out.address, describe("IP address to listen on (0.0.0.0: every interface)"));
  out.send_buffer_limit =
      p.declare("send_buffer_limit", out.send_buffer_limit,
                describe("[bytes] queued per client; a slow client loses its oldest messages").range(65536, 1e9));
  out.max_message_size = p.declare("max_message_size", out.max_message_size,
                                   describe("[bytes] the largest message a client may send").range(1024, 1e9));
  out.topic_whitelist = p.declare("topic_whitelist", out.topic_whitelist, describe("regexes: topics offered"));
  out.service_whitelist = p.declare("service_whitelist", out.service_whitelist, describe("regexes: services offered"));
  out.client_topic_whitelist = p.declare("client_topic_whitelist", out.client_topic_whitelist,
                                         describe("regexes: topics a client may publish on (clientPublish)"));
  out.capabilities = p.declare("capabilities", out.capabilities,
                               describe("of clientPublish, parameters, services, time (foxglove_bridge's others are "
                                        "taken and ignored: parametersSubscribe, connectionGraph, assets)"));
  std::vector<std::string> offered;
  for (const auto& c : out.capabilities) {
    if (c == "clientPublish" || c == "parameters" || c == "services" || c == "time") {
      offered.push_back(c);
    } else if (c != "parametersSubscribe" && c != "connectionGraph" && c != "assets") {
      throw p.invalid("capabilities", "'" + c + "' is not one of: clientPublish, parameters, services, time");
    }
  }
  out.capabilities = offered;
  out.include_hidden = p.declare("include_hidden", out.include_hidden,
                                 describe("offer topics and services with a '_'-prefixed part (/_action/...)"));
  out.graph_update_period = p.declare("graph_update_period", out.graph_update_period,
                                      describe("[s] wall: how often the DDS graph is compared").range(0.01, 60.0));
  out.service_timeout =
      p.declare("service_timeout", out.service_timeout,
                describe("[s] node time: a service call or parameter read, before it fails").range(0.01, 3600.0));
  out.time_period = p.declare("time_period", out.time_period,
                              describe("[s] wall: Time messages, when node time is not wall time").range(0.01, 10.0));
  return out;
}

}  // namespace alphanav::components::foxglove_server

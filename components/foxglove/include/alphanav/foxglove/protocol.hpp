// The Foxglove WebSocket protocol (foxglove/ws-protocol docs/spec.md, v1), as
// values and bytes: what Foxglove, Lichtblick and our page speak. Pure: no
// socket, no DDS. The server side encodes (server info, advertise, message
// data, ...) and the client side's messages are parsed from untrusted bytes,
// each error naming what was wrong (ProtocolError). Binary layouts are
// little endian; timestamps are nanoseconds.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace alphanav::foxglove {

/// The subprotocol names a client may offer: the spec's, and the one the
/// current foxglove_bridge / Foxglove SDK uses. Both mean the same protocol.
inline constexpr const char* kSubprotocolV1 = "foxglove.websocket.v1";
inline constexpr const char* kSubprotocolSdk = "foxglove.sdk.v1";

namespace capability {
inline constexpr const char* kClientPublish = "clientPublish";
inline constexpr const char* kParameters = "parameters";
inline constexpr const char* kServices = "services";
inline constexpr const char* kTime = "time";
}  // namespace capability

/// Opcodes of the binary messages.
enum class ServerBinaryOp : std::uint8_t { kMessageData = 1, kTime = 2, kServiceCallResponse = 3 };
enum class ClientBinaryOp : std::uint8_t { kMessageData = 1, kServiceCallRequest = 2 };

enum class StatusLevel { kInfo = 0, kWarning = 1, kError = 2 };

/// A message the client sent that the protocol does not allow: not JSON, an
/// unknown op, a missing or mistyped field, a short binary frame. The text
/// names the field ("subscribe: subscriptions[1].channelId: ...").
class ProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// ---------------------------------------------------------------- server → client

struct ServerInfo {
  std::string name;
  std::vector<std::string> capabilities;
  std::vector<std::string> supported_encodings;  ///< for clientPublish and service calls: {"cdr"}
  std::map<std::string, std::string> metadata;
  std::string session_id;
};

/// One topic the server offers.
struct Channel {
  std::uint32_t id = 0;
  std::string topic;             ///< "/costmap"
  std::string encoding = "cdr";  ///< of the message payloads
  std::string schema_name;       ///< "nav_msgs/msg/OccupancyGrid"
  std::string schema_encoding = "ros2msg";
  std::string schema;  ///< the type's .msg text with its dependencies
};

/// A request or response type of a service, as the advertisement carries it.
struct ServiceSchema {
  std::string encoding = "cdr";
  std::string schema_name;  ///< "nav_msgs/srv/GetPlan_Request"
  std::string schema_encoding = "ros2msg";
  std::string schema;
};

struct Service {
  std::uint32_t id = 0;
  std::string name;  ///< "/plan"
  std::string type;  ///< "nav_msgs/srv/GetPlan"
  ServiceSchema request, response;
};

/// A ROS 2 parameter's value as the protocol writes it (rcl_interfaces'
/// types; byte arrays go base64 with type "byte_array", doubles carry type
/// "float64" so that 1.0 stays a double).
using ParameterValue =
    std::variant<std::monostate, bool, std::int64_t, double, std::string, std::vector<std::uint8_t>, std::vector<bool>,
                 std::vector<std::int64_t>, std::vector<double>, std::vector<std::string>>;

struct Parameter {
  std::string name;  ///< "/planner_server.algorithm": the node's name, '.', the parameter's
  ParameterValue value;
};

std::string server_info_json(const ServerInfo& info);
std::string status_json(StatusLevel level, const std::string& message, const std::string& id = "");
std::string advertise_json(const std::vector<Channel>& channels);
std::string unadvertise_json(const std::vector<std::uint32_t>& channel_ids);
std::string advertise_services_json(const std::vector<Service>& services);
std::string unadvertise_services_json(const std::vector<std::uint32_t>& service_ids);
/// The reply to getParameters (`id` as the request gave it, "" for none).
std::string parameter_values_json(const std::vector<Parameter>& parameters, const std::string& id);
std::string service_call_failure_json(std::uint32_t service_id, std::uint32_t call_id, const std::string& message);

/// Message Data: opcode, subscription id, receive time [ns], then `payload`
/// (the CDR with its encapsulation header).
std::string message_data_frame(std::uint32_t subscription_id, std::uint64_t receive_ns, std::string_view payload);
/// The size of message_data_frame's header: the payload starts there.
inline constexpr std::size_t kMessageDataHeaderSize = 1 + 4 + 8;
/// Time: opcode, the server's time [ns] (node time: /clock with use_sim_time).
std::string time_frame(std::uint64_t time_ns);
std::string service_call_response_frame(std::uint32_t service_id, std::uint32_t call_id, std::string_view encoding,
                                        std::string_view payload);

// ---------------------------------------------------------------- client → server

struct Subscribe {
  struct Item {
    std::uint32_t id;          ///< the client's subscription id
    std::uint32_t channel_id;  ///< a channel the server advertised
  };
  std::vector<Item> subscriptions;
};
struct Unsubscribe {
  std::vector<std::uint32_t> subscription_ids;
};
/// A topic the client will publish on (clientPublish).
struct ClientChannel {
  std::uint32_t id = 0;
  std::string topic;
  std::string encoding;
  std::string schema_name;
  std::string schema;  ///< may be empty: the server knows the type by name
};
struct ClientAdvertise {
  std::vector<ClientChannel> channels;
};
struct ClientUnadvertise {
  std::vector<std::uint32_t> channel_ids;
};
struct GetParameters {
  std::vector<std::string> names;  ///< empty: all
  std::string id;                  ///< "" when the client gave none
};
struct SetParameters {
  std::vector<std::string> names;
  std::string id;
};
/// An op this server parses but does not offer (its capability is not
/// advertised): answered with a status naming it.
struct Unsupported {
  std::string op;
};

using ClientText =
    std::variant<Subscribe, Unsubscribe, ClientAdvertise, ClientUnadvertise, GetParameters, SetParameters, Unsupported>;

/// Reads a text message of the client. Throws ProtocolError.
ClientText parse_client_text(std::string_view text);

struct ClientMessageData {
  std::uint32_t channel_id = 0;  ///< a channel of the client's advertise
  std::string_view payload;      ///< into the frame given
};
struct ServiceCallRequest {
  std::uint32_t service_id = 0;
  std::uint32_t call_id = 0;
  std::string_view encoding;
  std::string_view payload;
};
using ClientBinary = std::variant<ClientMessageData, ServiceCallRequest>;

/// Reads a binary message of the client; the views point into `frame`.
/// Throws ProtocolError.
ClientBinary parse_client_binary(std::string_view frame);

}  // namespace alphanav::foxglove

// The client's messages, read from untrusted bytes: every field is checked
// for presence, kind and range, and each error names the op and the field.
#include <cstring>
#include <limits>

#include "alphanav/foxglove/protocol.hpp"
#include "alphanav/json/json_value.hpp"

namespace alphanav::foxglove {
namespace {

using json::JsonValue;

// Client messages are small: a subscribe of every channel, a parameter list.
constexpr json::ParseLimits kTextLimits{1u << 20, 16};
constexpr std::int64_t kMaxId = std::numeric_limits<std::uint32_t>::max();

std::uint32_t id_at(const JsonValue& v, std::string_view key, const std::string& path) {
  return static_cast<std::uint32_t>(v.at(key, path).as_integer(0, kMaxId, path + "." + std::string(key)));
}

std::string optional_string(const JsonValue& v, std::string_view key, const std::string& path) {
  const JsonValue* s = v.find(key, path);
  return s == nullptr || s->is_null() ? std::string() : s->as_string(path + "." + std::string(key));
}

std::vector<std::uint32_t> id_list(const JsonValue& msg, std::string_view key, const std::string& op) {
  std::vector<std::uint32_t> out;
  const auto& items = msg.at(key, op).as_array(op + "." + std::string(key));
  for (std::size_t i = 0; i < items.size(); ++i)
    out.push_back(static_cast<std::uint32_t>(
        items[i].as_integer(0, kMaxId, op + "." + std::string(key) + "[" + std::to_string(i) + "]")));
  return out;
}

std::vector<std::string> name_list(const JsonValue& msg, std::string_view key, const std::string& op) {
  std::vector<std::string> out;
  const JsonValue* list = msg.find(key, op);
  if (list == nullptr) return out;
  const auto& items = list->as_array(op + "." + std::string(key));
  for (std::size_t i = 0; i < items.size(); ++i)
    out.push_back(items[i].as_string(op + "." + std::string(key) + "[" + std::to_string(i) + "]"));
  return out;
}

ClientText parse_op(const JsonValue& msg, const std::string& op) {
  if (op == "subscribe") {
    Subscribe s;
    const auto& items = msg.at("subscriptions", op).as_array(op + ".subscriptions");
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string path = op + ".subscriptions[" + std::to_string(i) + "]";
      s.subscriptions.push_back({id_at(items[i], "id", path), id_at(items[i], "channelId", path)});
    }
    return s;
  }
  if (op == "unsubscribe") return Unsubscribe{id_list(msg, "subscriptionIds", op)};
  if (op == "advertise") {
    ClientAdvertise a;
    const auto& items = msg.at("channels", op).as_array(op + ".channels");
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string path = op + ".channels[" + std::to_string(i) + "]";
      ClientChannel c;
      c.id = id_at(items[i], "id", path);
      c.topic = items[i].at("topic", path).as_string(path + ".topic");
      c.encoding = items[i].at("encoding", path).as_string(path + ".encoding");
      c.schema_name = items[i].at("schemaName", path).as_string(path + ".schemaName");
      c.schema = optional_string(items[i], "schema", path);
      a.channels.push_back(std::move(c));
    }
    return a;
  }
  if (op == "unadvertise") return ClientUnadvertise{id_list(msg, "channelIds", op)};
  if (op == "getParameters") return GetParameters{name_list(msg, "parameterNames", op), optional_string(msg, "id", op)};
  if (op == "setParameters") {
    SetParameters s;
    const auto& items = msg.at("parameters", op).as_array(op + ".parameters");
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string path = op + ".parameters[" + std::to_string(i) + "]";
      s.names.push_back(items[i].at("name", path).as_string(path + ".name"));
    }
    s.id = optional_string(msg, "id", op);
    return s;
  }
  if (op == "subscribeParameterUpdates" || op == "unsubscribeParameterUpdates" || op == "subscribeConnectionGraph" ||
      op == "unsubscribeConnectionGraph" || op == "fetchAsset")
    return Unsupported{op};
  throw ProtocolError("unknown op '" + op + "'");
}

std::uint32_t u32_at(std::string_view frame, std::size_t at) {
  std::uint32_t v = 0;
  for (int b = 3; b >= 0; --b) v = (v << 8) | static_cast<std::uint8_t>(frame[at + static_cast<std::size_t>(b)]);
  return v;
}

}  // namespace

ClientText parse_client_text(std::string_view text) {
  JsonValue msg;
  try {
    msg = json::parse_json(text, kTextLimits);
  } catch (const json::JsonError& e) {
    throw ProtocolError(std::string("not JSON: ") + e.what());
  }
  try {
    if (msg.kind() != JsonValue::Kind::kObject) throw ProtocolError("a text message must be a JSON object");
    const std::string op = msg.at("op", "message").as_string("op");
    return parse_op(msg, op);
  } catch (const json::JsonError& e) {
    throw ProtocolError(e.what());
  }
}

ClientBinary parse_client_binary(std::string_view frame) {
  if (frame.empty()) throw ProtocolError("an empty binary message");
  const auto op = static_cast<std::uint8_t>(frame[0]);
  if (op == static_cast<std::uint8_t>(ClientBinaryOp::kMessageData)) {
    if (frame.size() < 5)
      throw ProtocolError("client message data of " + std::to_string(frame.size()) +
                          " bytes: needs 5 (opcode, channel id) before the payload");
    return ClientMessageData{u32_at(frame, 1), frame.substr(5)};
  }
  if (op == static_cast<std::uint8_t>(ClientBinaryOp::kServiceCallRequest)) {
    if (frame.size() < 13)
      throw ProtocolError("service call request of " + std::to_string(frame.size()) +
                          " bytes: needs 13 (opcode, service id, call id, encoding length)");
    const std::uint32_t length = u32_at(frame, 9);
    if (length > frame.size() - 13)
      throw ProtocolError("service call request: encoding length " + std::to_string(length) + " runs past the " +
                          std::to_string(frame.size()) + "-byte message");
    return ServiceCallRequest{u32_at(frame, 1), u32_at(frame, 5), frame.substr(13, length), frame.substr(13 + length)};
  }
  throw ProtocolError("unknown binary opcode " + std::to_string(op));
}

}  // namespace alphanav::foxglove

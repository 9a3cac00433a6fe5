// The server's messages: JSON text built with JsonWriter, binary frames laid
// out by hand (little endian, as the spec says).
#include <sstream>

#include "alphanav/foxglove/protocol.hpp"
#include "alphanav/json/json_writer.hpp"

namespace alphanav::foxglove {
namespace {

using json::JsonWriter;

void put_u32(std::string& out, std::uint32_t v) {
  for (int b = 0; b < 4; ++b) out.push_back(static_cast<char>((v >> (8 * b)) & 0xff));
}
void put_u64(std::string& out, std::uint64_t v) {
  for (int b = 0; b < 8; ++b) out.push_back(static_cast<char>((v >> (8 * b)) & 0xff));
}

std::string base64(const std::vector<std::uint8_t>& bytes) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t n = (std::uint32_t{bytes[i]} << 16) | (i + 1 < bytes.size() ? bytes[i + 1] << 8 : 0) |
                            (i + 2 < bytes.size() ? bytes[i + 2] : 0);
    out.push_back(kAlphabet[(n >> 18) & 63]);
    out.push_back(kAlphabet[(n >> 12) & 63]);
    out.push_back(i + 1 < bytes.size() ? kAlphabet[(n >> 6) & 63] : '=');
    out.push_back(i + 2 < bytes.size() ? kAlphabet[n & 63] : '=');
  }
  return out;
}

template <class T>
void array_of(JsonWriter& w, const std::vector<T>& values) {
  w.begin_array();
  for (const auto& v : values) {
    if constexpr (std::is_same_v<T, std::int64_t>) {
      w.value(static_cast<long long>(v));
    } else if constexpr (std::is_same_v<T, bool>) {
      w.value(static_cast<bool>(v));
    } else {
      w.value(v);
    }
  }
  w.end_array();
}

void parameter_value(JsonWriter& w, const ParameterValue& value) {
  std::visit(
      [&w](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::monostate>) {
          w.key("value").null();
        } else if constexpr (std::is_same_v<T, bool>) {
          w.field("value", v);
        } else if constexpr (std::is_same_v<T, std::int64_t>) {
          w.field("value", static_cast<long long>(v));
        } else if constexpr (std::is_same_v<T, double>) {
          w.field("value", v).field("type", "float64");
        } else if constexpr (std::is_same_v<T, std::string>) {
          w.field("value", v);
        } else if constexpr (std::is_same_v<T, std::vector<std::uint8_t>>) {
          w.field("value", base64(v)).field("type", "byte_array");
        } else {
          w.key("value");
          array_of(w, v);
          if constexpr (std::is_same_v<T, std::vector<double>>) w.field("type", "float64_array");
        }
      },
      value);
}

void service_schema(JsonWriter& w, const std::string& key, const ServiceSchema& s) {
  w.key(key)
      .begin_object()
      .field("encoding", s.encoding)
      .field("schemaName", s.schema_name)
      .field("schemaEncoding", s.schema_encoding)
      .field("schema", s.schema)
      .end_object();
}

}  // namespace

std::string server_info_json(const ServerInfo& info) {
  std::ostringstream out;
  JsonWriter w(out);
  w.begin_object().field("op", "serverInfo").field("name", info.name);
  w.key("capabilities");
  array_of(w, info.capabilities);
  w.key("supportedEncodings");
  array_of(w, info.supported_encodings);
  w.key("metadata").begin_object();
  for (const auto& [k, v] : info.metadata) w.field(k, v);
  w.end_object();
  w.field("sessionId", info.session_id).end_object();
  return out.str();
}

std::string status_json(StatusLevel level, const std::string& message, const std::string& id) {
  std::ostringstream out;
  JsonWriter w(out);
  w.begin_object().field("op", "status").field("level", static_cast<int>(level)).field("message", message);
  if (!id.empty()) w.field("id", id);
  w.end_object();
  return out.str();
}

std::string advertise_json(const std::vector<Channel>& channels) {
  std::ostringstream out;
  JsonWriter w(out);
  w.begin_object().field("op", "advertise").key("channels").begin_array();
  for (const auto& c : channels)
    w.begin_object()
        .field("id", static_cast<long long>(c.id))
        .field("topic", c.topic)
        .field("encoding", c.encoding)
        .field("schemaName", c.schema_name)
        .field("schema", c.schema)
        .field("schemaEncoding", c.schema_encoding)
        .end_object();
  w.end_array().end_object();
  return out.str();
}

namespace {
std::string ids_message(const char* op, const char* key, const std::vector<std::uint32_t>& ids) {
  std::ostringstream out;
  JsonWriter w(out);
  w.begin_object().field("op", op).key(key).begin_array();
  for (const auto id : ids) w.value(static_cast<long long>(id));
  w.end_array().end_object();
  return out.str();
}
}  // namespace

std::string unadvertise_json(const std::vector<std::uint32_t>& channel_ids) {
  return ids_message("unadvertise", "channelIds", channel_ids);
}

std::string advertise_services_json(const std::vector<Service>& services) {
  std::ostringstream out;
  JsonWriter w(out);
  w.begin_object().field("op", "advertiseServices").key("services").begin_array();
  for (const auto& s : services) {
    w.begin_object().field("id", static_cast<long long>(s.id)).field("name", s.name).field("type", s.type);
    // The current spec's request/response objects, and the older schema
    // strings that clients from before them read.
    service_schema(w, "request", s.request);
    service_schema(w, "response", s.response);
    w.field("requestSchema", s.request.schema).field("responseSchema", s.response.schema).end_object();
  }
  w.end_array().end_object();
  return out.str();
}

std::string unadvertise_services_json(const std::vector<std::uint32_t>& service_ids) {
  return ids_message("unadvertiseServices", "serviceIds", service_ids);
}

std::string parameter_values_json(const std::vector<Parameter>& parameters, const std::string& id) {
  std::ostringstream out;
  JsonWriter w(out);
  w.begin_object().field("op", "parameterValues").key("parameters").begin_array();
  for (const auto& p : parameters) {
    w.begin_object().field("name", p.name);
    parameter_value(w, p.value);
    w.end_object();
  }
  w.end_array();
  if (!id.empty()) w.field("id", id);
  w.end_object();
  return out.str();
}

std::string service_call_failure_json(std::uint32_t service_id, std::uint32_t call_id, const std::string& message) {
  std::ostringstream out;
  JsonWriter w(out);
  w.begin_object()
      .field("op", "serviceCallFailure")
      .field("serviceId", static_cast<long long>(service_id))
      .field("callId", static_cast<long long>(call_id))
      .field("message", message)
      .end_object();
  return out.str();
}

std::string message_data_frame(std::uint32_t subscription_id, std::uint64_t receive_ns, std::string_view payload) {
  std::string out;
  out.reserve(kMessageDataHeaderSize + payload.size());
  out.push_back(static_cast<char>(ServerBinaryOp::kMessageData));
  put_u32(out, subscription_id);
  put_u64(out, receive_ns);
  out.append(payload);
  return out;
}

std::string time_frame(std::uint64_t time_ns) {
  std::string out;
  out.push_back(static_cast<char>(ServerBinaryOp::kTime));
  put_u64(out, time_ns);
  return out;
}

std::string service_call_response_frame(std::uint32_t service_id, std::uint32_t call_id, std::string_view encoding,
                                        std::string_view payload) {
  std::string out;
  out.reserve(13 + encoding.size() + payload.size());
  out.push_back(static_cast<char>(ServerBinaryOp::kServiceCallResponse));
  put_u32(out, service_id);
  put_u32(out, call_id);
  put_u32(out, static_cast<std::uint32_t>(encoding.size()));
  out.append(encoding);
  out.append(payload);
  return out;
}

}  // namespace alphanav::foxglove

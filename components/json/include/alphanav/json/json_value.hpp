// A JSON document read into values (RFC 8259): what the Foxglove WebSocket
// protocol's clients send (subscribe, advertise, ...), read from untrusted
// peers, so the reader is bounded (depth, size) and every error names the
// byte where it is and what was expected there.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace alphanav::json {

/// A document that is not JSON, or a value not of the kind asked for: the
/// message names the byte offset or the key path ("subscriptions[2].id").
class JsonError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ParseLimits {
  std::size_t max_bytes = 16u << 20;  ///< longer documents are refused before reading
  std::size_t max_depth = 64;         ///< nested arrays and objects
};

class JsonValue {
 public:
  enum class Kind { kNull, kBool, kNumber, kString, kArray, kObject };
  using Array = std::vector<JsonValue>;
  using Object = std::vector<std::pair<std::string, JsonValue>>;  ///< in document order, keys unique

  JsonValue() = default;
  static JsonValue boolean(bool b);
  static JsonValue number(double d);
  static JsonValue string(std::string s);
  static JsonValue array(Array a);
  static JsonValue object(Object o);

  Kind kind() const { return kind_; }
  bool is_null() const { return kind_ == Kind::kNull; }

  // Typed reads: JsonError naming `path` (the value's place, for messages) when it is another kind.
  bool as_bool(const std::string& path = "value") const;
  double as_number(const std::string& path = "value") const;
  /// A number that is an integer within [lo, hi].
  std::int64_t as_integer(std::int64_t lo, std::int64_t hi, const std::string& path = "value") const;
  const std::string& as_string(const std::string& path = "value") const;
  const Array& as_array(const std::string& path = "value") const;
  const Object& as_object(const std::string& path = "value") const;

  /// An object's member `key`, or nullptr when absent (JsonError if this is no object).
  const JsonValue* find(std::string_view key, const std::string& path = "value") const;
  /// An object's member `key`; JsonError naming `path.key` when absent.
  const JsonValue& at(std::string_view key, const std::string& path = "value") const;

 private:
  Kind kind_ = Kind::kNull;
  bool bool_ = false;
  double number_ = 0;
  std::string string_;
  std::shared_ptr<const Array> array_;  // shared: values copy cheaply
  std::shared_ptr<const Object> object_;
};

/// Reads one JSON document (whitespace around it allowed, nothing else after).
/// Throws JsonError: "at byte 17: expected ':' after an object key".
JsonValue parse_json(std::string_view text, const ParseLimits& limits = {});

const char* kind_name(JsonValue::Kind kind);

}  // namespace alphanav::json

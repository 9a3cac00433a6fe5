#include "alphanav/json/json_value.hpp"

#include <cmath>
#include <cstdlib>
#include <set>

namespace alphanav::json {

const char* kind_name(JsonValue::Kind kind) {
  switch (kind) {
    case JsonValue::Kind::kNull:
      return "null";
    case JsonValue::Kind::kBool:
      return "a boolean";
    case JsonValue::Kind::kNumber:
      return "a number";
    case JsonValue::Kind::kString:
      return "a string";
    case JsonValue::Kind::kArray:
      return "an array";
    case JsonValue::Kind::kObject:
      return "an object";
  }
  return "unknown";
}

JsonValue JsonValue::boolean(bool b) {
  JsonValue v;
  v.kind_ = Kind::kBool;
  v.bool_ = b;
  return v;
}
JsonValue JsonValue::number(double d) {
  JsonValue v;
  v.kind_ = Kind::kNumber;
  v.number_ = d;
  return v;
}
JsonValue JsonValue::string(std::string s) {
  JsonValue v;
  v.kind_ = Kind::kString;
  v.string_ = std::move(s);
  return v;
}
JsonValue JsonValue::array(Array a) {
  JsonValue v;
  v.kind_ = Kind::kArray;
  v.array_ = std::make_shared<const Array>(std::move(a));
  return v;
}
JsonValue JsonValue::object(Object o) {
  JsonValue v;
  v.kind_ = Kind::kObject;
  v.object_ = std::make_shared<const Object>(std::move(o));
  return v;
}

namespace {
[[noreturn]] void wrong_kind(const std::string& path, const char* want, JsonValue::Kind got) {
  throw JsonError(path + " must be " + want + ", not " + kind_name(got));
}
}  // namespace

bool JsonValue::as_bool(const std::string& path) const {
  if (kind_ != Kind::kBool) wrong_kind(path, "a boolean", kind_);
  return bool_;
}
double JsonValue::as_number(const std::string& path) const {
  if (kind_ != Kind::kNumber) wrong_kind(path, "a number", kind_);
  return number_;
}
std::int64_t JsonValue::as_integer(std::int64_t lo, std::int64_t hi, const std::string& path) const {
  const double d = as_number(path);
  if (d != std::floor(d) || d < static_cast<double>(lo) || d > static_cast<double>(hi))
    throw JsonError(path + " must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi) + ", not " +
                    std::to_string(d));
  return static_cast<std::int64_t>(d);
}
const std::string& JsonValue::as_string(const std::string& path) const {
  if (kind_ != Kind::kString) wrong_kind(path, "a string", kind_);
  return string_;
}
const JsonValue::Array& JsonValue::as_array(const std::string& path) const {
  if (kind_ != Kind::kArray) wrong_kind(path, "an array", kind_);
  return *array_;
}
const JsonValue::Object& JsonValue::as_object(const std::string& path) const {
  if (kind_ != Kind::kObject) wrong_kind(path, "an object", kind_);
  return *object_;
}
const JsonValue* JsonValue::find(std::string_view key, const std::string& path) const {
  for (const auto& [k, v] : as_object(path))
    if (k == key) return &v;
  return nullptr;
}
const JsonValue& JsonValue::at(std::string_view key, const std::string& path) const {
  const JsonValue* v = find(key, path);
  if (v == nullptr) throw JsonError(path + " has no member '" + std::string(key) + "'");
  return *v;
}

namespace {

class Reader {
 public:
  Reader(std::string_view text, const ParseLimits& limits) : t_(text), limits_(limits) {}

  JsonValue document() {
    space();
    JsonValue v = value(0);
    space();
    if (i_ != t_.size()) fail("expected the end of the document");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw JsonError("at byte " + std::to_string(i_) + ": " + what);
  }
  bool at_end() const { return i_ >= t_.size(); }
  char peek() const { return at_end() ? '\0' : t_[i_]; }
  void space() {
    while (!at_end() && (t_[i_] == ' ' || t_[i_] == '\t' || t_[i_] == '\n' || t_[i_] == '\r')) ++i_;
  }
  void literal(std::string_view word) {
    if (t_.substr(i_, word.size()) != word) fail("expected '" + std::string(word) + "'");
    i_ += word.size();
  }

  JsonValue value(std::size_t depth) {
    if (at_end()) fail("expected a value");
    switch (peek()) {
      case '{':
        return object(depth + 1);
      case '[':
        return array(depth + 1);
      case '"':
        return JsonValue::string(string());
      case 't':
        literal("true");
        return JsonValue::boolean(true);
      case 'f':
        literal("false");
        return JsonValue::boolean(false);
      case 'n':
        literal("null");
        return JsonValue();
      default:
        return JsonValue::number(number());
    }
  }

  void deeper(std::size_t depth) const {
    if (depth > limits_.max_depth) fail("nested deeper than " + std::to_string(limits_.max_depth));
  }

  JsonValue object(std::size_t depth) {
    deeper(depth);
    ++i_;  // '{'
    JsonValue::Object members;
    std::set<std::string> keys;
    space();
    if (peek() == '}') {
      ++i_;
      return JsonValue::object(std::move(members));
    }
    while (true) {
      space();
      if (peek() != '"') fail("expected a string key");
      const std::size_t key_at = i_;
      std::string key = string();
      if (!keys.insert(key).second) {
        i_ = key_at;
        fail("the key '" + key + "' appears twice");
      }
      space();
      if (peek() != ':') fail("expected ':' after an object key");
      ++i_;
      space();
      members.emplace_back(std::move(key), value(depth));
      space();
      if (peek() == ',') {
        ++i_;
        continue;
      }
      if (peek() == '}') {
        ++i_;
        return JsonValue::object(std::move(members));
      }
      fail("expected ',' or '}' in an object");
    }
  }

  JsonValue array(std::size_t depth) {
    deeper(depth);
    ++i_;  // '['
    JsonValue::Array items;
    space();
    if (peek() == ']') {
      ++i_;
      return JsonValue::array(std::move(items));
    }
    while (true) {
      space();
      items.push_back(value(depth));
      space();
      if (peek() == ',') {
        ++i_;
        continue;
      }
      if (peek() == ']') {
        ++i_;
        return JsonValue::array(std::move(items));
      }
      fail("expected ',' or ']' in an array");
    }
  }

  unsigned hex4() {
    if (i_ + 4 > t_.size()) fail("expected four hex digits after \\u");
    unsigned v = 0;
    for (int k = 0; k < 4; ++k) {
      const char c = t_[i_++];
      v <<= 4;
      if (c >= '0' && c <= '9') {
        v |= static_cast<unsigned>(c - '0');
      } else if (c >= 'a' && c <= 'f') {
        v |= static_cast<unsigned>(c - 'a' + 10);
      } else if (c >= 'A' && c <= 'F') {
        v |= static_cast<unsigned>(c - 'A' + 10);
      } else {
        --i_;
        fail("expected a hex digit in \\u");
      }
    }
    return v;
  }

  static void utf8(unsigned cp, std::string& out) {
    if (cp < 0x80) {
      out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      out += static_cast<char>(0xC0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += static_cast<char>(0xE0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (cp >> 18));
      out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }

  std::string string() {
    ++i_;  // '"'
    std::string out;
    while (true) {
      if (at_end()) fail("a string is not closed");
      const char c = t_[i_++];
      if (c == '"') return out;
      if (static_cast<unsigned char>(c) < 0x20) {
        --i_;
        fail("a control character in a string");
      }
      if (c != '\\') {
        out += c;
        continue;
      }
      if (at_end()) fail("a string is not closed");
      const char e = t_[i_++];
      switch (e) {
        case '"':
        case '\\':
        case '/':
          out += e;
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'n':
          out += '\n';
          break;
        case 'r':
          out += '\r';
          break;
        case 't':
          out += '\t';
          break;
        case 'u': {
          unsigned cp = hex4();
          if (cp >= 0xD800 && cp <= 0xDBFF) {  // a surrogate pair
            if (t_.substr(i_, 2) != "\\u") fail("expected the low half of a surrogate pair");
            i_ += 2;
            const unsigned low = hex4();
            if (low < 0xDC00 || low > 0xDFFF) fail("expected the low half of a surrogate pair");
            cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
          } else if (cp >= 0xDC00 && cp <= 0xDFFF) {
            fail("a lone low surrogate in \\u");
          }
          utf8(cp, out);
          break;
        }
        default:
          --i_;
          fail(std::string("an unknown escape \\") + e);
      }
    }
  }

  double number() {
    const std::size_t start = i_;
    if (peek() == '-') ++i_;
    if (peek() == '0') {
      ++i_;
    } else if (peek() >= '1' && peek() <= '9') {
      while (peek() >= '0' && peek() <= '9') ++i_;
    } else {
      i_ = start;
      fail("expected a value");
    }
    if (peek() == '.') {
      ++i_;
      if (!(peek() >= '0' && peek() <= '9')) fail("expected a digit after '.'");
      while (peek() >= '0' && peek() <= '9') ++i_;
    }
    if (peek() == 'e' || peek() == 'E') {
      ++i_;
      if (peek() == '+' || peek() == '-') ++i_;
      if (!(peek() >= '0' && peek() <= '9')) fail("expected a digit in the exponent");
      while (peek() >= '0' && peek() <= '9') ++i_;
    }
    const std::string text(t_.substr(start, i_ - start));
    const double d = std::strtod(text.c_str(), nullptr);
    if (!std::isfinite(d)) {
      i_ = start;
      fail("a number out of range");
    }
    return d;
  }

  std::string_view t_;
  ParseLimits limits_;
  std::size_t i_ = 0;
};

}  // namespace

JsonValue parse_json(std::string_view text, const ParseLimits& limits) {
  if (text.size() > limits.max_bytes)
    throw JsonError("a document of " + std::to_string(text.size()) + " bytes, more than " +
                    std::to_string(limits.max_bytes));
  return Reader(text, limits).document();
}

}  // namespace alphanav::json

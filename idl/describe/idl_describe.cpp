// Build tool: what other programs need to know of every struct in our IDL
// files, the one source of truth for the types.
//
// 1. Its ros2msg schema (rosbag2's message definition encoding, which
//    Foxglove's WebSocket protocol and MCAP carry): the .msg text of the type,
//    constants first, then each type it uses, each after a line of 80 '=' and
//    "MSG: pkg/Name", spelt as the fields name it (what rosbag2's and
//    foxglove_bridge's definition caches write, and what Foxglove's parser
//    matches each field's type against).
//
// 2. Its RIHS01 type hash, as rosidl_generator_type_description computes it
//    for Jazzy's `typehash=RIHS01_<hex>;` endpoint USER_DATA (REP-2011):
//
//   {"type_description": {"type_name": "pkg/msg/Name", "fields": [...]},
//    "referenced_type_descriptions": [every nested type, transitively, sorted by name]}
//   field: {"name": n, "type": {"type_id": t, "capacity": c, "string_capacity": s, "nested_type_name": "pkg/msg/T"}}
//
// serialized as Python's json.dumps(separators=(', ', ': ')) writes it, then
// SHA-256. type_id: type_description_interfaces/FieldType (int8 2 … string 17,
// bounded string 21; +48 for an array, +96 a bounded, +144 an unbounded
// sequence). Constants and comments are not part of it.
//
//   idl_describe HASHES.cpp SCHEMAS.cpp IDL_DIR FILE.idl...   (FILE relative to IDL_DIR)
//
// Writes two tables sorted by ros type name: {name, hash}
// (alphanav/msgs/type_hash.hpp reads it) and {name, schema}
// (alphanav/msgs/type_schema.hpp). A struct, member or constant it cannot
// read is an error naming the file and the text.
#include <openssl/sha.h>

#include <cctype>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

struct FieldType {
  int type_id = 0;
  unsigned long capacity = 0, string_capacity = 0;
  std::string nested;  // "pkg/msg/Name" or ""
};
struct Field {
  std::string name;
  FieldType type;
};
using Types = std::map<std::string, std::vector<Field>>;  // "pkg/msg/Name" -> fields
struct Constant {
  FieldType type;
  std::string name, value;  // value as the IDL writes it (a number, or a quoted string)
};
using Constants = std::map<std::string, std::vector<Constant>>;  // "pkg/msg/Name" -> its X_Constants module

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The text without comments and preprocessor lines.
std::string strip(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    if (text.compare(i, 2, "//") == 0) {
      while (i < text.size() && text[i] != '\n') ++i;
    } else if (text.compare(i, 2, "/*") == 0) {
      const auto end = text.find("*/", i + 2);
      i = end == std::string::npos ? text.size() : end + 2;
    } else if (text[i] == '#' && (i == 0 || text[i - 1] == '\n')) {
      while (i < text.size() && text[i] != '\n') ++i;
    } else {
      out += text[i++];
    }
  }
  return out;
}

std::vector<std::string> tokens(const std::string& text) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (std::isalnum(static_cast<unsigned char>(c)) || c == '_') {
      std::size_t j = i;
      while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_')) ++j;
      out.push_back(text.substr(i, j - i));
      i = j;
    } else if (text.compare(i, 2, "::") == 0) {
      out.push_back("::");
      i += 2;
    } else if (c == '"') {
      const auto end = text.find('"', i + 1);
      if (end == std::string::npos) throw std::runtime_error("a string literal is not closed");
      out.push_back(text.substr(i, end - i + 1));
      i = end + 1;
    } else {
      out.push_back(std::string(1, c));
      ++i;
    }
  }
  return out;
}

const std::map<std::string, int> kBase = {
    {"int8", 2},     {"uint8", 3},  {"int16", 4},   {"uint16", 5},   {"int32", 6}, {"uint32", 7},
    {"int64", 8},    {"uint64", 9}, {"float", 10},  {"double", 11},  {"char", 13}, {"wchar", 14},
    {"boolean", 15}, {"octet", 16}, {"string", 17}, {"wstring", 18}, {"short", 4}, {"long", 6}};

class Parser {
 public:
  Parser(std::string file, std::vector<std::string> toks) : file_(std::move(file)), t_(std::move(toks)) {}

  void parse(Types& types, Constants& constants) {
    while (i_ < t_.size()) statement(types, constants);
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    std::string near;
    for (std::size_t k = i_; k < t_.size() && k < i_ + 8; ++k) near += t_[k] + " ";
    throw std::runtime_error(file_ + ": " + why + " near '" + near + "'");
  }
  const std::string& peek() const {
    static const std::string end;
    return i_ < t_.size() ? t_[i_] : end;
  }
  std::string next() {
    if (i_ >= t_.size()) fail("unexpected end");
    return t_[i_++];
  }
  void expect(const std::string& s) {
    if (next() != s) {
      --i_;
      fail("expected '" + s + "'");
    }
  }
  unsigned long number() {
    const std::string n = next();
    for (char c : n)
      if (!std::isdigit(static_cast<unsigned char>(c))) fail("expected a number, got '" + n + "'");
    return std::stoul(n);
  }
  std::string scope_name() const {
    std::string out;
    for (const auto& m : modules_) out += (out.empty() ? "" : "/") + m;
    return out;
  }

  void statement(Types& types, Constants& constants) {
    const std::string kw = next();
    if (kw == ";") return;
    if (kw == "}") {
      if (modules_.empty()) fail("a '}' closes nothing");
      modules_.pop_back();
      if (peek() == ";") next();
      return;
    }
    if (kw == "module") {
      const std::string name = next();
      expect("{");
      if (name.size() > 10 && name.compare(name.size() - 10, 10, "_Constants") == 0) {
        // The constants of struct X, in X's module.
        auto& out = constants[scope_name() + "/" + name.substr(0, name.size() - 10)];
        while (peek() == "const") out.push_back(constant());
        expect("}");
        if (peek() == ";") next();
        return;
      }
      modules_.push_back(name);
      return;
    }
    if (kw == "const") {  // a constant outside a _Constants module
      while (next() != ";") {
      }
      return;
    }
    if (kw == "struct") {
      const std::string name = next();
      expect("{");
      std::vector<Field> fields;
      while (peek() != "}") fields.push_back(member());
      expect("}");
      expect(";");
      types[scope_name() + "/" + name] = fields;
      return;
    }
    if (kw == "@") {  // an annotation: @name or @name(...)
      next();
      if (peek() == "(") skip_parens();
      return;
    }
    --i_;
    fail("cannot read this");
  }

  // const TYPE NAME = VALUE;
  Constant constant() {
    expect("const");
    Constant c;
    c.type = element();
    c.name = next();
    expect("=");
    while (peek() != ";") c.value += next();
    expect(";");
    if (c.value.empty()) fail("a constant without a value");
    return c;
  }
  void skip_parens() {
    int depth = 0;
    do {
      const std::string s = next();
      if (s == "(") ++depth;
      if (s == ")") --depth;
    } while (depth > 0);
  }

  // One element type: a scalar, string<N>, or a scoped name a::b::C.
  FieldType element() {
    FieldType ft;
    std::string name = next();
    if (name == "unsigned") name = "u" + next();  // unsigned short / long
    if (name == "long" && peek() == "long") {
      next();
      name = "int64";
    }
    if (name == "ulong" && peek() == "long") {
      next();
      name = "uint64";
    }
    if (name == "ushort") name = "uint16";
    if (name == "ulong") name = "uint32";
    if ((name == "string" || name == "wstring") && peek() == "<") {
      next();
      ft.string_capacity = number();
      expect(">");
      ft.type_id = name == "string" ? 21 : 22;
      return ft;
    }
    if (const auto it = kBase.find(name); it != kBase.end()) {
      ft.type_id = it->second;
      return ft;
    }
    std::string scoped = name;
    while (peek() == "::") {
      next();
      scoped += "/" + next();
    }
    if (scoped.find('/') == std::string::npos) fail("unknown type '" + name + "'");
    ft.type_id = 1;
    ft.nested = scoped;
    return ft;
  }

  Field member() {
    while (peek() == "@") {
      next();
      next();
      if (peek() == "(") skip_parens();
    }
    FieldType ft;
    if (peek() == "sequence") {
      next();
      expect("<");
      ft = element();
      if (peek() == ",") {
        next();
        ft.capacity = number();
        ft.type_id += 96;
      } else {
        ft.type_id += 144;
      }
      expect(">");
    } else {
      ft = element();
    }
    Field f;
    f.name = next();
    if (peek() == "[") {
      next();
      if (ft.type_id > 48) fail("an array of a sequence");
      ft.capacity = number();
      expect("]");
      ft.type_id += 48;
    }
    expect(";");
    f.type = ft;
    return f;
  }

  std::string file_;
  std::vector<std::string> t_;
  std::size_t i_ = 0;
  std::vector<std::string> modules_;
};

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string individual(const std::string& name, const std::vector<Field>& fields) {
  std::string out = "{\"type_name\": " + quoted(name) + ", \"fields\": [";
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const Field& f = fields[i];
    out += std::string(i ? ", " : "") + "{\"name\": " + quoted(f.name) +
           ", \"type\": {\"type_id\": " + std::to_string(f.type.type_id) +
           ", \"capacity\": " + std::to_string(f.type.capacity) +
           ", \"string_capacity\": " + std::to_string(f.type.string_capacity) +
           ", \"nested_type_name\": " + quoted(f.type.nested) + "}}";
  }
  return out + "]}";
}

// Every type `name` uses, transitively, without itself: sorted byte-wise
// (std::set), as Python's sorted() orders ASCII names for the hash.
std::set<std::string> referenced_types(const Types& types, const std::string& name) {
  std::set<std::string> refs;
  std::function<void(const std::string&)> collect = [&](const std::string& t) {
    const auto it = types.find(t);
    if (it == types.end()) throw std::runtime_error("type " + t + " is used but defined in no IDL file given");
    for (const Field& f : it->second)
      if (!f.type.nested.empty() && f.type.nested != name && refs.insert(f.type.nested).second) collect(f.type.nested);
  };
  collect(name);
  return refs;
}

std::string description_json(const Types& types, const std::string& name) {
  std::string out =
      "{\"type_description\": " + individual(name, types.at(name)) + ", \"referenced_type_descriptions\": [";
  bool first = true;
  for (const auto& r : referenced_types(types, name)) {
    out += std::string(first ? "" : ", ") + individual(r, types.at(r));
    first = false;
  }
  return out + "]}";
}

// pkg/msg/Name as a .msg file writes it: pkg/Name.
std::string msg_name(const std::string& nested) {
  return nested.substr(0, nested.find('/')) + nested.substr(nested.rfind('/'));
}

// The .msg spelling of a field's type: "float64", "string<=256", "geometry_msgs/Pose[]", "uint8[16]", "T[<=1]".
std::string msg_type(const FieldType& t) {
  static const std::map<int, const char*> names = {
      {2, "int8"},  {3, "uint8"},  {4, "int16"},    {5, "uint16"},   {6, "int32"},   {7, "uint32"},
      {8, "int64"}, {9, "uint64"}, {10, "float32"}, {11, "float64"}, {13, "char"},   {14, "wchar"},
      {15, "bool"}, {16, "byte"},  {17, "string"},  {18, "wstring"}, {21, "string"}, {22, "wstring"}};
  const int base = (t.type_id - 1) % 48 + 1;
  const int container = (t.type_id - 1) / 48;  // 0 none, 1 array, 2 bounded sequence, 3 sequence
  std::string out;
  if (base == 1) {
    out = msg_name(t.nested);
  } else {
    out = names.at(base);
    if (base == 21 || base == 22) out += "<=" + std::to_string(t.string_capacity);
  }
  if (container == 1) out += "[" + std::to_string(t.capacity) + "]";
  if (container == 2) out += "[<=" + std::to_string(t.capacity) + "]";
  if (container == 3) out += "[]";
  return out;
}

std::string msg_text(const Types& types, const Constants& constants, const std::string& name) {
  std::string out;
  if (const auto c = constants.find(name); c != constants.end())
    for (const Constant& k : c->second) out += msg_type(k.type) + " " + k.name + "=" + k.value + "\n";
  for (const Field& f : types.at(name)) out += msg_type(f.type) + " " + f.name + "\n";
  if (!out.empty()) out.pop_back();
  return out;
}

std::string schema(const Types& types, const Constants& constants, const std::string& name) {
  std::string out = msg_text(types, constants, name);
  for (const auto& r : referenced_types(types, name))
    out += "\n" + std::string(80, '=') + "\nMSG: " + msg_name(r) + "\n" + msg_text(types, constants, r);
  return out;
}

// `text` as a C++ string literal.
std::string literal(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '\n') {
      out += "\\n\"\n        \"";  // one source line per schema line
    } else {
      if (c == '"' || c == '\\') out += '\\';
      out += c;
    }
  }
  return out + "\"";
}

std::string sha256_hex(const std::string& text) {
  unsigned char digest[SHA256_DIGEST_LENGTH];
  SHA256(reinterpret_cast<const unsigned char*>(text.data()), text.size(), digest);
  std::string out;
  char buf[3];
  for (unsigned char b : digest) {
    std::snprintf(buf, sizeof buf, "%02x", b);
    out += buf;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 5) {
    std::cerr << "usage: idl_describe HASHES.cpp SCHEMAS.cpp IDL_DIR FILE.idl...\n";
    return 2;
  }
  try {
    Types types;
    Constants constants;
    for (int i = 4; i < argc; ++i) {
      const std::string path = std::string(argv[3]) + "/" + argv[i];
      Parser(path, tokens(strip(read_file(path)))).parse(types, constants);
    }
    for (const auto& [name, list] : constants)
      if (types.count(name) == 0) throw std::runtime_error("constants of " + name + ", which no IDL file defines");
    std::ostringstream out;
    out << "// Generated by idl_describe from the IDL files: do not edit.\n"
           "#include \"alphanav/msgs/type_hash.hpp\"\n\n"
           "namespace alphanav::msgs {\n"
           "const TypeHashEntry kTypeHashes[] = {\n";
    for (const auto& [name, fields] : types)
      out << "    {\"" << name << "\", \"RIHS01_" << sha256_hex(description_json(types, name)) << "\"},\n";
    out << "};\nconst std::size_t kTypeHashCount = " << types.size() << ";\n}  // namespace alphanav::msgs\n";
    std::ofstream file(argv[1]);
    file << out.str();
    if (!file) throw std::runtime_error(std::string(argv[1]) + ": cannot be written");
    std::ostringstream schemas;
    schemas << "// Generated by idl_describe from the IDL files: do not edit.\n"
               "#include \"alphanav/msgs/type_schema.hpp\"\n\n"
               "namespace alphanav::msgs {\n"
               "const TypeSchemaEntry kTypeSchemas[] = {\n";
    for (const auto& [name, fields] : types)
      schemas << "    {\"" << name << "\",\n        " << literal(schema(types, constants, name)) << "},\n";
    schemas << "};\nconst std::size_t kTypeSchemaCount = " << types.size() << ";\n}  // namespace alphanav::msgs\n";
    std::ofstream schema_file(argv[2]);
    schema_file << schemas.str();
    if (!schema_file) throw std::runtime_error(std::string(argv[2]) + ": cannot be written");
  } catch (const std::exception& e) {
    std::cerr << "idl_type_hash: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

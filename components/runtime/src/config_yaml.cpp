#include "alphanav/runtime/config_yaml.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "alphanav/runtime/errors.hpp"

namespace alphanav::runtime {
namespace {

std::string position(const std::string& source, const YAML::Mark& mark) {
  if (mark.line < 0) return source;
  return source + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

// Walks the parser's events before any node is built: refuses what plain
// configuration never needs, before it can cost memory.
class PlainDataCheck : public YAML::EventHandler {
 public:
  explicit PlainDataCheck(const std::string& source) : source_(source) {}
  void OnDocumentStart(const YAML::Mark&) override {
    if (++documents_ > 1) throw ConfigError(source_ + ": holds more than one YAML document (--- separates them)");
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { check_anchor(mark, anchor); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override {
    throw ConfigError(position(source_, mark) +
                      ": YAML aliases (*name) are not allowed in parameter and launch files; write the value out");
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, const std::string&) override {
    check_anchor(mark, anchor);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(mark, anchor);
  }
  void OnSequenceEnd() override { --depth_; }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(mark, anchor);
  }
  void OnMapEnd() override { --depth_; }

 private:
  void check_anchor(const YAML::Mark& mark, YAML::anchor_t anchor) const {
    if (anchor != YAML::NullAnchor)
      throw ConfigError(position(source_, mark) +
                        ": YAML anchors (&name) are not allowed in parameter and launch files; write the value out");
  }
  void open(const YAML::Mark& mark, YAML::anchor_t anchor) {
    check_anchor(mark, anchor);
    if (++depth_ > kMaxConfigDepth)
      throw ConfigError(position(source_, mark) + ": maps and lists nested more than " +
                        std::to_string(kMaxConfigDepth) + " levels deep");
  }
  const std::string& source_;
  int documents_ = 0;
  int depth_ = 0;
};

}  // namespace

std::string read_config_file(const std::string& path, const char* what) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) throw ConfigError(path + ": cannot open " + what + " (no such file)");
  if (std::filesystem::is_directory(status)) throw ConfigError(path + ": is a directory, not a " + what);
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxConfigFileBytes)
    throw ConfigError(path + ": " + std::to_string(size) + " bytes is too large for a " + what + " (at most " +
                      std::to_string(kMaxConfigFileBytes) + ")");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open " + what);
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw ConfigError(path + ": cannot read " + what);
  return ss.str();
}

YAML::Node load_config_yaml(const std::string& text, const std::string& source) {
  try {
    std::istringstream events(text);
    YAML::Parser parser(events);
    PlainDataCheck check(source);
    while (parser.HandleNextDocument(check)) {
    }
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(position(source, e.mark) + ": YAML syntax error: " + e.msg);
  }
}

std::string config_key(const YAML::Node& key, const std::string& where) {
  if (!key.IsScalar())
    throw ConfigError(position(where, key.Mark()) + ": a key must be a plain name, not a " +
                      (key.IsSequence() ? "list"
                       : key.IsMap()    ? "map"
                                        : "null") +
                      " (YAML complex key '? ...')");
  return key.Scalar();
}

}  // namespace alphanav::runtime

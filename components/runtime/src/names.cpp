#include "alphanav/runtime/names.hpp"

#include <cctype>

#include "alphanav/runtime/errors.hpp"

namespace alphanav::runtime {
namespace {

bool is_alpha_or_underscore(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_';
}
bool is_name_char(char c) {
  return is_alpha_or_underscore(c) || std::isdigit(static_cast<unsigned char>(c)) != 0;
}

[[noreturn]] void fail(std::string_view what, std::string_view name, const std::string& why) {
  throw InvalidName("invalid " + std::string(what) + " '" + std::string(name) + "': " + why);
}

// Checks the '/'-separated tokens of an absolute name (leading '/' already removed).
void check_tokens(std::string_view what, std::string_view full, std::string_view body) {
  if (body.empty()) return;
  size_t start = 0;
  while (start <= body.size()) {
    const size_t end = body.find('/', start);
    const std::string_view token =
        body.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start);
    if (token.empty()) fail(what, full, "contains an empty token ('//' or a trailing '/')");
    if (std::isdigit(static_cast<unsigned char>(token.front())) != 0)
      fail(what, full, "token '" + std::string(token) + "' starts with a digit");
    for (char c : token) {
      if (!is_name_char(c)) fail(what, full, std::string("character '") + c + "' is not allowed (use [A-Za-z0-9_/])");
    }
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
}

}  // namespace

void validate_node_name(std::string_view name) {
  if (name.empty()) fail("node name", name, "must not be empty");
  if (name.size() > 255) fail("node name", name, "is longer than 255 characters");
  if (std::isdigit(static_cast<unsigned char>(name.front())) != 0)
    fail("node name", name, "must not start with a digit");
  for (char c : name) {
    if (!is_name_char(c))
      fail("node name", name, std::string("character '") + c + "' is not allowed (use [A-Za-z0-9_])");
  }
}

void validate_namespace(std::string_view ns) {
  if (ns.empty() || ns.front() != '/') fail("namespace", ns, "must be absolute (start with '/')");
  if (ns == "/") return;
  if (ns.back() == '/') fail("namespace", ns, "must not end with '/'");
  check_tokens("namespace", ns, ns.substr(1));
}

void validate_topic_name(std::string_view name) {
  if (name.empty()) fail("topic name", name, "must not be empty");
  std::string_view body = name;
  if (body.front() == '~') {
    if (body.size() == 1) return;
    if (body[1] != '/') fail("topic name", name, "'~' must be followed by '/'");
    body = body.substr(2);
    if (body.empty()) fail("topic name", name, "must not end with '/'");
  } else if (body.front() == '/') {
    body = body.substr(1);
    if (body.empty()) fail("topic name", name, "'/' alone is not a topic");
  }
  // Substitutions {node}/{ns} are allowed as whole tokens; check the rest.
  std::string plain;
  for (size_t i = 0; i < body.size(); ++i) {
    if (body[i] == '{') {
      const size_t close = body.find('}', i);
      if (close == std::string_view::npos) fail("topic name", name, "unbalanced '{'");
      const std::string_view sub = body.substr(i + 1, close - i - 1);
      if (sub != "node" && sub != "ns" && sub != "namespace")
        fail("topic name", name, "unknown substitution {" + std::string(sub) + "}");
      plain += "x";
      i = close;
    } else {
      plain += body[i];
    }
  }
  check_tokens("topic name", name, plain);
}

std::string normalize_namespace(std::string_view ns) {
  std::string out(ns);
  if (out.empty() || out.front() != '/') out.insert(out.begin(), '/');
  while (out.size() > 1 && out.back() == '/') out.pop_back();
  validate_namespace(out);
  return out;
}

std::string node_fqn(std::string_view ns, std::string_view node_name) {
  return ns == "/" ? "/" + std::string(node_name) : std::string(ns) + "/" + std::string(node_name);
}

std::string expand_topic_name(std::string_view name, std::string_view node_name, std::string_view node_namespace) {
  validate_topic_name(name);
  std::string out;
  if (name.front() == '~') {
    out = node_fqn(node_namespace, node_name) + std::string(name.substr(1));
  } else if (name.front() == '/') {
    out = std::string(name);
  } else {
    out = (node_namespace == "/" ? std::string("/") : std::string(node_namespace) + "/") + std::string(name);
  }
  auto replace_all = [&out](const std::string& from, const std::string& to) {
    for (size_t pos = out.find(from); pos != std::string::npos; pos = out.find(from, pos + to.size()))
      out.replace(pos, from.size(), to);
  };
  const std::string ns_body = node_namespace == "/" ? "" : std::string(node_namespace.substr(1));
  replace_all("{node}", std::string(node_name));
  replace_all("{namespace}", ns_body);
  replace_all("{ns}", ns_body);
  // An empty {ns} can leave "//"; collapse it.
  for (size_t pos = out.find("//"); pos != std::string::npos; pos = out.find("//")) out.erase(pos, 1);
  validate_topic_name(out);
  return out;
}

std::string dds_topic_name(std::string_view fqn) {
  return "rt" + std::string(fqn);
}
std::string dds_request_topic(std::string_view fqn) {
  return "rq" + std::string(fqn) + "Request";
}
std::string dds_reply_topic(std::string_view fqn) {
  return "rr" + std::string(fqn) + "Reply";
}

std::string dds_type_name(std::string_view ros_type) {
  const size_t last = ros_type.rfind('/');
  if (last == std::string_view::npos) return std::string(ros_type);
  std::string ns(ros_type.substr(0, last));
  for (size_t pos = ns.find('/'); pos != std::string::npos; pos = ns.find('/')) ns.replace(pos, 1, "::");
  return ns + "::dds_::" + std::string(ros_type.substr(last + 1)) + "_";
}

std::string ros_type_name(std::string_view dds_type) {
  const size_t marker = dds_type.find("::dds_::");
  if (marker == std::string_view::npos || dds_type.empty() || dds_type.back() != '_') return std::string(dds_type);
  std::string ns(dds_type.substr(0, marker));
  for (size_t pos = ns.find("::"); pos != std::string::npos; pos = ns.find("::")) ns.replace(pos, 2, "/");
  const std::string_view tail = dds_type.substr(marker + 8);
  return ns + "/" + std::string(tail.substr(0, tail.size() - 1));
}

bool has_suffix(std::string_view s, std::string_view tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string node_logger_name(const std::string& ns, const std::string& name) {
  std::string out;
  for (const char c : ns.size() > 1 ? ns.substr(1) : std::string()) out += c == '/' ? '.' : c;
  return out.empty() ? name : out + "." + name;
}

}  // namespace alphanav::runtime

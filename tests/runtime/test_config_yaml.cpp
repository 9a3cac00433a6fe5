// Params and launch files a careless or hostile user writes (tests/hostile/params):
// each is refused with a ConfigError naming the file and what was wrong, without
// a crash and without memory out of proportion to the file.
#include <sys/resource.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "alphanav/runtime/errors.hpp"
#include "alphanav/runtime/launch.hpp"
#include "alphanav/runtime/params_file.hpp"

using namespace alphanav::runtime;

namespace {
const std::string kDir = std::string(ALPHANAV_SOURCE_DIR) + "/tests/hostile/params/";

long peak_rss_kb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

template <class Load>
std::string refusal(Load load) {
  try {
    load();
  } catch (const ConfigError& e) {
    return e.what();
  }
  FAIL("accepted");
  return {};
}

void check_has(const std::string& what, std::initializer_list<const char*> words) {
  INFO(what);
  for (const char* w : words) CHECK(what.find(w) != std::string::npos);
}
}  // namespace

TEST_CASE("config yaml: a 30000-digit integer is refused naming file, line and key, without a crash") {
  check_has(refusal([] { load_params_file(kDir + "long_integer.params.yaml"); }),
            {"long_integer.params.yaml:3:", "key 'period'", "does not fit in 64 bits", "(30000 characters)"});
  check_has(refusal([] { load_launch_file(kDir + "long_integer_inline.launch.yaml"); }),
            {"long_integer_inline.launch.yaml", "key 'period'", "does not fit in 64 bits"});
}

TEST_CASE("config yaml: a 30000-digit decimal is read as the double it rounds to") {
  const auto entries = load_params_file(kDir + "long_float.params.yaml");
  REQUIRE(entries.size() == 1);
  CHECK(std::get<double>(entries[0].params.at("period").value) == 0.0);  // 5e-30001: below the smallest double
  const auto tiny = parse_params_yaml("n:\n  ros__parameters: {a: -1e-400, b: 2.5e-3, c: +7, d: 1e308}\n", "t.yaml");
  CHECK(std::get<double>(tiny[0].params.at("a").value) == 0.0);
  CHECK(std::get<double>(tiny[0].params.at("b").value) == 2.5e-3);
  CHECK(std::get<std::int64_t>(tiny[0].params.at("c").value) == 7);
  CHECK(std::get<double>(tiny[0].params.at("d").value) == 1e308);
  CHECK_THROWS_WITH(parse_params_yaml("n:\n  ros__parameters: {a: -12.5e308}\n", "t.yaml"),
                    Catch::Contains("outside a double's range"));
}

TEST_CASE("config yaml: a number beyond a double's range names the key and the range") {
  check_has(refusal([] { load_params_file(kDir + "huge_exponent.params.yaml"); }),
            {"huge_exponent.params.yaml:3:", "key 'period'", "1e999", "outside a double's range"});
}

TEST_CASE("config yaml: aliases are refused before they are expanded") {
  const long before = peak_rss_kb();
  check_has(refusal([] { load_params_file(kDir + "alias_bomb.params.yaml"); }),
            {"alias_bomb.params.yaml:3:", "anchors (&name) are not allowed"});
  check_has(refusal([] { load_launch_file(kDir + "alias_bomb.launch.yaml"); }),
            {"alias_bomb.launch.yaml:4:", "not allowed in parameter and launch files"});
  CHECK(peak_rss_kb() - before < 16 * 1024);
  check_has(refusal([] { parse_params_yaml("n:\n  ros__parameters:\n    a: *x\n", "alias.yaml"); }),
            {"alias.yaml:3:8", "anchor"});
}

TEST_CASE("config yaml: nesting is bounded, complex keys and second documents are refused") {
  check_has(refusal([] { load_params_file(kDir + "deep_nesting.params.yaml"); }),
            {"deep_nesting.params.yaml:3:", "nested more than 64 levels"});
  check_has(refusal([] { load_params_file(kDir + "complex_key.params.yaml"); }),
            {"complex_key.params.yaml:3:", "a key must be a plain name, not a list"});
  check_has(refusal([] { load_params_file(kDir + "two_documents.params.yaml"); }),
            {"two_documents.params.yaml", "more than one YAML document"});
}

TEST_CASE("config yaml: a directory or a missing file is named as such") {
  const auto dir = std::filesystem::temp_directory_path() / ("alphanav_dir_" + std::to_string(::getpid()) + ".yaml");
  std::filesystem::create_directories(dir);
  check_has(refusal([&] { load_params_file(dir.string()); }), {".yaml: is a directory, not a params file"});
  check_has(refusal([&] { load_launch_file(dir.string()); }), {".yaml: is a directory, not a launch file"});
  std::filesystem::remove(dir);
  check_has(refusal([] { load_params_file(kDir + "no_such.yaml"); }), {"no_such.yaml: cannot open params file"});
}

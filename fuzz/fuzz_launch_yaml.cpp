// Launch files (parse_launch_yaml): a description or a ConfigError, whatever the text.
#include "alphanav/runtime/errors.hpp"
#include "alphanav/runtime/launch.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    alphanav::runtime::parse_launch_yaml(alphanav::fuzz::as_text(data, size), "/nonexistent/fuzz.yaml");
  } catch (const alphanav::runtime::ConfigError&) {
  }
  return 0;
}

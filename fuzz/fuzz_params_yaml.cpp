// ROS 2 params files (parse_params_yaml): any text is a list of entries or a ConfigError.
#include "alphanav/runtime/errors.hpp"
#include "alphanav/runtime/params_file.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    alphanav::runtime::parse_params_yaml(alphanav::fuzz::as_text(data, size), "fuzz.params.yaml");
  } catch (const alphanav::runtime::ConfigError&) {
  }
  return 0;
}

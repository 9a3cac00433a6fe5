// What a Foxglove client sends the live-view server: a text frame (JSON ops)
// and a binary frame (clientPublish, service calls). Values or ProtocolError.
#include "alphanav/foxglove/protocol.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view frame(reinterpret_cast<const char*>(data), size);
  try {
    alphanav::foxglove::parse_client_text(frame);
  } catch (const alphanav::foxglove::ProtocolError&) {
  }
  try {
    alphanav::foxglove::parse_client_binary(frame);
  } catch (const alphanav::foxglove::ProtocolError&) {
  }
  return 0;
}

// MCAP files as the player and `bag info` read them: the summary, then every
// message. Values or McapError, never a crash, whatever the bytes.
// Set ALPHANAV_FUZZ_SEEDS=DIR to write small files of our writer there (each compression).
#include <cstdlib>

#include "alphanav/mcap/reader.hpp"
#include "alphanav/mcap/writer.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const char* dir = std::getenv("ALPHANAV_FUZZ_SEEDS");
  if (dir == nullptr) return 0;
  using alphanav::mcap::Compression;
  for (const auto c : {Compression::kNone, Compression::kZstd, Compression::kLz4}) {
    alphanav::mcap::WriterOptions o;
    o.compression = c;
    o.chunk_size = 64;  // several chunks
    alphanav::mcap::Writer w(std::string(dir) + "/seed_" + alphanav::mcap::compression_name(c) + ".mcap", o);
    const auto schema = w.add_schema("std_msgs/msg/String", "ros2msg", "string data");
    const auto channel = w.add_channel(schema, "/chatter", "cdr", {{"offered_qos_profiles", ""}});
    const std::uint8_t cdr[] = {0, 1, 0, 0, 6, 0, 0, 0, 'h', 'e', 'l', 'l', 'o', 0};
    for (std::uint32_t i = 0; i < 6; ++i) w.write(channel, i, 1000 * i, 1000 * i, cdr, sizeof cdr);
    w.close();
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    alphanav::mcap::Reader r(alphanav::fuzz::as_file(data, size, "x.mcap"));
    std::size_t n = 0;
    r.for_each_message([&n](const alphanav::mcap::Message&, const alphanav::mcap::Channel&) { return ++n < 100000; });
  } catch (const alphanav::mcap::McapError&) {
  }
  return 0;
}

// MCAP files written and read back with each compression; a file cut short
// (the writer killed) still gives every complete chunk and says it was not
// closed; damaged files are errors naming what and where.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <unistd.h>

#include "alphanav/mcap/reader.hpp"
#include "alphanav/mcap/writer.hpp"

using namespace alphanav::mcap;
namespace fs = std::filesystem;

namespace {

std::string temp_path(const std::string& name) {
  return (fs::temp_directory_path() / ("alphanav_mcap_" + std::to_string(::getpid()) + "_" + name)).string();
}

std::vector<std::uint8_t> payload(int i) {
  std::vector<std::uint8_t> p = {0, 1, 0, 0};
  for (int k = 0; k < 100 + (i % 7) * 50; ++k) p.push_back(static_cast<std::uint8_t>(i * 31 + k));
  return p;
}

// Writes `n` messages on two channels, chunks of about 4 KiB.
void write_file(const std::string& path, Compression c, int n) {
  Writer w(path, {"ros2", "test", c, 4096});
  const auto s = w.add_schema("std_msgs/msg/String", "ros2msg", "string data");
  const auto a = w.add_channel(s, "/a", "cdr", {{"offered_qos_profiles", "- history: 3"}});
  const auto b = w.add_channel(s, "/b", "cdr", {});
  for (int i = 0; i < n; ++i) {
    const auto p = payload(i);
    w.write(i % 3 == 0 ? b : a, static_cast<std::uint32_t>(i), 1000 + 10 * static_cast<std::uint64_t>(i),
            500 + static_cast<std::uint64_t>(i), p.data(), p.size());
  }
  w.close();
}

std::vector<Message> read_all(Reader& r) {
  std::vector<Message> out;
  r.for_each_message([&](const Message& m, const Channel&) {
    out.push_back(m);
    return true;
  });
  return out;
}

std::vector<char> bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
void put_bytes(const std::string& path, const std::vector<char>& b) {
  std::ofstream(path, std::ios::binary).write(b.data(), static_cast<std::streamsize>(b.size()));
}

}  // namespace

TEST_CASE("every compression round-trips: summary, channels and every message in order") {
  for (const Compression c : {Compression::kNone, Compression::kZstd, Compression::kLz4}) {
    INFO(compression_name(c));
    const std::string path = temp_path(std::string("rt_") + compression_name(c) + ".mcap");
    write_file(path, c, 300);
    Reader r(path);
    const FileSummary& s = r.summary();
    CHECK(s.closed);
    CHECK(s.warnings.empty());
    CHECK(s.profile == "ros2");
    CHECK(s.statistics.message_count == 300);
    CHECK(s.statistics.channel_message_counts.at(1) == 100);  // /b: every third
    CHECK(s.statistics.chunk_count > 5);
    CHECK(s.statistics.message_start_time == 1000);
    CHECK(s.statistics.message_end_time == 1000 + 10 * 299);
    CHECK(s.compressions == std::set<std::string>{compression_name(c)});
    REQUIRE(s.channels.size() == 2);
    CHECK(s.channels.at(0).topic == "/a");
    CHECK(s.channels.at(0).metadata.at("offered_qos_profiles") == "- history: 3");
    CHECK(s.schemas.at(1).data == "string data");
    const auto all = read_all(r);
    REQUIRE(all.size() == 300);
    for (int i = 0; i < 300; ++i) {
      CHECK(all[static_cast<std::size_t>(i)].sequence == static_cast<std::uint32_t>(i));
      CHECK(all[static_cast<std::size_t>(i)].data == payload(i));
      CHECK(all[static_cast<std::size_t>(i)].publish_time == 500 + static_cast<std::uint64_t>(i));
    }
    fs::remove(path);
  }
}

TEST_CASE("a file its writer never closed gives every complete chunk and says so") {
  const std::string path = temp_path("open.mcap"), cut = temp_path("cut.mcap");
  {
    Writer w(path, {"ros2", "test", Compression::kZstd, 4096});
    const auto s = w.add_schema("std_msgs/msg/String", "ros2msg", "string data");
    const auto a = w.add_channel(s, "/a", "cdr", {});
    for (int i = 0; i < 200; ++i) {
      const auto p = payload(i);
      w.write(a, static_cast<std::uint32_t>(i), 1000 + static_cast<std::uint64_t>(i), 0, p.data(), p.size());
    }
    // As a SIGKILL would leave it: what the writer flushed (whole chunks), no summary.
    fs::copy_file(path, cut, fs::copy_options::overwrite_existing);
    const std::uint64_t chunks = w.statistics().chunk_count;
    Reader r(cut);
    CHECK_FALSE(r.summary().closed);
    REQUIRE_FALSE(r.summary().warnings.empty());
    CHECK_THAT(r.summary().warnings.front(), Catch::Contains("not closed"));
    CHECK(r.summary().statistics.chunk_count == chunks);
    const auto got = read_all(r);
    CHECK(got.size() == r.summary().statistics.message_count);
    CHECK(got.size() > 100);
    CHECK(got.size() < 200);  // the open chunk was not on disk yet
  }
  // Cut inside a chunk: the chunks before it are read, the rest reported.
  auto b = bytes_of(cut);
  b.resize(b.size() - 100);
  put_bytes(cut, b);
  Reader r(cut);
  CHECK_FALSE(r.summary().closed);
  CHECK_THAT(r.summary().warnings.back(), Catch::Contains("cut off"));
  CHECK(read_all(r).size() == r.summary().statistics.message_count);
  fs::remove(path);
  fs::remove(cut);
}

TEST_CASE("damaged files are errors naming the file and what is wrong") {
  const std::string path = temp_path("bad.mcap");
  SECTION("not MCAP") {
    put_bytes(path, std::vector<char>(100, 'x'));
    CHECK_THROWS_WITH(Reader(path), Catch::Contains(path) && Catch::Contains("not an MCAP file"));
  }
  SECTION("a chunk's CRC") {
    write_file(path, Compression::kNone, 50);
    auto b = bytes_of(path);
    const std::string needle(reinterpret_cast<const char*>(payload(7).data()) + 4, 40);
    const auto at = std::string(b.begin(), b.end()).find(needle);
    REQUIRE(at != std::string::npos);
    b[at + 5] ^= 0x55;
    put_bytes(path, b);
    Reader r(path);  // the summary is intact
    CHECK_THROWS_WITH(read_all(r), Catch::Contains("CRC") && Catch::Contains("byte"));
  }
  SECTION("an unknown compression") {
    write_file(path, Compression::kZstd, 50);
    auto b = bytes_of(path);
    std::string s(b.begin(), b.end());
    for (auto at = s.find("zstd"); at != std::string::npos; at = s.find("zstd", at + 1)) b[at + 3] = 'X';
    put_bytes(path, b);
    // The summary's CRC no longer matches (its chunk indexes name the compression too).
    CHECK_THROWS_WITH(Reader(path), Catch::Contains("CRC"));
  }
  SECTION("an unknown compression in a file without a summary") {
    {
      Writer w(path, {"ros2", "test", Compression::kZstd, 1024});
      const auto c = w.add_channel(w.add_schema("s/msg/T", "ros2msg", ""), "/a", "cdr", {});
      for (int i = 0; i < 50; ++i) {
        const auto p = payload(i);
        w.write(c, 0, 1, 1, p.data(), p.size());
      }
      const std::string open = temp_path("open2.mcap");
      fs::copy_file(path, open, fs::copy_options::overwrite_existing);
      auto b = bytes_of(open);
      std::string s(b.begin(), b.end());
      b[s.find("zstd") + 3] = 'X';
      put_bytes(open, b);
      CHECK_THROWS_WITH(Reader(open), Catch::Contains("unknown chunk compression 'zstX'") && Catch::Contains("byte"));
      fs::remove(open);
    }
  }
  SECTION("the summary's CRC") {
    write_file(path, Compression::kLz4, 50);
    auto b = bytes_of(path);
    b[b.size() - 60] ^= 0x01;  // in the summary offsets
    put_bytes(path, b);
    CHECK_THROWS_WITH(Reader(path), Catch::Contains("summary's CRC"));
  }
  fs::remove(path);
}

TEST_CASE("a file that is not MCAP is refused without leaving its descriptor open") {
  // Found by fuzz/fuzz_mcap: a constructor that threw kept its FILE, and a
  // player or `bag info` over many bad files ran out of descriptors.
  const auto count_fds = [] {
    return std::distance(std::filesystem::directory_iterator("/proc/self/fd"), std::filesystem::directory_iterator{});
  };
  const std::string path = std::filesystem::temp_directory_path() / ("not_mcap_" + std::to_string(::getpid()));
  std::ofstream(path) << "hello, this is not an MCAP file";
  const auto before = count_fds();
  for (int i = 0; i < 200; ++i) CHECK_THROWS_AS(alphanav::mcap::Reader(path), alphanav::mcap::McapError);
  CHECK(count_fds() == before);
  std::filesystem::remove(path);
}

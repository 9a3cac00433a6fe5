// MCAP (mcap.dev/spec, version 0): the container rosbag2 writes by default
// since Iron. The records this library reads and writes, as values. All
// integers little endian; times are nanoseconds (log time: when the
// recorder received the message; publish time: the sample's source stamp).
#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace alphanav::mcap {

/// A file (or bytes) that is not MCAP as the spec says: the message names
/// the file, the byte offset and what was found there.
class McapError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

/// "\x89MCAP0\r\n", at the start and at the end of every file.
inline constexpr char kMagic[8] = {'\x89', 'M', 'C', 'A', 'P', '0', '\r', '\n'};

enum class Compression { kNone, kZstd, kLz4 };
/// "" | "zstd" | "lz4", as chunks name it.
const char* compression_name(Compression c);
/// The compression a chunk names; McapError for one this library cannot read.
Compression parse_compression(const std::string& name);

struct Schema {
  std::uint16_t id = 0;  ///< 1.. (0 means "no schema")
  std::string name;      ///< "sensor_msgs/msg/Image"
  std::string encoding;  ///< "ros2msg"
  std::string data;      ///< the definition text
};

struct Channel {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;
  std::string topic;                            ///< "/camera/camera/depth/image_rect_raw"
  std::string message_encoding;                 ///< "cdr"
  std::map<std::string, std::string> metadata;  ///< rosbag2: offered_qos_profiles, topic_type_hash
};

struct Message {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0;      ///< [ns] received
  std::uint64_t publish_time = 0;  ///< [ns] the sample's source timestamp
  std::vector<std::uint8_t> data;  ///< for ros2: the CDR, encapsulation header first
};

struct Statistics {
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0;
  std::uint32_t attachment_count = 0;
  std::uint32_t metadata_count = 0;
  std::uint32_t chunk_count = 0;
  std::uint64_t message_start_time = 0;  ///< [ns] the first message's log time (0 when none)
  std::uint64_t message_end_time = 0;    ///< [ns] the last's
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
};

}  // namespace alphanav::mcap

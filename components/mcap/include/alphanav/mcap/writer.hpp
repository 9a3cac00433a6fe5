// Writes an MCAP file as rosbag2's MCAP storage does: Header (profile
// "ros2"), Schema and Channel records in the data section as they are added,
// messages in chunks (compressed, each followed by its Message Index records
// and flushed to disk, so that after a crash every complete chunk is still
// readable), then DataEnd, the summary (schemas, channels, Statistics, Chunk
// Indexes, Metadata Indexes, with Summary Offsets), Footer and magic.
// Not synchronized: one thread at a time.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "alphanav/mcap/records.hpp"

namespace alphanav::mcap {

struct WriterOptions {
  std::string profile = "ros2";
  std::string library = "alphanav";
  Compression compression = Compression::kZstd;
  std::size_t chunk_size = 1u << 20;  ///< [bytes] uncompressed records per chunk before it is written
};

class Writer {
 public:
  /// Creates `path` (truncating it). Throws McapError naming it.
  Writer(std::string path, WriterOptions options = {});
  /// Closes the file if close() was not called (errors only logged to stderr).
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  /// A schema; returns its id (1..).
  std::uint16_t add_schema(const std::string& name, const std::string& encoding, const std::string& data);
  /// A channel on `schema_id`; returns its id.
  std::uint16_t add_channel(std::uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                            const std::map<std::string, std::string>& metadata);
  /// One message; `log_time` should not decrease by much (readers order by it).
  void write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time, std::uint64_t publish_time,
             const std::uint8_t* data, std::size_t size);
  /// A Metadata record (rosbag2 writes one named "rosbag2").
  void add_metadata(const std::string& name, const std::map<std::string, std::string>& values);
  /// Writes the last chunk, the summary and the footer, and closes the file. Throws McapError.
  void close();

  const Statistics& statistics() const { return stats_; }
  const std::string& path() const { return path_; }

 private:
  struct ChunkIndexEntry {
    std::uint64_t start_time, end_time, offset, length, index_length, compressed, uncompressed;
    std::map<std::uint16_t, std::uint64_t> index_offsets;
    Compression compression;
  };
  void put(const void* data, std::size_t size);
  void put_record(Opcode op, const std::vector<std::uint8_t>& body);
  void flush_chunk();

  std::string path_;
  WriterOptions options_;
  std::FILE* file_ = nullptr;
  std::uint64_t offset_ = 0;
  std::uint32_t data_crc_ = 0;
  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> metadata_index_;  // offset, length
  std::vector<std::string> metadata_names_;
  std::vector<ChunkIndexEntry> chunk_indexes_;
  Statistics stats_;
  // The open chunk.
  std::vector<std::uint8_t> chunk_;
  std::uint64_t chunk_start_ = 0, chunk_end_ = 0;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;  // time, offset
};

}  // namespace alphanav::mcap

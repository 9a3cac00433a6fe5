// Reads MCAP files: ours and rosbag2's (chunks uncompressed, zstd or lz4;
// schemas and channels inside or outside chunks). A file that was not closed
// (its writer killed) is read as far as its last complete record, and says
// so; a CRC that does not match, an unknown compression or a record that
// runs past the end of a closed file is an McapError naming the file and
// the byte offset.
#pragma once

#include <cstdio>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "alphanav/mcap/records.hpp"

namespace alphanav::mcap {

/// What `alphanav bag info` shows.
struct FileSummary {
  std::string profile, library;
  bool closed = false;          ///< footer and summary present and valid
  std::uint64_t file_size = 0;  ///< [bytes]
  std::map<std::uint16_t, Schema> schemas;
  std::map<std::uint16_t, Channel> channels;
  Statistics statistics;               ///< the summary's, or counted by reading every chunk
  std::set<std::string> compressions;  ///< of the chunks ("" for none)
  std::vector<std::string> warnings;   ///< e.g. "not closed: read up to byte N of M"
};

class Reader {
 public:
  /// Opens and summarizes `path` (reads every chunk when the file has no
  /// valid summary). Throws McapError.
  explicit Reader(std::string path);
  ~Reader();
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  const FileSummary& summary() const { return summary_; }
  const std::string& path() const { return path_; }

  /// Calls `f` with each message and its channel, chunk by chunk in file
  /// order and within a chunk by log time; stops when `f` returns false.
  /// Throws McapError for a bad chunk (CRC, compression).
  void for_each_message(const std::function<bool(const Message&, const Channel&)>& f);

 private:
  struct Record {
    Opcode op;
    std::uint64_t offset;  // of the opcode
    std::vector<std::uint8_t> body;
  };
  /// The record at `offset`; false at a clean end or (for an unclosed file)
  /// a record cut short.
  bool read_record(std::uint64_t offset, Record& r, std::uint64_t end);
  bool read_summary();
  void scan(const std::function<bool(const Message&, const Channel&)>* f);
  void chunk_messages(const Record& r, std::vector<Message>& out);
  void take(const Record& r, const std::function<bool(const Message&, const Channel&)>* f, bool& go_on);
  std::string where(std::uint64_t offset) const;

  std::string path_;
  // Owned, so that a constructor that throws (a file that is not MCAP) still
  // closes it: a leak of one FILE per bad file ran a fuzzer out of descriptors.
  struct Close {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  std::unique_ptr<std::FILE, Close> file_;
  FileSummary summary_;
  std::uint64_t data_start_ = 0;
  bool counting_ = false;  // scan() fills the statistics (no summary)
};

}  // namespace alphanav::mcap

#include "alphanav/mcap/writer.hpp"

#include <cerrno>
#include <cstring>
#include <iostream>

#include "byte_io.hpp"
#include "compression.hpp"
#include "crc32.hpp"

namespace alphanav::mcap {

Writer::Writer(std::string path, WriterOptions options) : path_(std::move(path)), options_(std::move(options)) {
  file_ = std::fopen(path_.c_str(), "wb");
  if (file_ == nullptr) throw McapError("cannot create " + path_ + ": " + std::strerror(errno));
  try {
    put(kMagic, sizeof kMagic);
    ByteWriter h;
    h.string(options_.profile);
    h.string(options_.library);
    put_record(Opcode::kHeader, h.bytes);
    std::fflush(file_);
  } catch (...) {  // no destructor runs for a constructor that throws: close here
    std::fclose(file_);
    file_ = nullptr;
    throw;
  }
}

Writer::~Writer() {
  if (file_ == nullptr) return;
  try {
    close();
  } catch (const std::exception& e) {
    std::cerr << "mcap: closing " << path_ << ": " << e.what() << "\n";
  }
}

void Writer::put(const void* data, std::size_t size) {
  if (std::fwrite(data, 1, size, file_) != size)
    throw McapError("cannot write " + path_ + " at byte " + std::to_string(offset_) + ": " + std::strerror(errno));
  data_crc_ = crc32_update(data_crc_, data, size);
  offset_ += size;
}

void Writer::put_record(Opcode op, const std::vector<std::uint8_t>& body) {
  ByteWriter r;
  r.u8(static_cast<std::uint8_t>(op));
  r.u64(body.size());
  put(r.bytes.data(), r.bytes.size());
  put(body.data(), body.size());
}

namespace {
std::vector<std::uint8_t> schema_body(const Schema& s) {
  ByteWriter b;
  b.u16(s.id);
  b.string(s.name);
  b.string(s.encoding);
  b.u32(static_cast<std::uint32_t>(s.data.size()));
  b.raw(s.data.data(), s.data.size());
  return b.bytes;
}
std::vector<std::uint8_t> channel_body(const Channel& c) {
  ByteWriter b;
  b.u16(c.id);
  b.u16(c.schema_id);
  b.string(c.topic);
  b.string(c.message_encoding);
  b.string_map(c.metadata);
  return b.bytes;
}
}  // namespace

// Schemas and channels go straight into the data section (not into a chunk):
// a reader recovering a file cut short finds them even if the chunk that
// would have held them was lost.
std::uint16_t Writer::add_schema(const std::string& name, const std::string& encoding, const std::string& data) {
  Schema s{static_cast<std::uint16_t>(schemas_.size() + 1), name, encoding, data};
  put_record(Opcode::kSchema, schema_body(s));
  schemas_.push_back(std::move(s));
  ++stats_.schema_count;
  return schemas_.back().id;
}

std::uint16_t Writer::add_channel(std::uint16_t schema_id, const std::string& topic,
                                  const std::string& message_encoding,
                                  const std::map<std::string, std::string>& metadata) {
  Channel c{static_cast<std::uint16_t>(channels_.size()), schema_id, topic, message_encoding, metadata};
  put_record(Opcode::kChannel, channel_body(c));
  channels_.push_back(std::move(c));
  ++stats_.channel_count;
  std::fflush(file_);
  return channels_.back().id;
}

void Writer::write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time, std::uint64_t publish_time,
                   const std::uint8_t* data, std::size_t size) {
  if (channel_id >= channels_.size()) throw McapError("mcap: no channel " + std::to_string(channel_id));
  if (chunk_.empty()) chunk_start_ = chunk_end_ = log_time;
  chunk_index_[channel_id].push_back({log_time, chunk_.size()});
  ByteWriter m;
  m.u8(static_cast<std::uint8_t>(Opcode::kMessage));
  m.u64(2 + 4 + 8 + 8 + size);
  m.u16(channel_id);
  m.u32(sequence);
  m.u64(log_time);
  m.u64(publish_time);
  chunk_.insert(chunk_.end(), m.bytes.begin(), m.bytes.end());
  chunk_.insert(chunk_.end(), data, data + size);
  chunk_start_ = std::min(chunk_start_, log_time);
  chunk_end_ = std::max(chunk_end_, log_time);
  if (stats_.message_count == 0 || log_time < stats_.message_start_time) stats_.message_start_time = log_time;
  stats_.message_end_time = std::max(stats_.message_end_time, log_time);
  ++stats_.message_count;
  ++stats_.channel_message_counts[channel_id];
  if (chunk_.size() >= options_.chunk_size) flush_chunk();
}

void Writer::flush_chunk() {
  if (chunk_.empty()) return;
  const std::vector<std::uint8_t> packed = compress(options_.compression, chunk_);
  ChunkIndexEntry e{};
  e.start_time = chunk_start_;
  e.end_time = chunk_end_;
  e.offset = offset_;
  e.compressed = packed.size();
  e.uncompressed = chunk_.size();
  e.compression = options_.compression;
  ByteWriter c;
  c.u64(chunk_start_);
  c.u64(chunk_end_);
  c.u64(chunk_.size());
  c.u32(crc32_update(0, chunk_.data(), chunk_.size()));
  c.string(compression_name(options_.compression));
  c.u64(packed.size());
  c.raw(packed.data(), packed.size());
  put_record(Opcode::kChunk, c.bytes);
  e.length = offset_ - e.offset;
  const std::uint64_t index_start = offset_;
  for (const auto& [channel, entries] : chunk_index_) {
    e.index_offsets[channel] = offset_;
    ByteWriter mi;
    mi.u16(channel);
    mi.u32(static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [t, off] : entries) {
      mi.u64(t);
      mi.u64(off);
    }
    put_record(Opcode::kMessageIndex, mi.bytes);
  }
  e.index_length = offset_ - index_start;
  chunk_indexes_.push_back(std::move(e));
  ++stats_.chunk_count;
  chunk_.clear();
  chunk_index_.clear();
  // On disk now: a crash after this loses nothing up to here.
  if (std::fflush(file_) != 0) throw McapError("cannot write " + path_ + ": " + std::strerror(errno));
}

void Writer::add_metadata(const std::string& name, const std::map<std::string, std::string>& values) {
  flush_chunk();  // outside chunks, in order
  const std::uint64_t at = offset_;
  ByteWriter b;
  b.string(name);
  b.string_map(values);
  put_record(Opcode::kMetadata, b.bytes);
  metadata_index_.push_back({at, offset_ - at});
  metadata_names_.push_back(name);
  ++stats_.metadata_count;
}

void Writer::close() {
  if (file_ == nullptr) return;
  flush_chunk();
  ByteWriter de;
  de.u32(data_crc_);
  put_record(Opcode::kDataEnd, de.bytes);

  // The summary, group by group; its CRC runs from here through the footer's second field.
  const std::uint64_t summary_start = offset_;
  data_crc_ = 0;  // put() keeps a CRC: from now on, the summary's
  struct Group {
    Opcode op;
    std::uint64_t start, length;
  };
  std::vector<Group> groups;
  auto group = [&](Opcode op, auto&& write_all) {
    const std::uint64_t start = offset_;
    write_all();
    if (offset_ > start) groups.push_back({op, start, offset_ - start});
  };
  group(Opcode::kSchema, [&] {
    for (const auto& s : schemas_) put_record(Opcode::kSchema, schema_body(s));
  });
  group(Opcode::kChannel, [&] {
    for (const auto& c : channels_) put_record(Opcode::kChannel, channel_body(c));
  });
  group(Opcode::kStatistics, [&] {
    ByteWriter s;
    s.u64(stats_.message_count);
    s.u16(stats_.schema_count);
    s.u32(stats_.channel_count);
    s.u32(stats_.attachment_count);
    s.u32(stats_.metadata_count);
    s.u32(stats_.chunk_count);
    s.u64(stats_.message_start_time);
    s.u64(stats_.message_end_time);
    s.u16_u64_map(stats_.channel_message_counts);
    put_record(Opcode::kStatistics, s.bytes);
  });
  group(Opcode::kChunkIndex, [&] {
    for (const auto& e : chunk_indexes_) {
      ByteWriter c;
      c.u64(e.start_time);
      c.u64(e.end_time);
      c.u64(e.offset);
      c.u64(e.length);
      c.u16_u64_map(e.index_offsets);
      c.u64(e.index_length);
      c.string(compression_name(e.compression));
      c.u64(e.compressed);
      c.u64(e.uncompressed);
      put_record(Opcode::kChunkIndex, c.bytes);
    }
  });
  group(Opcode::kMetadataIndex, [&] {
    for (std::size_t i = 0; i < metadata_index_.size(); ++i) {
      ByteWriter m;
      m.u64(metadata_index_[i].first);
      m.u64(metadata_index_[i].second);
      m.string(metadata_names_[i]);
      put_record(Opcode::kMetadataIndex, m.bytes);
    }
  });
  const std::uint64_t summary_offset_start = offset_;
  for (const auto& g : groups) {
    ByteWriter so;
    so.u8(static_cast<std::uint8_t>(g.op));
    so.u64(g.start);
    so.u64(g.length);
    put_record(Opcode::kSummaryOffset, so.bytes);
  }
  ByteWriter f;
  f.u8(static_cast<std::uint8_t>(Opcode::kFooter));
  f.u64(8 + 8 + 4);
  f.u64(summary_start);
  f.u64(summary_offset_start);
  put(f.bytes.data(), f.bytes.size());
  ByteWriter crc;
  crc.u32(data_crc_);
  put(crc.bytes.data(), crc.bytes.size());
  put(kMagic, sizeof kMagic);
  std::FILE* f_ = file_;
  file_ = nullptr;
  if (std::fclose(f_) != 0) throw McapError("cannot close " + path_ + ": " + std::strerror(errno));
}

}  // namespace alphanav::mcap

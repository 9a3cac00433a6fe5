#include "alphanav/mcap/reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "byte_io.hpp"
#include "compression.hpp"
#include "crc32.hpp"

namespace alphanav::mcap {
namespace {

constexpr std::uint64_t kRecordHeader = 1 + 8;
constexpr std::uint64_t kFooterSize = kRecordHeader + 8 + 8 + 4;

Schema parse_schema(ByteReader& b) {
  Schema s;
  s.id = b.u16();
  s.name = b.string();
  s.encoding = b.string();
  const std::uint32_t n = b.u32();
  const auto* p = b.take(n, "the schema's data");
  s.data.assign(reinterpret_cast<const char*>(p), n);
  return s;
}

Channel parse_channel(ByteReader& b) {
  Channel c;
  c.id = b.u16();
  c.schema_id = b.u16();
  c.topic = b.string();
  c.message_encoding = b.string();
  c.metadata = b.string_map();
  return c;
}

Message parse_message(ByteReader& b) {
  Message m;
  m.channel_id = b.u16();
  m.sequence = b.u32();
  m.log_time = b.u64();
  m.publish_time = b.u64();
  const std::size_t n = b.remaining();
  const auto* p = b.take(n, "the message data");
  m.data.assign(p, p + n);
  return m;
}

}  // namespace

Reader::Reader(std::string path) : path_(std::move(path)) {
  file_.reset(std::fopen(path_.c_str(), "rb"));
  if (file_ == nullptr) throw McapError("cannot open " + path_ + ": " + std::strerror(errno));
  std::fseek(file_.get(), 0, SEEK_END);
  summary_.file_size = static_cast<std::uint64_t>(std::ftell(file_.get()));
  char magic[8] = {};
  std::fseek(file_.get(), 0, SEEK_SET);
  if (std::fread(magic, 1, 8, file_.get()) != 8 || std::memcmp(magic, kMagic, 8) != 0)
    throw McapError(path_ + ": not an MCAP file (no MCAP magic at byte 0)");
  Record header;
  if (!read_record(8, header, summary_.file_size) || header.op != Opcode::kHeader)
    throw McapError(path_ + ": no Header record after the magic");
  ByteReader h(header.body.data(), header.body.size(), where(8));
  summary_.profile = h.string();
  summary_.library = h.string();
  data_start_ = 8 + kRecordHeader + header.body.size();
  if (!read_summary()) {
    // No (valid) summary: count by reading everything, as far as it goes.
    counting_ = true;
    scan(nullptr);
    counting_ = false;
  }
}

Reader::~Reader() = default;

std::string Reader::where(std::uint64_t offset) const {
  return path_ + " at byte " + std::to_string(offset);
}

bool Reader::read_record(std::uint64_t offset, Record& r, std::uint64_t end) {
  if (offset + kRecordHeader > end) return false;
  std::uint8_t head[kRecordHeader];
  std::fseek(file_.get(), static_cast<long>(offset), SEEK_SET);
  if (std::fread(head, 1, kRecordHeader, file_.get()) != kRecordHeader) return false;
  ByteReader h(head, kRecordHeader, where(offset));
  r.op = static_cast<Opcode>(h.u8());
  const std::uint64_t length = h.u64();
  r.offset = offset;
  if (length > end - offset - kRecordHeader) return false;  // cut short (or a length that is garbage)
  r.body.resize(static_cast<std::size_t>(length));
  return std::fread(r.body.data(), 1, r.body.size(), file_.get()) == r.body.size();
}

bool Reader::read_summary() {
  if (summary_.file_size < data_start_ + kFooterSize + 8) {
    summary_.warnings.push_back("not closed: no footer (the writer did not finish the file)");
    return false;
  }
  char magic[8] = {};
  std::fseek(file_.get(), static_cast<long>(summary_.file_size - 8), SEEK_SET);
  if (std::fread(magic, 1, 8, file_.get()) != 8 || std::memcmp(magic, kMagic, 8) != 0) {
    summary_.warnings.push_back("not closed: no MCAP magic at the end (the writer did not finish the file)");
    return false;
  }
  const std::uint64_t footer_at = summary_.file_size - 8 - kFooterSize;
  Record footer;
  if (!read_record(footer_at, footer, summary_.file_size - 8) || footer.op != Opcode::kFooter)
    throw McapError(where(footer_at) + ": the file ends with the magic but no Footer record before it");
  ByteReader f(footer.body.data(), footer.body.size(), where(footer_at));
  const std::uint64_t summary_start = f.u64();
  f.u64();  // summary_offset_start: the groups are read in one pass here
  const std::uint32_t summary_crc = f.u32();
  summary_.closed = true;
  if (summary_start == 0) {
    summary_.warnings.push_back("closed, but without a summary: counted by reading");
    return false;
  }
  if (summary_start < data_start_ || summary_start > footer_at)
    throw McapError(where(footer_at) + ": the footer's summary start " + std::to_string(summary_start) +
                    " is outside the file's records");
  // The summary's CRC covers it through the footer's summary_offset_start.
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(footer_at + kRecordHeader + 16 - summary_start));
  std::fseek(file_.get(), static_cast<long>(summary_start), SEEK_SET);
  if (std::fread(bytes.data(), 1, bytes.size(), file_.get()) != bytes.size())
    throw McapError(where(summary_start) + ": short read");
  if (summary_crc != 0 && crc32_update(0, bytes.data(), bytes.size()) != summary_crc)
    throw McapError(where(summary_start) + ": the summary's CRC does not match (the file is damaged)");
  for (std::uint64_t at = summary_start; at < footer_at;) {
    Record r;
    if (!read_record(at, r, footer_at)) throw McapError(where(at) + ": a summary record runs past the footer");
    ByteReader b(r.body.data(), r.body.size(), where(at));
    switch (r.op) {
      case Opcode::kSchema: {
        Schema s = parse_schema(b);
        summary_.schemas[s.id] = std::move(s);
        break;
      }
      case Opcode::kChannel: {
        Channel c = parse_channel(b);
        summary_.channels[c.id] = std::move(c);
        break;
      }
      case Opcode::kStatistics: {
        Statistics& s = summary_.statistics;
        s.message_count = b.u64();
        s.schema_count = b.u16();
        s.channel_count = b.u32();
        s.attachment_count = b.u32();
        s.metadata_count = b.u32();
        s.chunk_count = b.u32();
        s.message_start_time = b.u64();
        s.message_end_time = b.u64();
        s.channel_message_counts = b.u16_u64_map();
        break;
      }
      case Opcode::kChunkIndex: {
        for (int i = 0; i < 4; ++i) b.u64();  // times, offset, length
        const std::uint32_t n = b.u32();
        b.take(n, "the message index offsets");
        b.u64();
        summary_.compressions.insert(b.string());
        break;
      }
      default:
        break;  // summary offsets, metadata and attachment indexes, unknown records
    }
    at += kRecordHeader + r.body.size();
  }
  return true;
}

void Reader::chunk_messages(const Record& r, std::vector<Message>& out) {
  ByteReader b(r.body.data(), r.body.size(), where(r.offset) + " (chunk)");
  b.u64();
  b.u64();
  const std::uint64_t uncompressed_size = b.u64();
  const std::uint32_t crc = b.u32();
  const std::string compression = b.string();
  const std::uint64_t n = b.u64();
  const std::uint8_t* packed = b.take(n, "the chunk's records");
  Compression c;
  try {
    c = parse_compression(compression);
  } catch (const McapError& e) {
    throw McapError(where(r.offset) + ": " + e.what());
  }
  if (counting_) summary_.compressions.insert(compression);
  const auto records =
      decompress(c, packed, static_cast<std::size_t>(n), uncompressed_size, where(r.offset) + " (chunk)");
  if (crc != 0 && crc32_update(0, records.data(), records.size()) != crc)
    throw McapError(where(r.offset) + ": the chunk's CRC does not match its records (the file is damaged)");
  ByteReader in(records.data(), records.size(), where(r.offset) + " (in the chunk)");
  while (in.remaining() > 0) {
    const auto op = static_cast<Opcode>(in.u8());
    const std::uint64_t len = in.u64();
    ByteReader body(in.take(len, "a record"), static_cast<std::size_t>(len), where(r.offset) + " (in the chunk)");
    if (op == Opcode::kMessage) {
      out.push_back(parse_message(body));
    } else if (op == Opcode::kSchema) {
      Schema s = parse_schema(body);
      summary_.schemas.try_emplace(s.id, std::move(s));
    } else if (op == Opcode::kChannel) {
      Channel ch = parse_channel(body);
      summary_.channels.try_emplace(ch.id, std::move(ch));
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const Message& x, const Message& y) { return x.log_time < y.log_time; });
}

void Reader::take(const Record& r, const std::function<bool(const Message&, const Channel&)>* f, bool& go_on) {
  std::vector<Message> messages;
  ByteReader b(r.body.data(), r.body.size(), where(r.offset));
  switch (r.op) {
    case Opcode::kSchema: {
      Schema s = parse_schema(b);
      summary_.schemas.try_emplace(s.id, std::move(s));
      return;
    }
    case Opcode::kChannel: {
      Channel c = parse_channel(b);
      summary_.channels.try_emplace(c.id, std::move(c));
      return;
    }
    case Opcode::kMessage:
      messages.push_back(parse_message(b));
      break;
    case Opcode::kChunk:
      chunk_messages(r, messages);
      if (counting_) ++summary_.statistics.chunk_count;
      break;
    default:
      return;  // indexes, attachments, metadata, unknown records: skipped
  }
  for (const Message& m : messages) {
    const auto ch = summary_.channels.find(m.channel_id);
    if (ch == summary_.channels.end())
      throw McapError(where(r.offset) + ": a message on channel " + std::to_string(m.channel_id) +
                      ", which no Channel record defines");
    if (counting_) {
      Statistics& s = summary_.statistics;
      if (s.message_count == 0 || m.log_time < s.message_start_time) s.message_start_time = m.log_time;
      s.message_end_time = std::max(s.message_end_time, m.log_time);
      ++s.message_count;
      ++s.channel_message_counts[m.channel_id];
    }
    if (f != nullptr && !(*f)(m, ch->second)) {
      go_on = false;
      return;
    }
  }
}

void Reader::scan(const std::function<bool(const Message&, const Channel&)>* f) {
  const std::uint64_t end = summary_.file_size;
  std::uint64_t at = data_start_;
  bool go_on = true;
  while (go_on) {
    Record r;
    if (!read_record(at, r, end)) {
      if (at < end && !summary_.closed && counting_)
        summary_.warnings.push_back("not closed: read every complete record up to byte " + std::to_string(at) + " of " +
                                    std::to_string(end) + "; the rest was cut off");
      else if (at < end && summary_.closed)
        throw McapError(where(at) + ": a record runs past the end of the file");
      return;
    }
    if (r.op == Opcode::kDataEnd || r.op == Opcode::kFooter) return;
    take(r, f, go_on);
    at += kRecordHeader + r.body.size();
  }
}

void Reader::for_each_message(const std::function<bool(const Message&, const Channel&)>& f) {
  scan(&f);
}

}  // namespace alphanav::mcap

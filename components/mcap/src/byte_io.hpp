// Little-endian field writing and bounds-checked reading for MCAP records.
#pragma once

#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "alphanav/mcap/records.hpp"

namespace alphanav::mcap {

class ByteWriter {
 public:
  std::vector<std::uint8_t> bytes;
  void u8(std::uint8_t v) { bytes.push_back(v); }
  void u16(std::uint16_t v) { le(v, 2); }
  void u32(std::uint32_t v) { le(v, 4); }
  void u64(std::uint64_t v) { le(v, 8); }
  void raw(const void* p, std::size_t n) {
    const auto* b = static_cast<const std::uint8_t*>(p);
    bytes.insert(bytes.end(), b, b + n);
  }
  void string(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    raw(s.data(), s.size());
  }
  void string_map(const std::map<std::string, std::string>& m) {
    ByteWriter inner;
    for (const auto& [k, v] : m) {
      inner.string(k);
      inner.string(v);
    }
    u32(static_cast<std::uint32_t>(inner.bytes.size()));
    raw(inner.bytes.data(), inner.bytes.size());
  }
  /// A Map<uint16, uint64> (channel → count or offset): its byte length, then the pairs.
  void u16_u64_map(const std::map<std::uint16_t, std::uint64_t>& m) {
    u32(static_cast<std::uint32_t>(m.size() * 10));
    for (const auto& [k, v] : m) {
      u16(k);
      u64(v);
    }
  }

 private:
  void le(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) bytes.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
};

/// Reads fields from [p, p + size); every read past the end throws McapError
/// naming `what` (the record and its offset in the file).
class ByteReader {
 public:
  ByteReader(const std::uint8_t* p, std::size_t size, std::string what) : p_(p), size_(size), what_(std::move(what)) {}
  std::uint8_t u8() { return static_cast<std::uint8_t>(le(1)); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(le(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(le(4)); }
  std::uint64_t u64() { return le(8); }
  std::string string() {
    const std::uint32_t n = u32();
    need(n, "a string");
    std::string s(reinterpret_cast<const char*>(p_ + at_), n);
    at_ += n;
    return s;
  }
  std::map<std::string, std::string> string_map() {
    const std::uint32_t n = u32();
    need(n, "a map");
    ByteReader inner(p_ + at_, n, what_);
    at_ += n;
    std::map<std::string, std::string> m;
    while (inner.remaining() > 0) {
      std::string k = inner.string();
      m[k] = inner.string();
    }
    return m;
  }
  std::map<std::uint16_t, std::uint64_t> u16_u64_map() {
    const std::uint32_t n = u32();
    need(n, "a map");
    ByteReader inner(p_ + at_, n, what_);
    at_ += n;
    std::map<std::uint16_t, std::uint64_t> m;
    while (inner.remaining() > 0) {
      const std::uint16_t k = inner.u16();
      m[k] = inner.u64();
    }
    return m;
  }
  /// `n` bytes as a view.
  const std::uint8_t* take(std::uint64_t n, const char* field) {
    need(n, field);
    const std::uint8_t* at = p_ + at_;
    at_ += static_cast<std::size_t>(n);
    return at;
  }
  std::size_t remaining() const { return size_ - at_; }
  std::size_t position() const { return at_; }

 private:
  void need(std::uint64_t n, const char* field) const {
    if (n > size_ - at_)
      throw McapError(what_ + ": " + field + " of " + std::to_string(n) + " bytes runs past the record's end (" +
                      std::to_string(size_ - at_) + " left)");
  }
  std::uint64_t le(int n) {
    need(static_cast<std::uint64_t>(n), "a field");
    std::uint64_t v = 0;
    for (int i = n - 1; i >= 0; --i) v = (v << 8) | p_[at_ + static_cast<std::size_t>(i)];
    at_ += static_cast<std::size_t>(n);
    return v;
  }
  const std::uint8_t* p_;
  std::size_t size_;
  std::size_t at_ = 0;
  std::string what_;
};

}  // namespace alphanav::mcap

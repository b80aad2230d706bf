#pragma once
// Little-endian field access for the .lfm parser and writer. ByteReader is a non-owning,
// bounds-checked cursor: every read can fail, and the failure names the chunk, the absolute
// file offset and what was being read. ByteWriter appends to a growing buffer.

#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "lfmformat/status.h"

namespace lfm {

// a * b and a + b, or nothing on overflow of uint64_t.
bool checkedMul(uint64_t a, uint64_t b, uint64_t* out);
bool checkedAdd(uint64_t a, uint64_t b, uint64_t* out);

class ByteReader {
 public:
  // bytes: the region to read; base_offset: its offset in the file; context: chunk name for errors.
  ByteReader(std::span<const uint8_t> bytes, uint64_t base_offset, std::string_view context)
      : bytes_(bytes), base_offset_(base_offset), context_(context) {}

  uint64_t position() const { return position_; }
  uint64_t remaining() const { return bytes_.size() - position_; }
  uint64_t fileOffset() const { return base_offset_ + position_; }

  Status readU16(std::string_view field, uint16_t* out);
  Status readU32(std::string_view field, uint32_t* out);
  Status readU64(std::string_view field, uint64_t* out);
  // Rejects NaN and infinity: no .lfm field may hold them.
  Status readFiniteF32(std::string_view field, float* out);
  // A view of the next size bytes, checked against what is left before anything is allocated.
  Status readBytes(std::string_view field, uint64_t size, std::span<const uint8_t>* out);
  Status skip(std::string_view field, uint64_t size);
  Status seek(std::string_view field, uint64_t position);
  // A u32 that must be zero (reserved), unless the file is newer than this reader.
  Status readReservedU32(std::string_view field, bool allow_nonzero);

  // "GEOM at offset 4164: vertex_count: <what>".
  Status error(std::string_view field, const std::string& what) const;

 private:
  Status need(std::string_view field, uint64_t size) const;

  std::span<const uint8_t> bytes_;
  uint64_t base_offset_ = 0;
  uint64_t position_ = 0;
  std::string context_;
};

class ByteWriter {
 public:
  void u16(uint16_t v) { put(&v, 2); }
  void u32(uint32_t v) { put(&v, 4); }
  void u64(uint64_t v) { put(&v, 8); }
  void f32(float v) { put(&v, 4); }
  void bytes(std::span<const uint8_t> b) { buffer_.insert(buffer_.end(), b.begin(), b.end()); }
  void zeros(size_t n) { buffer_.resize(buffer_.size() + n, 0); }
  void padTo(size_t alignment) { zeros((alignment - buffer_.size() % alignment) % alignment); }
  size_t size() const { return buffer_.size(); }
  std::vector<uint8_t>& buffer() { return buffer_; }

 private:
  // The project targets little-endian hosts only (x86-64, AArch64); static_assert in the .cpp.
  void put(const void* p, size_t n) {
    const auto* b = static_cast<const uint8_t*>(p);
    buffer_.insert(buffer_.end(), b, b + n);
  }
  std::vector<uint8_t> buffer_;
};

// Little-endian loads and stores at a fixed offset of a buffer the caller has bounds-checked.
inline uint32_t loadU32(const uint8_t* p) {
  uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}
inline uint64_t loadU64(const uint8_t* p) {
  uint64_t v;
  std::memcpy(&v, p, 8);
  return v;
}
inline void storeU32(uint8_t* p, uint32_t v) { std::memcpy(p, &v, 4); }
inline void storeU64(uint8_t* p, uint64_t v) { std::memcpy(p, &v, 8); }

}  // namespace lfm

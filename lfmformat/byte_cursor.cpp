#include "lfmformat/byte_cursor.h"

#include <bit>
#include <cmath>

namespace lfm {

static_assert(std::endian::native == std::endian::little, "the .lfm code assumes a little-endian host");

bool checkedMul(uint64_t a, uint64_t b, uint64_t* out) { return !__builtin_mul_overflow(a, b, out); }
bool checkedAdd(uint64_t a, uint64_t b, uint64_t* out) { return !__builtin_add_overflow(a, b, out); }

Status ByteReader::error(std::string_view field, const std::string& what) const {
  return invalidData(context_ + " at offset " + std::to_string(fileOffset()) + ": " + std::string(field) + ": " + what);
}

Status ByteReader::need(std::string_view field, uint64_t size) const {
  if (size > remaining())
    return error(field, "needs " + std::to_string(size) + " bytes, only " + std::to_string(remaining()) + " left in " +
                            context_);
  return Status::ok();
}

Status ByteReader::readU16(std::string_view field, uint16_t* out) {
  LFM_RETURN_IF_ERROR(need(field, 2));
  std::memcpy(out, bytes_.data() + position_, 2);
  position_ += 2;
  return Status::ok();
}

Status ByteReader::readU32(std::string_view field, uint32_t* out) {
  LFM_RETURN_IF_ERROR(need(field, 4));
  *out = loadU32(bytes_.data() + position_);
  position_ += 4;
  return Status::ok();
}

Status ByteReader::readU64(std::string_view field, uint64_t* out) {
  LFM_RETURN_IF_ERROR(need(field, 8));
  *out = loadU64(bytes_.data() + position_);
  position_ += 8;
  return Status::ok();
}

Status ByteReader::readFiniteF32(std::string_view field, float* out) {
  LFM_RETURN_IF_ERROR(need(field, 4));
  float v;
  std::memcpy(&v, bytes_.data() + position_, 4);
  if (!std::isfinite(v)) return error(field, "is NaN or infinite, expected a finite float");
  *out = v;
  position_ += 4;
  return Status::ok();
}

Status ByteReader::readBytes(std::string_view field, uint64_t size, std::span<const uint8_t>* out) {
  LFM_RETURN_IF_ERROR(need(field, size));
  *out = bytes_.subspan(position_, size);
  position_ += size;
  return Status::ok();
}

Status ByteReader::skip(std::string_view field, uint64_t size) {
  LFM_RETURN_IF_ERROR(need(field, size));
  position_ += size;
  return Status::ok();
}

Status ByteReader::seek(std::string_view field, uint64_t position) {
  if (position > bytes_.size())
    return error(field, "position " + std::to_string(position) + " is past the end (" + std::to_string(bytes_.size()) +
                            " bytes)");
  position_ = position;
  return Status::ok();
}

Status ByteReader::readReservedU32(std::string_view field, bool allow_nonzero) {
  uint32_t v = 0;
  LFM_RETURN_IF_ERROR(readU32(field, &v));
  if (v != 0 && !allow_nonzero) {
    position_ -= 4;
    return error(field, "is " + std::to_string(v) + ", expected 0 (reserved)");
  }
  return Status::ok();
}

}  // namespace lfm

#include "offline/capture/file_cursor.h"

#include <bit>
#include <cerrno>
#include <cstring>

#include "offline/capture/input_file.h"

namespace lfm {

static_assert(std::endian::native == std::endian::little,
              "FileCursor reads little-endian files on a little-endian host");

Result<FileCursor> FileCursor::open(const std::string& path, const std::string& what) {
  LFM_RETURN_IF_ERROR(rejectFolder(path, what));
  FileCursor cursor;
  cursor.path_ = path;
  cursor.file_.reset(std::fopen(path.c_str(), "rb"));
  if (!cursor.file_) return ioError(path + ": cannot open: " + std::strerror(errno));
  if (fseeko(cursor.file_.get(), 0, SEEK_END) != 0) return ioError(path + ": cannot open: " + std::strerror(errno));
  const off_t size = ftello(cursor.file_.get());
  if (size < 0 || fseeko(cursor.file_.get(), 0, SEEK_SET) != 0)
    return ioError(path + ": cannot open: " + std::strerror(errno));
  cursor.size_ = uint64_t(size);
  return cursor;
}

Status FileCursor::error(uint64_t offset, const std::string& field, const std::string& what) const {
  return invalidData(path_ + " at offset " + std::to_string(offset) + ": " + field + ": " + what);
}

Status FileCursor::read(const std::string& field, void* out, uint64_t size) {
  if (size > remaining()) {
    return error(offset_, field,
                 "needs " + std::to_string(size) + " bytes, only " + std::to_string(remaining()) + " left in " + path_);
  }
  if (std::fread(out, 1, size_t(size), file_.get()) != size) return ioError(path_ + ": read failed");
  offset_ += size;
  return Status::ok();
}

Status FileCursor::readU32(const std::string& field, uint32_t* out) { return read(field, out, 4); }
Status FileCursor::readU64(const std::string& field, uint64_t* out) { return read(field, out, 8); }

Status FileCursor::readNulTerminated(const std::string& field, std::string* out) {
  const uint64_t start = offset_;
  out->clear();
  while (offset_ < size_) {
    const int c = std::fgetc(file_.get());
    if (c == EOF) return ioError(path_ + ": read failed");
    ++offset_;
    if (c == 0) return Status::ok();
    out->push_back(char(c));
  }
  return error(start, field, "no terminating NUL byte before the end of the file");
}

Status FileCursor::skip(const std::string& field, uint64_t size) {
  if (size > remaining()) {
    return error(offset_, field,
                 "needs " + std::to_string(size) + " bytes, only " + std::to_string(remaining()) + " left in " + path_);
  }
  if (fseeko(file_.get(), off_t(offset_ + size), SEEK_SET) != 0) return ioError(path_ + ": seek failed");
  offset_ += size;
  return Status::ok();
}

}  // namespace lfm

#pragma once
// A bounds-checked, little-endian cursor over a file on disk, read as it goes: for files whose
// bulk is skipped rather than held (a COLMAP images.bin of a large reconstruction is mostly 2D
// points, hundreds of MB the camera reader does not need). Every read can fail, and the failure
// names the file, the offset of the field and the field, as lfmformat's ByteReader does.

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include "lfmformat/status.h"

namespace lfm {

class FileCursor {
 public:
  // Opens path for reading. IoError: a folder ("<path> is a folder, not <what>"), or a file that
  // cannot be opened or sized ("<path>: cannot open: <reason>").
  static Result<FileCursor> open(const std::string& path, const std::string& what);

  uint64_t offset() const { return offset_; }
  uint64_t remaining() const { return size_ - offset_; }
  const std::string& path() const { return path_; }

  Status readU32(const std::string& field, uint32_t* out);
  Status readU64(const std::string& field, uint64_t* out);
  // Bytes up to a NUL (consumed, not stored); error when none comes before the end of the file.
  Status readNulTerminated(const std::string& field, std::string* out);
  Status skip(const std::string& field, uint64_t size);

  // "<path> at offset <offset>: <field>: <what>".
  Status error(uint64_t offset, const std::string& field, const std::string& what) const;

 private:
  struct Close {
    void operator()(std::FILE* file) const { std::fclose(file); }
  };
  Status read(const std::string& field, void* out, uint64_t size);

  std::unique_ptr<std::FILE, Close> file_;
  std::string path_;
  uint64_t size_ = 0, offset_ = 0;
};

}  // namespace lfm

#pragma once
// Small helpers the mesh readers share: whole-file reading and file-name handling.

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "lfmformat/status.h"

namespace lfm {

// The whole file as bytes; an IoError naming path and the system's reason when it cannot be read.
inline Result<std::string> readWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return ioError("cannot open " + path + ": " + std::strerror(errno));
  // A folder opens fine on Linux and reports a huge size; refuse it before allocating.
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return ioError("cannot read " + path + ": not a regular file");
  std::string bytes;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) return ioError("cannot read " + path + ": cannot tell its size");
  bytes.resize(size_t(size));
  in.seekg(0, std::ios::beg);
  if (!in.read(bytes.data(), std::streamsize(bytes.size())))
    return ioError("cannot read " + path + ": " + std::strerror(errno));
  return bytes;
}

// The folder part of path with its trailing slash ("" for a bare file name), for side files.
inline std::string folderOf(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

}  // namespace lfm

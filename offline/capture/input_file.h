#pragma once
// The one check every capture loader makes of an input path before opening it: on Linux a folder
// opens as a stream that reads nothing, so without it a folder reads as an empty or malformed file
// ("not valid JSON: unexpected end of input") or, where the loader asks for a regular file, as
// one that is missing.

#include <filesystem>
#include <string>

#include "lfmformat/status.h"

namespace lfm {

// IoError "<path> is a folder, not <what>" when path names a folder (links followed); else ok.
// `what` names the file expected, with its article ("a transforms file").
inline Status rejectFolder(const std::string& path, const std::string& what) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) return ioError(path + " is a folder, not " + what);
  return Status::ok();
}

}  // namespace lfm

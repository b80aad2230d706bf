#pragma once
// Process exit codes shared by every command-line tool, so scripts can tell failures apart.

#include "lfmformat/status.h"

namespace lfm {

enum ExitCode : int {
  kExitOk = 0,
  kExitInternal = 1,  // a bug or an unexpected library failure
  kExitUsage = 2,     // bad command-line arguments
  kExitBadInput = 3,  // an input file is invalid, corrupt or unsupported
  kExitIoError = 4,   // a file could not be read or written (an existing output is left untouched)
};

inline int exitCodeFor(const Status& status) {
  switch (status.code()) {
    case StatusCode::Ok: return kExitOk;
    case StatusCode::InvalidArgument: return kExitUsage;
    case StatusCode::InvalidData:
    case StatusCode::Unsupported: return kExitBadInput;
    case StatusCode::IoError: return kExitIoError;
    case StatusCode::Internal: return kExitInternal;
  }
  return kExitInternal;
}

}  // namespace lfm

#pragma once
// Process exit codes of every command-line tool (lfmconvert, lfminfo, lfmsample, lfmsynth,
// lfmview), so scripts can tell failures apart: 0 … 4 for arguments and files, 10 … 14 for the
// GPU, 20 for the viewer's display. The values are an interface (tests, scripts and
// `lfmview --help` rely on them): add codes, never renumber.

#include "lfmformat/status.h"

namespace lfm {

enum ExitCode : int {
  kExitOk = 0,
  kExitInternal = 1,  // a bug or an unexpected library failure
  kExitUsage = 2,     // bad command-line arguments
  kExitBadInput = 3,  // an input file is invalid, corrupt or unsupported
  kExitIoError = 4,   // a file could not be read or written (an existing output is left untouched)
  // Tools that render: a GPU failure apart from a bad input file.
  kExitNoDevice = 10,
  kExitMissingFeature = 11,
  kExitOutOfMemory = 12,
  kExitDeviceLost = 13,
  kExitTimeout = 14,
  // lfmview: no X display to open a window on (no Status carries it; the viewer returns it directly).
  kExitNoDisplay = 20,
};

inline int exitCodeFor(const Status& status) {
  switch (status.code()) {
    case StatusCode::Ok: return kExitOk;
    case StatusCode::InvalidArgument: return kExitUsage;
    case StatusCode::InvalidData:
    case StatusCode::Unsupported: return kExitBadInput;
    case StatusCode::IoError: return kExitIoError;
    case StatusCode::Internal: return kExitInternal;
    case StatusCode::NoDevice: return kExitNoDevice;
    case StatusCode::MissingFeature: return kExitMissingFeature;
    case StatusCode::OutOfMemory: return kExitOutOfMemory;
    case StatusCode::DeviceLost: return kExitDeviceLost;
    case StatusCode::Timeout: return kExitTimeout;
  }
  return kExitInternal;
}

}  // namespace lfm

#include "lfmformat/status.h"

namespace lfm {

const char* statusCodeName(StatusCode code) {
  switch (code) {
    case StatusCode::Ok: return "Ok";
    case StatusCode::InvalidArgument: return "InvalidArgument";
    case StatusCode::InvalidData: return "InvalidData";
    case StatusCode::Unsupported: return "Unsupported";
    case StatusCode::IoError: return "IoError";
    case StatusCode::Internal: return "Internal";
    case StatusCode::NoDevice: return "NoDevice";
    case StatusCode::MissingFeature: return "MissingFeature";
    case StatusCode::OutOfMemory: return "OutOfMemory";
    case StatusCode::DeviceLost: return "DeviceLost";
    case StatusCode::Timeout: return "Timeout";
  }
  return "Unknown";
}

std::string Status::toString() const {
  if (isOk()) return "Ok";
  return std::string(statusCodeName(code_)) + ": " + message_;
}

}  // namespace lfm

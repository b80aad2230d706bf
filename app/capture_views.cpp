#include "app/capture_views.h"

namespace lfm::app {

Result<std::vector<CaptureView>> loadCaptureViews(const std::string& transforms_path) {
  return Status(StatusCode::Internal, transforms_path + ": loadCaptureViews is being written");
}

}  // namespace lfm::app

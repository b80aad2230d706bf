#include "app/png_io.h"

namespace lfm::app {

Result<Rgba8Image> readImageRgba8(const std::string& path) {
  return Status(StatusCode::Internal, path + ": readImageRgba8 is being written");
}

Status writePng(const std::string& path, const Rgba8Image&) {
  return Status(StatusCode::Internal, path + ": writePng is being written");
}

}  // namespace lfm::app

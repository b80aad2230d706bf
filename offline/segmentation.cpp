#include "offline/segmentation.h"

namespace lfm {

Result<SegmentedMesh> segmentMesh(const Geometry&, const SegmentationOptions&) {
  return invalidArgument("segmentMesh: not implemented yet");
}

}  // namespace lfm

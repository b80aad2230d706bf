#pragma once
// The small test capture's test views (app_test_capture.h) as a COLMAP model inside the capture's
// project layout: <capture>/sparse/<name>/ with image NAMEs relative to <capture>, so that lfmview
// finds the images two levels up only when told (--images <capture>).

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "app/app_test_capture.h"
#include "offline/capture/cameras_nerf.h"
#include "offline/colmap_test_models.h"

namespace lfm::app_testing {

// Writes the model (binary or text) and returns its folder; k1 != 0 gives every camera that
// radial distortion (OPENCV). Fails the current test (and returns "") when the capture is missing.
inline std::string writeTestViewsAsColmap(const std::string& name, bool binary, double k1 = 0) {
  const TestCapture& capture = smallTestCapture();
  Result<std::vector<CaptureFrame>> frames = loadNerfTransforms(capture.transforms_test);
  EXPECT_TRUE(frames.isOk()) << frames.status().toString();
  if (!frames.isOk()) return "";
  std::vector<std::string> names;
  for (CaptureFrame& frame : frames.value()) {
    names.push_back(std::filesystem::relative(frame.image_path, capture.folder).string());
    frame.camera.intrinsics.k1 = k1;
  }
  const std::filesystem::path model = std::filesystem::path(capture.folder) / "sparse" / name;
  std::filesystem::remove_all(model);
  const testing_colmap::ColmapRecords records = testing_colmap::colmapRecordsOf(frames.value(), names);
  if (binary)
    testing_colmap::writeColmapBinary(model, records);
  else
    testing_colmap::writeColmapText(model, records);
  return model.string();
}

}  // namespace lfm::app_testing

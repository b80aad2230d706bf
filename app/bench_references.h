#pragma once
// The benchmark's reference views (--reference): cameras and images, checked against each other
// up front, masks applied, and what they contribute to the report.

#include <string>
#include <vector>

#include "app/bench_output.h"
#include "app/benchmark.h"
#include "app/capture_cameras.h"
#include "app/png_io.h"
#include "lfmformat/cli/output_paths.h"
#include "lfmformat/status.h"

namespace lfm::app {

// The reference views and their images, checked against each other up front so a bad capture
// fails before minutes of timing. A frame's mask_path, when it has one, is applied to its image's
// alpha as the converter applies it (offline/capture/image.h, applyMask): so alpha is the
// foreground of the benchmark's error whichever way the capture marks it.
struct References {
  std::vector<CaptureCamera> views;
  std::vector<Rgba8Image> images;
  std::vector<bool> marks_foreground;  // per view: an alpha channel or a mask
};

// The views and images of options.reference (a transforms.json or a COLMAP folder, with --images,
// --masks, --pose-keys); `outputs` are checked against the images as soon as their paths are
// known, before any is read. Distorted views are refused unless options.accept_distortion (then
// a note says so). Errors name the view and the file.
Result<References> loadReferences(const BenchmarkOptions& options, const std::vector<cli::NamedPath>& outputs,
                                  std::vector<std::string>* notes);

// The reference figures of the report (views, pixels, foreground), and a note when the error is
// not a foreground error.
void describeReferences(const References& references, BenchmarkReport* report);

}  // namespace lfm::app

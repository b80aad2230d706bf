#pragma once
// lfmconvert's whole job as one call: load the capture, convert it, write the .lfm and the report.

#include <string>

#include "offline/capture/cameras_nerf.h"

#include "lfmformat/atomic_file.h"
#include "lfmformat/status.h"
#include "offline/capture/cameras_nerf.h"
#include "offline/convert/convert.h"
#include "offline/convert/convert_report.h"

namespace lfm {

// Paths, as given on lfmconvert's command line. Cameras come either from a NeRF transforms.json
// (cameras, its images relative to it) or from a COLMAP model, text or binary (colmap folder + images folder):
// exactly one of cameras and colmap is non-empty.
struct ConvertInputs {
  std::string mesh;          // .glb/.gltf/.obj/.ply, in the cameras' world frame
  std::string cameras;       // transforms.json, or empty
  std::string colmap;        // COLMAP model folder (text or binary, colmap_folder.h), or empty
  std::string images;        // the folder COLMAP's image names are relative to (with colmap)
  std::string masks;         // foreground masks by image name (mask_folder.h), with colmap; or empty
  PoseKeys pose_keys = PoseKeys::Reject;  // transforms.json's applied_transform, scale, offset (cameras_nerf.h)
  // Longest side of the training images, pixels (CaptureLoadOptions::max_image_size); 0 = as
  // stored. The test views are references and keep their size.
  uint32_t max_image_size = 0;
  std::string test_cameras;  // held-out views' transforms.json (Table 6.2's rendered PSNR), or empty
  std::string out;           // the .lfm, replaced atomically
  std::string report;        // the JSON report (convertReportJson), or empty for none
  const WriteFaultInjection* write_fault = nullptr;  // test hook (atomic_file.h): the outputs' write fails
};

struct ConvertRun {
  ConvertReport report;  // stages "load images" … "write .lfm", in order
  ConvertTotals totals;
};

// Loads mesh, cameras and images (and the test views), converts them (convertCapture), writes the
// .lfm with its META (provenance, settings, the report without timings) and, when asked, the JSON
// report, timing every stage. Progress and warnings go through options.progress and
// options.warning. Errors carry the failing file's status (InvalidData for a camera file with no
// frames).
// - Output paths are checked before any work (lfmformat/cli/output_paths.h): an output that is an
//   input (the mesh, a camera file, an image) or the other output is refused, as is one that cannot
//   be written; temp files of killed earlier runs are removed, each with a warning.
// - The .lfm and the report commit together (OutputBatch): a failed run leaves both as they were.
// - With options.processes of several ranks, every rank loads and checks the same inputs and fits
//   its share; only rank 0 removes temps, compresses and writes (the others return once their
//   share is sent, with a report that ends there).
Result<ConvertRun> runConversion(const ConvertInputs& inputs, const ConvertOptions& options);

}  // namespace lfm

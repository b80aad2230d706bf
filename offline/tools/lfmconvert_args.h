#pragma once
// lfmconvert's command line: what it accepts (its --help) and the options it fills in.

#include <cstdint>
#include <string>
#include <vector>

#include "lfmformat/cli/args.h"
#include "offline/capture/cameras_nerf.h"
#include "offline/convert/convert.h"

namespace lfm::tools {

struct Arguments {
  ConvertOptions options;
  std::string mesh;          // --mesh, required
  std::string cameras;       // --cameras transforms.json; exactly one of it and colmap
  std::string colmap;        // --colmap DIR, with images
  std::string images;        // --images DIR
  std::string masks;         // --masks DIR, with colmap
  PoseKeys pose_keys = PoseKeys::Reject;  // --pose-keys
  uint32_t max_image_size = 0;            // --max-image-size; 0 = as stored
  std::string out;           // --out, required
  std::string report;        // --report; empty: none
  std::string test_cameras;  // --test-cameras; empty: none
  bool quiet = false;        // --quiet
};

// Parses lfmconvert's arguments (program name excluded) into *args. Help and --version come back as
// text to print; errors are InvalidArgument, one line naming the option, e.g. "--terms: '99' is not
// a whole number in 0 ... 64" or "give exactly one of --cameras or --colmap".
Result<cli::Parsed> parseArguments(const std::vector<std::string>& argv, Arguments* args);

}  // namespace lfm::tools

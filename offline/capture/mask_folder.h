#pragma once
// Foreground masks from a folder, for captures whose camera file names no mask (COLMAP models):
// lfmconvert --masks DIR. For the image NAME (its path relative to the images folder, as COLMAP's
// images.txt gives it) the mask is DIR/NAME.png (COLMAP's own convention, "photo.jpg.png") or
// else DIR/STEM.png with NAME's extension replaced ("photo.png"), in NAME's sub-folder either way.
// A mask's first channel above one half marks foreground (white), at most one half background
// (black), as COLMAP reads its masks.

#include <string>
#include <vector>

#include "lfmformat/status.h"
#include "offline/capture/camera.h"

namespace lfm {

// The mask files of image NAME in mask_folder, in the order they are tried.
std::vector<std::string> maskCandidates(const std::string& mask_folder, const std::string& image_name);

// Sets every frame's mask_path from mask_folder; image_folder is what the frames' image paths
// are relative to. Errors: a frame with no mask (IoError naming the image and every path tried),
// a mask whose size differs from its camera's (InvalidData), a frame that already has a mask.
Status assignMaskFolder(const std::string& mask_folder, const std::string& image_folder,
                        std::vector<CaptureFrame>* frames);

}  // namespace lfm

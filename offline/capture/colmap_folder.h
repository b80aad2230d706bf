#pragma once
// A COLMAP model folder (sparse/0) in either encoding, told apart by its file names: text when it
// holds cameras.txt and images.txt, binary when it holds cameras.bin and images.bin. With both,
// the binary one is read, as COLMAP itself does (its model_converter writes a text copy beside
// the binary model), and the caller is told so.

#include <string>
#include <vector>

#include "lfmformat/status.h"
#include "offline/capture/colmap_model.h"

namespace lfm {

enum class ColmapEncoding { Text, Binary };

struct ColmapFolder {
  ColmapEncoding encoding = ColmapEncoding::Text;
  std::string note;  // non-empty when the folder holds both encodings: which one is read, one line
};

// Which model `folder` holds. Errors (IoError): the folder does not exist or is not a folder;
// it holds neither pair ("DIR: no COLMAP model (cameras.txt+images.txt or cameras.bin+images.bin)"),
// or only one file of a pair (the message names the missing one).
Result<ColmapFolder> findColmapModel(const std::string& folder);

// The model's files a tool reads or may read (cameras, images and points3D of both encodings),
// so that outputs can be checked against them.
std::vector<std::string> colmapModelFiles(const std::string& folder);

// findColmapModel, then the model read in its encoding. note (may be null) receives the
// folder's note (empty when there is none).
Result<ColmapModel> readColmapModel(const std::string& folder, std::string* note);

// readColmapModel, then colmapFrames (frames sorted by NAME).
Result<std::vector<CaptureFrame>> loadColmapModel(const std::string& folder, const ColmapFrameOptions& options,
                                                  std::string* note = nullptr);

}  // namespace lfm

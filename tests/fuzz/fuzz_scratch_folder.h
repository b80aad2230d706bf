#pragma once
// For harnesses of readers that take paths: a folder of this process's own where each input is
// written to a file, and the checks the capture harnesses share.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "offline/capture/camera.h"

namespace lfm::fuzz {

// $TMPDIR (or /tmp)/lfm-fuzz-<pid>/<name>, made (empty) when first asked for; the process's folder
// is removed at exit, or after a crash by the next process that makes one. Harnesses write inputs
// under fixed names, so the folder holds one input at a time, whatever number a run tries.
std::filesystem::path scratchFolder(const std::string& name);

// Writes size bytes to path, in a folder that exists; aborts when it cannot, since every later
// input would then test nothing.
void writeScratchFile(const std::filesystem::path& path, const uint8_t* data, size_t size);

// A width × height grey PNG at path, for camera files to refer to.
void writeFixturePng(const std::filesystem::path& path, uint32_t width, uint32_t height);

// A COLMAP project for the COLMAP harnesses, made once per process under scratchFolder(name):
// images/view.png (4×3) and images/small.png (2×2) for the models to name, and an empty model/
// for each input's files.
const std::filesystem::path& colmapFixtureFolder(const std::string& name);

// Aborts unless a loaded frame keeps camera.h's convention: usable intrinsics, a proper rotation,
// a finite position, and an image (and mask, if any) of the intrinsics' size.
void requireValidFrame(const CaptureFrame& frame);

// Aborts unless an error message names the file it is about (the readers' contract).
void requireNamesFile(const std::string& message, const std::string& path);

}  // namespace lfm::fuzz

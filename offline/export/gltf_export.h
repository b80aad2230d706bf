#pragma once
// An .lfm's mesh with its diffuse layer as a glTF 2.0 binary (.glb) that any glTF viewer shows
// as captured: view-independent colour only, no terms (docs/lfminfo.md, "--export-gltf").

#include <cstdint>
#include <vector>

#include "lfmformat/model.h"
#include "lfmformat/status.h"

namespace lfm {

// Builds the .glb bytes of `file` (a model the reader returned, or any that passes
// validateModel):
// - one primitive per diffuse atlas that some triangle uses, in atlas order, whose material is
//   KHR_materials_unlit with that atlas as baseColorTexture (bakeDiffuseTexture: sRGB8 PNG,
//   stored in the binary chunk), sampled LINEAR without mipmaps and clamped to the edge, as the
//   decoder samples it; triangles keep their order within a primitive;
// - every triangle corner its own vertex (its UV is its tile's; diffuseCornerTexels / size),
//   positions and normals (FRAM's, when the file has them) as stored, in world space; the one
//   node's rotation turns the capture's up (META capture.up_axis, else +z, as lfmview's orbit)
//   to glTF's +y, so the object stands upright in a viewer;
// - triangles without a diffuse map ("no map": black in the decoder) in one last primitive
//   with a black unlit material.
// Errors: InvalidData when validateModel fails; Unsupported when the file has no diffuse layer
// (no DIFF, or every reference "no map"), as there is then nothing to show; Internal when
// encoding fails.
Result<std::vector<uint8_t>> exportDiffuseGlb(const LfmFile& file);

}  // namespace lfm

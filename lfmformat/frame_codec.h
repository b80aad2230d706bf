#pragma once
// The FRMC chunk (.lfm 1.1): per-vertex frames stored in 6 bytes. The normal is an octahedral
// code (two u16), the tangent a "diamond" code (one u16) for its direction in the plane of the
// normal's reference frame; the bitangent is normal × tangent. Decoding uses only +, −, ×, ÷ and
// sqrt (correctly rounded in IEEE-754), so every reader decodes the same bits.
//
// Storage is lossy (≤ 3e-5 rad for the normal, ≤ 1e-4 rad for the tangent), so whoever fits
// maps to frames must fit them to storedFrame(f): the frame the file will hand back.

#include <cstdint>
#include <vector>

#include "lfmformat/byte_cursor.h"
#include "lfmformat/chunk_codecs.h"
#include "lfmformat/model.h"

namespace lfm {

struct FrameCode {
  uint16_t normal_u = 0, normal_v = 0;  // octahedral, each 0 … 65534 (65535 is invalid)
  uint16_t tangent = 0;                 // diamond angle, 0 … 65535
  bool operator==(const FrameCode&) const = default;
};

// The reference frame of a unit normal z (Duff et al. 2017, "Building an orthonormal basis,
// revisited"); tangent codes are relative to it, and code 0 is its tangent.
VertexFrame referenceFrame(const Vec3& z);

FrameCode encodeFrameCode(const VertexFrame& frame);
VertexFrame decodeFrameCode(const FrameCode& code);
// A code is canonical when encoding what it decodes to gives it back; the writer only writes
// canonical codes and the reader rejects others, so re-writing a file reproduces it.
bool isCanonicalFrameCode(const FrameCode& code);

// The canonical code the writer stores for frame, and the frame it decodes to: bit-identical to
// what any reader of the file gets. storedFrame(storedFrame(f)) == storedFrame(f).
FrameCode storedFrameCode(const VertexFrame& frame);
VertexFrame storedFrame(const VertexFrame& frame);

// FRMC body: the 32-byte compact header, then one zstd frame of three u16 planes.
void encodeFramesCompact(const std::vector<VertexFrame>& frames, ByteWriter& out);
Status decodeFramesCompact(ByteReader& in, const ChunkDecodeContext& ctx, std::vector<VertexFrame>* out);

}  // namespace lfm

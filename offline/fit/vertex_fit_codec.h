#pragma once
// VertexFits as bytes, for a distributed conversion's gather (offline/distribute/): the fits of
// one share travel from the rank that fitted them to rank 0. Both ends are the same build of
// lfmconvert on little-endian hosts, so values are stored as they are in memory; the reader
// still checks every count against what remains, so a short or garbled message is an error.

#include <cstdint>
#include <vector>

#include "lfmformat/status.h"
#include "offline/fit/vertex_fit.h"

namespace lfm {

// The fits of vertices share, share + shares, … (VertexFitOptions' share), each with its index.
std::vector<uint8_t> encodeVertexFits(const std::vector<VertexFit>& fits, uint32_t share, uint32_t shares);

// Moves the fits bytes carries into (*fits)[index]; InvalidData on any malformed count, an index
// outside fits or bytes left over.
Status decodeVertexFits(const std::vector<uint8_t>& bytes, std::vector<VertexFit>* fits);

}  // namespace lfm

#include "lfmformat/frame_codec.h"

#include <cmath>

#include "lfmformat/layout.h"
#include "lfmformat/zstd_frame.h"

namespace lfm {
namespace {

constexpr float kOctScale = 32767.0f;  // codes 0 … 65534, 32767 is exactly 0
constexpr uint32_t kDiamondQuadrant = 16384;
constexpr uint32_t kStoredFrameIterations = 8;

float signNotZero(float v) { return v < 0.0f ? -1.0f : 1.0f; }
float dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 normalized(float x, float y, float z) {
  const float length = std::sqrt(x * x + y * y + z * z);
  return {x / length, y / length, z / length};
}

uint16_t toOctCode(float p) {
  const float q = std::nearbyint(p * kOctScale + kOctScale);
  return uint16_t(q < 0.0f ? 0.0f : q > 2.0f * kOctScale ? 2.0f * kOctScale : q);
}

}  // namespace

VertexFrame referenceFrame(const Vec3& z) {
  const float sign = std::copysign(1.0f, z.z);
  const float a = -1.0f / (sign + z.z);
  const float b = z.x * z.y * a;
  VertexFrame frame;
  frame.tangent = {1.0f + sign * z.x * z.x * a, sign * b, -sign * z.x};
  frame.bitangent = {b, sign + z.y * z.y * a, -z.y};
  frame.normal = z;
  return frame;
}

FrameCode encodeFrameCode(const VertexFrame& f) {
  FrameCode code;
  const Vec3& n = f.normal;
  const float l1 = std::fabs(n.x) + std::fabs(n.y) + std::fabs(n.z);
  float px = n.x / l1, py = n.y / l1;
  if (n.z < 0.0f) {
    const float fx = (1.0f - std::fabs(py)) * signNotZero(px), fy = (1.0f - std::fabs(px)) * signNotZero(py);
    px = fx, py = fy;
  }
  code.normal_u = toOctCode(px);
  code.normal_v = toOctCode(py);

  // The tangent's direction in the plane of the decoded normal's reference frame.
  const VertexFrame ref = referenceFrame(decodeFrameCode(code).normal);
  float a = dot(f.tangent, ref.tangent), b = dot(f.tangent, ref.bitangent);
  const float t1 = std::fabs(a) + std::fabs(b);
  a /= t1, b /= t1;
  uint32_t quadrant = 0;
  float along = 0;
  if (a > 0.0f && b >= 0.0f) {
    quadrant = 0, along = b;
  } else if (a <= 0.0f && b > 0.0f) {
    quadrant = 1, along = -a;
  } else if (a < 0.0f && b <= 0.0f) {
    quadrant = 2, along = -b;
  } else {
    quadrant = 3, along = a;
  }
  const uint32_t step = uint32_t(std::nearbyint(along * float(kDiamondQuadrant)));
  code.tangent = uint16_t((quadrant * kDiamondQuadrant + (step > kDiamondQuadrant ? kDiamondQuadrant : step)) & 0xFFFF);
  return code;
}

VertexFrame decodeFrameCode(const FrameCode& code) {
  float px = (float(code.normal_u) - kOctScale) / kOctScale, py = (float(code.normal_v) - kOctScale) / kOctScale;
  const float pz = 1.0f - std::fabs(px) - std::fabs(py);
  if (pz < 0.0f) {
    const float fx = (1.0f - std::fabs(py)) * signNotZero(px), fy = (1.0f - std::fabs(px)) * signNotZero(py);
    px = fx, py = fy;
  }
  const Vec3 n = normalized(px, py, pz);
  const VertexFrame ref = referenceFrame(n);
  const uint32_t quadrant = code.tangent / kDiamondQuadrant;
  const float f = float(code.tangent % kDiamondQuadrant) / float(kDiamondQuadrant);
  float a = 1.0f - f, b = f;  // quadrant 0, then rotated by 90° per quadrant
  for (uint32_t q = 0; q < quadrant; ++q) {
    const float ra = -b, rb = a;
    a = ra, b = rb;
  }
  const float length = std::sqrt(a * a + b * b);
  a /= length, b /= length;
  VertexFrame out;
  out.normal = n;
  out.tangent = {a * ref.tangent.x + b * ref.bitangent.x, a * ref.tangent.y + b * ref.bitangent.y,
                 a * ref.tangent.z + b * ref.bitangent.z};
  out.bitangent = {a * ref.bitangent.x - b * ref.tangent.x, a * ref.bitangent.y - b * ref.tangent.y,
                   a * ref.bitangent.z - b * ref.tangent.z};
  return out;
}

bool isCanonicalFrameCode(const FrameCode& code) {
  if (code.normal_u > 65534 || code.normal_v > 65534) return false;
  return encodeFrameCode(decodeFrameCode(code)) == code;
}

FrameCode storedFrameCode(const VertexFrame& frame) {
  FrameCode code = encodeFrameCode(frame);
  // Rounding can land a code on one that re-encodes to a neighbour (on the octahedron's folds);
  // following the map reaches a canonical code within a step or two.
  for (uint32_t i = 0; i < kStoredFrameIterations && !isCanonicalFrameCode(code); ++i)
    code = encodeFrameCode(decodeFrameCode(code));
  return code;
}

VertexFrame storedFrame(const VertexFrame& frame) { return decodeFrameCode(storedFrameCode(frame)); }

// Each of the three u16 code streams is stored as differences from the previous vertex's code
// (mod 2^16, the first from 0), zigzag-mapped so small steps either way are small numbers, then
// split into a plane of low bytes and one of high bytes: neighbouring vertices have similar
// normals, and zstd codes bytes (measured 10–35 % smaller than plain u16 planes).
namespace {
uint16_t zigzag(uint16_t delta) { return uint16_t(uint16_t(delta << 1) ^ uint16_t(-(delta >> 15))); }
uint16_t unzigzag(uint16_t z) { return uint16_t((z >> 1) ^ uint16_t(-(z & 1))); }
}  // namespace

void encodeFramesCompact(const std::vector<VertexFrame>& frames, ByteWriter& out) {
  const size_t count = frames.size();
  std::vector<uint8_t> planes(count * layout::kFrameCodeBytes);
  uint16_t previous[3] = {0, 0, 0};
  for (size_t v = 0; v < count; ++v) {
    const FrameCode c = storedFrameCode(frames[v]);
    const uint16_t values[3] = {c.normal_u, c.normal_v, c.tangent};
    for (size_t p = 0; p < 3; ++p) {
      const uint16_t z = zigzag(uint16_t(values[p] - previous[p]));
      previous[p] = values[p];
      planes[(2 * p) * count + v] = uint8_t(z & 0xFF);
      planes[(2 * p + 1) * count + v] = uint8_t(z >> 8);
    }
  }
  const std::vector<uint8_t> packed = zstdCompress(planes);
  out.u32(uint32_t(count));
  out.u32(0);
  out.u32(layout::kFrameEncodingOctahedral16);
  out.u32(0);
  out.u64(planes.size());
  out.u64(packed.size());
  out.bytes(packed);
}

Status decodeFramesCompact(ByteReader& in, const ChunkDecodeContext& ctx, std::vector<VertexFrame>* out) {
  uint32_t count = 0, encoding = 0;
  uint64_t packed_size = 0, compressed_size = 0;
  LFM_RETURN_IF_ERROR(in.readU32("vertex_count", &count));
  if (count < 1 || count > layout::kMaxVertices)
    return in.error("vertex_count", std::to_string(count) + ", expected 1 … " + std::to_string(layout::kMaxVertices));
  if (ctx.expected_vertices && count != ctx.expected_vertices)
    return in.error("vertex_count",
                    std::to_string(count) + ", expected GEOM's " + std::to_string(ctx.expected_vertices));
  LFM_RETURN_IF_ERROR(in.readReservedU32("reserved", ctx.newer_minor));
  LFM_RETURN_IF_ERROR(in.readU32("encoding", &encoding));
  if (encoding != layout::kFrameEncodingOctahedral16)
    return in.error("encoding", std::to_string(encoding) + ", expected 1 (octahedral normal, diamond tangent)");
  LFM_RETURN_IF_ERROR(in.readReservedU32("parameters", ctx.newer_minor));
  LFM_RETURN_IF_ERROR(in.readU64("packed_size", &packed_size));
  if (packed_size != uint64_t(count) * layout::kFrameCodeBytes)
    return in.error("packed_size", std::to_string(packed_size) + ", expected 6 × vertex_count = " +
                                       std::to_string(uint64_t(count) * layout::kFrameCodeBytes));
  LFM_RETURN_IF_ERROR(in.readU64("compressed_size", &compressed_size));
  if (compressed_size != in.remaining() && !(ctx.newer_minor && compressed_size < in.remaining()))
    return in.error("compressed_size", std::to_string(compressed_size) + ", expected the " +
                                           std::to_string(in.remaining()) + " bytes left in the chunk");
  std::vector<uint8_t> planes;
  const uint64_t data_offset = in.fileOffset();
  LFM_RETURN_IF_ERROR(zstdDecompressExact(in, "frames", compressed_size, packed_size, &planes));
  out->resize(count);
  uint16_t values[3] = {0, 0, 0};
  for (size_t v = 0; v < count; ++v) {
    for (size_t p = 0; p < 3; ++p)
      values[p] =
          uint16_t(values[p] + unzigzag(uint16_t(planes[(2 * p) * count + v] | planes[(2 * p + 1) * count + v] << 8)));
    const FrameCode code{values[0], values[1], values[2]};
    if (!isCanonicalFrameCode(code))
      return invalidData("FRMC at offset " + std::to_string(data_offset) + " (zstd frame): vertex " +
                         std::to_string(v) + ": frame code (" + std::to_string(code.normal_u) + ", " +
                         std::to_string(code.normal_v) + ", " + std::to_string(code.tangent) +
                         ") is not canonical (normal codes are 0 … 65534, and a code must re-encode to itself)");
    (*out)[v] = decodeFrameCode(code);
  }
  return Status::ok();
}

}  // namespace lfm

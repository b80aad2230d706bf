#include "lfmformat/geometry_codec.h"

#include <draco/attributes/attribute_quantization_transform.h>
#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/core/quantization_utils.h>
#include <draco/mesh/mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include "lfmformat/layout.h"

namespace lfm {
namespace {

std::unique_ptr<draco::Mesh> toDracoMesh(const Geometry& g) {
  auto mesh = std::make_unique<draco::Mesh>();
  const uint32_t vertex_count = g.vertexCount();
  mesh->set_num_points(vertex_count);
  draco::GeometryAttribute position;
  position.Init(draco::GeometryAttribute::POSITION, nullptr, 3, draco::DT_FLOAT32, false, sizeof(float) * 3, 0);
  // Identity mapping: one value per point, so Draco has nothing to deduplicate or reorder.
  const int id = mesh->AddAttribute(position, true, vertex_count);
  draco::PointAttribute* attribute = mesh->attribute(id);
  for (uint32_t v = 0; v < vertex_count; ++v)
    attribute->SetAttributeValue(draco::AttributeValueIndex(v), &g.positions[size_t(v) * 3]);
  mesh->SetNumFaces(g.triangleCount());
  for (uint32_t t = 0; t < g.triangleCount(); ++t) {
    draco::Mesh::Face face;
    for (int c = 0; c < 3; ++c) face[c] = draco::PointIndex(g.indices[size_t(t) * 3 + c]);
    mesh->SetFace(draco::FaceIndex(t), face);
  }
  return mesh;
}

// Reads one decoded position. Positions are decoded with the quantisation transform skipped,
// so that the stream's real bit depth can be checked against the chunk header; quantised
// values are then mapped back to floats the way Draco's own decoder does.
struct PositionDecoder {
  const draco::PointAttribute* attribute = nullptr;
  draco::AttributeQuantizationTransform quantization;
  draco::Dequantizer dequantizer;
  bool quantized = false;

  bool read(draco::AttributeValueIndex value, float out[3]) const {
    if (!quantized) {
      std::array<float, 3> p;
      if (!attribute->GetValue<float, 3>(value, &p)) return false;
      std::copy(p.begin(), p.end(), out);
      return true;
    }
    std::array<int32_t, 3> q;
    if (!attribute->GetValue<int32_t, 3>(value, &q)) return false;
    for (int c = 0; c < 3; ++c) out[c] = dequantizer.DequantizeFloat(q[c]) + quantization.min_value(c);
    return true;
  }
};

Status preparePositions(const draco::Mesh& mesh, ByteReader& in, uint32_t header_bits, PositionDecoder* pd) {
  pd->attribute = mesh.GetNamedAttribute(draco::GeometryAttribute::POSITION);
  const draco::PointAttribute* a = pd->attribute;
  if (!a || a->num_components() != 3) return in.error("draco", "expected a POSITION attribute of 3 components");
  uint32_t stream_bits = 0;
  if (a->data_type() == draco::DT_FLOAT32) {
    pd->quantized = false;
  } else if ((a->data_type() == draco::DT_INT32 || a->data_type() == draco::DT_UINT32) &&
             pd->quantization.InitFromAttribute(*a) && pd->quantization.min_values().size() == 3 &&
             pd->quantization.quantization_bits() >= 1 && pd->quantization.quantization_bits() <= 30 &&
             pd->dequantizer.Init(pd->quantization.range(), (1 << pd->quantization.quantization_bits()) - 1)) {
    pd->quantized = true;
    stream_bits = uint32_t(pd->quantization.quantization_bits());
  } else {
    return in.error("draco", "POSITION is neither float32 nor quantised float32");
  }
  if (stream_bits != header_bits)
    return in.error("position_quantization_bits", std::to_string(header_bits) + ", but the Draco stream has " +
                                                      std::to_string(stream_bits) + " (0 = lossless)");
  return Status::ok();
}

// Copies Draco's decoded mesh into g after checking it against the chunk header's counts.
Status fromDracoMesh(const draco::Mesh& mesh, ByteReader& in, uint32_t vertex_count, uint32_t triangle_count,
                     uint32_t bits, Geometry* g) {
  if (mesh.num_points() != vertex_count)
    return in.error("draco", "decoded " + std::to_string(mesh.num_points()) + " vertices, header says " +
                                 std::to_string(vertex_count));
  if (mesh.num_faces() != triangle_count)
    return in.error("draco", "decoded " + std::to_string(mesh.num_faces()) + " triangles, header says " +
                                 std::to_string(triangle_count));
  PositionDecoder positions;
  LFM_RETURN_IF_ERROR(preparePositions(mesh, in, bits, &positions));
  const draco::PointAttribute* position = positions.attribute;
  if (!position->is_mapping_identity() && position->indices_map_size() < vertex_count)
    return in.error("draco", "POSITION map covers fewer points than the mesh has");
  g->position_quantization_bits = bits;
  g->positions.resize(size_t(vertex_count) * 3);
  for (uint32_t v = 0; v < vertex_count; ++v) {
    float* p = &g->positions[size_t(v) * 3];
    draco::AttributeValueIndex value = position->mapped_index(draco::PointIndex(v));
    if (value.value() >= position->size() || !positions.read(value, p))
      return in.error("draco", "vertex " + std::to_string(v) + " maps outside the POSITION values");
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(p[c])) return in.error("draco", "vertex " + std::to_string(v) + " is not finite");
  }
  g->indices.resize(size_t(triangle_count) * 3);
  for (uint32_t t = 0; t < triangle_count; ++t) {
    const draco::Mesh::Face& face = mesh.face(draco::FaceIndex(t));
    for (int c = 0; c < 3; ++c) {
      uint32_t index = face[c].value();
      if (index >= vertex_count)
        return in.error("draco", "triangle " + std::to_string(t) + " corner " + std::to_string(c) + " index " +
                                     std::to_string(index) + " is not below vertex_count " +
                                     std::to_string(vertex_count));
      g->indices[size_t(t) * 3 + c] = index;
    }
  }
  return Status::ok();
}

// How this library reads what it writes itself.
ChunkDecodeContext currentContext() {
  ChunkDecodeContext ctx;
  ctx.compact_tables = ctx.geometry_flags = true;
  return ctx;
}

// GEOM's u32 at offset 24: reserved (0) before 1.2, then flags of which bit 0 is known.
Status readGeometryFlags(ByteReader& in, const ChunkDecodeContext& ctx, bool* closed_oriented) {
  uint32_t flags = 0;
  LFM_RETURN_IF_ERROR(in.readU32("flags", &flags));
  if (!ctx.geometry_flags) {
    if (flags != 0 && !ctx.newer_minor)
      return in.error("flags", "is " + std::to_string(flags) + ", expected 0 (reserved before version 1.2)");
    *closed_oriented = false;
    return Status::ok();
  }
  if ((flags & ~layout::kGeometryKnownFlags) != 0 && !ctx.newer_minor)
    return in.error("flags", "is " + std::to_string(flags) +
                                 ", expected only bit 0 (closed_oriented); the other bits are reserved (0)");
  *closed_oriented = (flags & layout::kGeometryFlagClosedOriented) != 0;
  return Status::ok();
}

}  // namespace

Status encodeGeometry(const Geometry& g, ByteWriter& out, bool with_flags) {
  std::unique_ptr<draco::Mesh> mesh = toDracoMesh(g);
  draco::Encoder encoder;
  encoder.SetEncodingMethod(draco::MESH_SEQUENTIAL_ENCODING);
  if (g.position_quantization_bits > 0)
    encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, int(g.position_quantization_bits));
  draco::EncoderBuffer buffer;
  draco::Status status = encoder.EncodeMeshToBuffer(*mesh, &buffer);
  if (!status.ok()) return {StatusCode::Internal, std::string("GEOM: Draco encoding failed: ") + status.error_msg()};
  ByteWriter body;
  body.u32(g.vertexCount());
  body.u32(g.triangleCount());
  body.u32(layout::kGeometryEncodingDracoSequential);
  body.u32(g.position_quantization_bits);
  body.u64(buffer.size());
  body.u32(with_flags && g.closed_oriented ? layout::kGeometryFlagClosedOriented : 0);
  body.zeros(4);
  body.bytes({reinterpret_cast<const uint8_t*>(buffer.data()), buffer.size()});

  // Draco's quantiser breaks down on extreme coordinates (ranges near the float minimum), so the
  // writer decodes what it wrote rather than trust it: a file never holds other positions than
  // the ones it was given, within the stated precision.
  Geometry decoded;
  ByteReader check(body.buffer(), 0, "GEOM");
  LFM_RETURN_IF_ERROR(decodeGeometry(check, currentContext(), &decoded));
  const float allowed = positionTolerance(g);
  for (size_t i = 0; i < g.positions.size(); ++i)
    if (!(std::fabs(decoded.positions[i] - g.positions[i]) <= allowed))
      return {StatusCode::Unsupported, "GEOM: Draco cannot store vertex " + std::to_string(i / 3) + " at " +
                                           std::to_string(g.position_quantization_bits) +
                                           "-bit precision; write positions lossless (0 bits) instead"};
  if (decoded.indices != g.indices) return {StatusCode::Internal, "GEOM: Draco changed the triangle order"};
  out.bytes(body.buffer());
  return Status::ok();
}

Status decodeGeometry(ByteReader& in, const ChunkDecodeContext& ctx, Geometry* out) {
  uint32_t vertex_count = 0, triangle_count = 0, encoding = 0, bits = 0;
  uint64_t draco_size = 0;
  LFM_RETURN_IF_ERROR(in.readU32("vertex_count", &vertex_count));
  if (vertex_count < 1 || vertex_count > layout::kMaxVertices)
    return in.error("vertex_count",
                    std::to_string(vertex_count) + ", expected 1 … " + std::to_string(layout::kMaxVertices));
  LFM_RETURN_IF_ERROR(in.readU32("triangle_count", &triangle_count));
  if (triangle_count < 1 || triangle_count > layout::kMaxTriangles)
    return in.error("triangle_count",
                    std::to_string(triangle_count) + ", expected 1 … " + std::to_string(layout::kMaxTriangles));
  LFM_RETURN_IF_ERROR(in.readU32("encoding", &encoding));
  if (encoding != layout::kGeometryEncodingDracoSequential)
    return in.error("encoding", std::to_string(encoding) + ", expected 1 (Draco, sequential)");
  LFM_RETURN_IF_ERROR(in.readU32("position_quantization_bits", &bits));
  if (bits > layout::kMaxQuantizationBits)
    return in.error("position_quantization_bits",
                    std::to_string(bits) + ", expected 0 … " + std::to_string(layout::kMaxQuantizationBits));
  LFM_RETURN_IF_ERROR(in.readU64("draco_size", &draco_size));
  bool closed_oriented = false;
  LFM_RETURN_IF_ERROR(readGeometryFlags(in, ctx, &closed_oriented));
  LFM_RETURN_IF_ERROR(in.readReservedU32("reserved", ctx.newer_minor));
  if (draco_size != in.remaining() && !(ctx.newer_minor && draco_size < in.remaining()))
    return in.error("draco_size", std::to_string(draco_size) + ", expected the " + std::to_string(in.remaining()) +
                                      " bytes left in the chunk");
  std::span<const uint8_t> stream;
  uint64_t stream_offset = in.fileOffset();
  LFM_RETURN_IF_ERROR(in.readBytes("draco", draco_size, &stream));

  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(stream.data()), stream.size());
  draco::Decoder decoder;
  decoder.SetSkipAttributeTransform(draco::GeometryAttribute::POSITION);
  auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
  if (!decoded.ok())
    return invalidData("GEOM at offset " + std::to_string(stream_offset) +
                       ": draco: " + decoded.status().error_msg_string());
  std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();
  if (!mesh) return invalidData("GEOM at offset " + std::to_string(stream_offset) + ": draco: no mesh");
  LFM_RETURN_IF_ERROR(fromDracoMesh(*mesh, in, vertex_count, triangle_count, bits, out));
  out->closed_oriented = closed_oriented;
  return Status::ok();
}

Result<Geometry> storedGeometry(const Geometry& geometry) {
  if (geometry.position_quantization_bits == 0) return geometry;
  Geometry current = geometry;
  // Draco derives its grid from the positions' minimum and range; on the grid's own points the
  // range can come out an ulp different, so a pass or two may move them once more.
  for (int pass = 0; pass < 8; ++pass) {
    ByteWriter body;
    LFM_RETURN_IF_ERROR(encodeGeometry(current, body));
    Geometry decoded;
    ByteReader in(body.buffer(), 0, "GEOM");
    LFM_RETURN_IF_ERROR(decodeGeometry(in, currentContext(), &decoded));
    if (decoded == current) return current;
    current = std::move(decoded);
  }
  return Status{StatusCode::Unsupported, "GEOM: Draco's " + std::to_string(geometry.position_quantization_bits) +
                                             "-bit grid has no fixed point for these positions"};
}

}  // namespace lfm

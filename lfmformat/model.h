#pragma once
// The in-memory form of an .lfm file (docs/lfm-format.md). Plain data: the reader fills it, the
// writer serialises it, and nothing here knows about Vulkan or image files.
//
// Emptiness means absence: an empty vector or string is a chunk the file does not have.

#include <cstdint>
#include <string>
#include <vector>

namespace lfm {

struct Vec3 {
  float x = 0, y = 0, z = 0;
  bool operator==(const Vec3&) const = default;
};

struct Geometry {
  std::vector<float> positions;             // #V × 3, world space
  std::vector<uint32_t> indices;            // #T × 3, counter-clockwise from the front, each < #V
  uint32_t position_quantization_bits = 0;  // 0 = lossless; else Draco quantisation (lossy)
  // GEOM flags bit 0 (1.2): every edge is shared by exactly two triangles of opposite direction
  // and every piece winds outward (mesh_closure.h), so from outside no back face is ever visible
  // and a renderer may cull them. The validator checks it holds; false is always safe.
  bool closed_oriented = false;

  uint32_t vertexCount() const { return static_cast<uint32_t>(positions.size() / 3); }
  uint32_t triangleCount() const { return static_cast<uint32_t>(indices.size() / 3); }
  bool operator==(const Geometry&) const = default;
};

// Right-handed orthonormal frame of a vertex; view maps are parameterised in it.
struct VertexFrame {
  Vec3 tangent, bitangent, normal;  // x, y, z
  bool operator==(const VertexFrame&) const = default;
};

struct Segment {
  uint32_t first_triangle = 0;
  uint32_t triangle_count = 0;
  uint32_t term_count = 0;  // highest term any triangle of the segment draws
  Vec3 bounds_min, bounds_max;
  bool operator==(const Segment&) const = default;
};

enum class TermMethod : uint32_t { Pca = 0, Nmf = 1 };
enum class ViewParameterisation : uint32_t { VertexFrame = 0, ReflectedAboutNormal = 1 };
enum class ViewProjection : uint32_t { OrthographicXY = 0, HemiOctahedral = 1, Concentric = 2 };

// decoded = stored × scale + bias, per RGB channel.
struct ScaleBias {
  float scale[3] = {1, 1, 1};
  float bias[3] = {0, 0, 0};
  bool operator==(const ScaleBias&) const = default;
};

struct TermRecord {
  TermMethod method = TermMethod::Pca;
  ViewParameterisation view_parameterisation = ViewParameterisation::VertexFrame;
  ViewProjection view_projection = ViewProjection::OrthographicXY;
  uint32_t view_resolution = 32;    // view maps are N × N
  uint32_t surface_resolution = 8;  // texels along a triangle edge
  ScaleBias surface;
  ScaleBias view;
  bool operator==(const TermRecord&) const = default;
};

enum class AtlasUsage : uint32_t { Diffuse = 0, Surface = 1, View = 2 };
enum class TexelFormat : uint32_t { Bc1Rgb = 1, Rgba8 = 2, Rgba16f = 3 };

struct Atlas {
  AtlasUsage usage = AtlasUsage::Surface;
  TexelFormat format = TexelFormat::Rgba8;
  uint32_t width = 0, height = 0;
  uint32_t tile_width = 0, tile_height = 0;
  uint32_t tile_count = 0;
  uint32_t gutter = 0;                     // padding texels on each side of a tile
  std::vector<uint8_t> texels;             // exactly texelBytes(format, width, height)
  std::vector<ScaleBias> tile_scale_bias;  // empty (use the term's) or tile_count entries

  uint32_t tileColumns() const { return tile_width ? width / tile_width : 0; }
  bool operator==(const Atlas&) const = default;
};

struct TileRef {
  static constexpr uint32_t kNone = 0xFFFFFFFFu;
  uint32_t atlas = kNone;
  uint32_t tile = kNone;

  bool isNone() const { return atlas == kNone; }
  bool operator==(const TileRef&) const = default;
};

struct LfmFile {
  std::string metadata_json;          // META: UTF-8 JSON object text
  Geometry geometry;                  // GEOM
  std::vector<VertexFrame> frames;    // FRAM: #V
  std::vector<Segment> segments;      // SEGM
  std::vector<TermRecord> terms;      // TERM: K
  std::vector<Atlas> atlases;         // ATLS, in atlas-id order
  std::vector<TileRef> diffuse;       // DIFF: #T
  std::vector<TileRef> surface_refs;  // SREF: K × #T × 3, [term][triangle][corner]
  std::vector<TileRef> view_refs;     // VREF: K × #V, [term][vertex]

  const TileRef& surfaceRef(uint32_t term, uint32_t triangle, uint32_t corner) const {
    return surface_refs[(static_cast<size_t>(term) * geometry.triangleCount() + triangle) * 3 + corner];
  }
  const TileRef& viewRef(uint32_t term, uint32_t vertex) const {
    return view_refs[static_cast<size_t>(term) * geometry.vertexCount() + vertex];
  }
  bool operator==(const LfmFile&) const = default;
};

// Largest side of the positions' axis-aligned bounding box (0 for an empty mesh).
float positionExtent(const Geometry& geometry);

// How far a decoded vertex may lie from the one written: 0 when lossless, else 1.5 Draco
// quantisation steps (Draco is measured to be off by up to one step; geometry_codec_test).
float positionTolerance(const Geometry& geometry);

// Bytes of texel data for an atlas of this format and size (BC1: 8 per 4×4 block).
uint64_t texelBytes(TexelFormat format, uint32_t width, uint32_t height);

}  // namespace lfm

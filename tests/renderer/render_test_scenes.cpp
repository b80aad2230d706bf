#include "renderer/render_test_scenes.h"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <set>

#include "offline/compress/bc1_encode.h"
#include "offline/compress/map_atlas.h"
#include "offline/fit/light_field.h"
#include "offline/synth/camera_layouts.h"

namespace lfm::render_testing {

namespace {

Vec3 normalize(Vec3 a) {
  const float l = std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
  return {a.x / l, a.y / l, a.z / l};
}

// docs/light-field-maps.md's frame construction (Duff et al. 2017).
VertexFrame duffFrame(Vec3 z) {
  const float s = std::copysign(1.0f, z.z), a = -1.0f / (s + z.z), b = z.x * z.y * a;
  return {{1 + s * z.x * z.x * a, s * b, -s * z.x}, {b, s + z.y * z.y * a, -z.y}, z};
}

float height(float x, float y) { return 0.15f * std::sin(2.0f * x) * std::cos(1.5f * y); }

Vec3 heightNormal(float x, float y) {
  const float dx = 0.3f * std::cos(2.0f * x) * std::cos(1.5f * y);
  const float dy = -0.225f * std::sin(2.0f * x) * std::sin(1.5f * y);
  return normalize({-dx, -dy, 1.0f});
}

float roundHalf(float v) { return float(Eigen::half(v)); }

// The analytic maps of makeWavyGrid on any mesh (smooth in the world position, signed view
// factors), packed, and the triangles cut into o.segments bands in their order.
LfmFile packAnalyticScene(const Geometry& g, const std::vector<VertexFrame>& frames, const WavyGridOptions& o) {
  const int s = o.surface_resolution, nv = o.view_resolution, k_count = o.terms;
  const uint32_t triangles = g.triangleCount(), vertices = g.vertexCount();

  LightFieldMaps m;
  m.surface_resolution = s;
  m.view_resolution = nv;
  m.term_count = k_count;
  auto corner = [&](uint32_t t, int c) { return g.indices[t * 3 + uint32_t(c)]; };
  auto pointOf = [&](uint32_t t, float b1, float b2, int axis) {
    const float b[3] = {1 - b1 - b2, b1, b2};
    float v = 0;
    for (int c = 0; c < 3; ++c) v += b[c] * g.positions[corner(t, c) * 3 + uint32_t(axis)];
    return v;
  };
  auto nodes = [&](auto value, std::vector<float>* out) {
    for (int j = 0; j < s; ++j)
      for (int i = 0; i + j < s; ++i)
        for (int c = 0; c < 3; ++c)
          out->push_back(roundHalf(value(float(i) / float(s - 1), float(j) / float(s - 1), c)));
  };
  for (uint32_t t = 0; t < triangles; ++t)
    nodes(
        [&](float b1, float b2, int c) {
          return 0.35f +
                 0.15f * std::sin(2.5f * pointOf(t, b1, b2, 0) + float(c)) * std::cos(2.0f * pointOf(t, b1, b2, 1));
        },
        &m.diffuse);
  for (int k = 0; k < k_count; ++k)
    for (uint32_t t = 0; t < triangles; ++t)
      for (int c = 0; c < 3; ++c) {
        // The last term only on the first half of the triangles: later segments have fewer terms.
        if (o.partial_terms && k == k_count - 1 && k > 0 && t >= triangles / 2) {
          m.surface_map.push_back(-1);
          continue;
        }
        m.surface_map.push_back(int32_t(m.surface_texels.size() / (size_t(surfaceNodeCount(s)) * 3)));
        nodes(
            [&](float b1, float b2, int ch) {
              const float hat = c == 0 ? 1 - b1 - b2 : (c == 1 ? b1 : b2);
              const float x = pointOf(t, b1, b2, 0), y = pointOf(t, b1, b2, 1);
              return hat * (0.5f + 0.3f * std::cos(1.7f * x * float(k + 1) + 0.5f * float(ch)) *
                                       std::sin(1.3f * y + float(k)));
            },
            &m.surface_texels);
      }
  for (int k = 0; k < k_count; ++k)
    for (uint32_t v = 0; v < vertices; ++v) {
      m.view_map.push_back(int32_t(m.view_texels.size() / (size_t(nv) * nv * 3)));
      for (int b = 0; b < nv; ++b)
        for (int a = 0; a < nv; ++a)
          for (int ch = 0; ch < 3; ++ch) {
            const float X = -1.0f + 2.0f * a / float(nv - 1), Y = -1.0f + 2.0f * b / float(nv - 1);
            // Signed, as PCA view factors are: the term subtracts light in some directions.
            m.view_texels.push_back(
                roundHalf(0.4f * std::sin(2.0f * X + float(k) + 0.3f * float(ch) + 0.1f * float(v % 5)) *
                          std::cos(1.5f * Y - 0.5f * float(k))));
          }
    }
  AtlasOptions atlas_options;
  atlas_options.max_atlas_size = o.max_atlas_size;
  Result<LfmFile> packed = packLightFieldMaps(g, frames, m, atlas_options);
  if (!packed.isOk()) return {};
  LfmFile file = std::move(packed).value();

  // Row bands of triangles as segments, each with its own bounds and term count.
  file.segments.clear();
  const uint32_t bands = uint32_t(std::max(o.segments, 1));
  for (uint32_t b = 0; b < bands; ++b) {
    Segment seg;
    seg.first_triangle = triangles * b / bands;
    seg.triangle_count = triangles * (b + 1) / bands - seg.first_triangle;
    seg.bounds_min = {1e30f, 1e30f, 1e30f};
    seg.bounds_max = {-1e30f, -1e30f, -1e30f};
    for (uint32_t t = seg.first_triangle; t < seg.first_triangle + seg.triangle_count; ++t)
      for (int c = 0; c < 3; ++c) {
        const float* p = &file.geometry.positions[corner(t, c) * 3];
        seg.bounds_min = {std::min(seg.bounds_min.x, p[0]), std::min(seg.bounds_min.y, p[1]),
                          std::min(seg.bounds_min.z, p[2])};
        seg.bounds_max = {std::max(seg.bounds_max.x, p[0]), std::max(seg.bounds_max.y, p[1]),
                          std::max(seg.bounds_max.z, p[2])};
        for (uint32_t k = 0; k < file.terms.size(); ++k)
          if (!file.surfaceRef(k, t, uint32_t(c)).isNone()) seg.term_count = std::max(seg.term_count, k + 1);
      }
    file.segments.push_back(seg);
  }
  return file;
}

}  // namespace

LfmFile makeWavyGrid(const WavyGridOptions& o) {
  const int n = o.quads;
  Geometry g;
  std::vector<VertexFrame> frames;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const float x = -1.0f + 2.0f * i / n, y = -1.0f + 2.0f * j / n;
      g.positions.insert(g.positions.end(), {x, y, height(x, y)});
      frames.push_back(duffFrame(heightNormal(x, y)));
    }
  auto id = [&](int i, int j) { return uint32_t(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      g.indices.insert(g.indices.end(), {id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      g.indices.insert(g.indices.end(), {id(i + 1, j + 1), id(i, j + 1), id(i, j)});  // assorted corner order
    }
  return packAnalyticScene(g, frames, o);
}

LfmFile makeLumpySphere(const WavyGridOptions& o) {
  const int n = std::max(o.quads, 3);  // rings between the poles; 2n points around each
  Geometry g;
  std::vector<Vec3> normals;
  auto radius = [](double theta, double phi) { return 1.0 + 0.2 * std::sin(3 * phi) * std::sin(2 * theta); };
  auto add = [&](double theta, double phi) {
    const double r = radius(theta, phi);
    g.positions.insert(g.positions.end(), {float(r * std::sin(theta) * std::cos(phi)),
                                           float(r * std::sin(theta) * std::sin(phi)), float(r * std::cos(theta))});
  };
  add(0, 0);  // north pole: vertex 0
  for (int j = 1; j < n; ++j)
    for (int i = 0; i < 2 * n; ++i) add(M_PI * j / n, M_PI * i / n);
  add(M_PI, 0);  // south pole: the last vertex
  const uint32_t south = g.vertexCount() - 1;
  auto ring = [&](int j, int i) { return uint32_t(1 + (j - 1) * 2 * n + (i % (2 * n))); };
  // Counter-clockwise seen from outside: with +z up, going round in +phi seen from above.
  for (int i = 0; i < 2 * n; ++i) g.indices.insert(g.indices.end(), {0, ring(1, i), ring(1, i + 1)});
  for (int j = 1; j + 1 < n; ++j)
    for (int i = 0; i < 2 * n; ++i) {
      g.indices.insert(g.indices.end(), {ring(j, i), ring(j + 1, i), ring(j + 1, i + 1)});
      g.indices.insert(g.indices.end(), {ring(j, i), ring(j + 1, i + 1), ring(j, i + 1)});
    }
  for (int i = 0; i < 2 * n; ++i) g.indices.insert(g.indices.end(), {south, ring(n - 1, i + 1), ring(n - 1, i)});
  // Frames about the area-weighted vertex normals.
  normals.assign(g.vertexCount(), Vec3{});
  for (uint32_t t = 0; t < g.triangleCount(); ++t) {
    const float* p[3];
    for (int c = 0; c < 3; ++c) p[c] = &g.positions[size_t(g.indices[t * 3 + uint32_t(c)]) * 3];
    const float e1[3] = {p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
    const float e2[3] = {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
    const Vec3 face{e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
    for (int c = 0; c < 3; ++c) {
      Vec3& v = normals[g.indices[t * 3 + uint32_t(c)]];
      v = {v.x + face.x, v.y + face.y, v.z + face.z};
    }
  }
  std::vector<VertexFrame> frames;
  for (const Vec3& v : normals) frames.push_back(duffFrame(normalize(v)));
  return packAnalyticScene(g, frames, o);
}

LfmFile toRgba8Atlases(const LfmFile& file) {
  LfmFile out = file;
  for (Atlas& atlas : out.atlases) {
    const uint32_t columns = atlas.tileColumns();
    std::vector<uint8_t> texels(size_t(atlas.width) * atlas.height * 4, 0);
    std::vector<ScaleBias> sbs(atlas.tile_count);
    auto half = [&](size_t texel, int c) {
      uint16_t bits;
      std::memcpy(&bits, &atlas.texels[texel * 8 + size_t(c) * 2], 2);
      return float(Eigen::numext::bit_cast<Eigen::half>(bits));
    };
    for (uint32_t tile = 0; tile < atlas.tile_count; ++tile) {
      const uint32_t x0 = (tile % columns) * atlas.tile_width, y0 = (tile / columns) * atlas.tile_height;
      for (int c = 0; c < 3; ++c) {
        float lo = INFINITY, hi = -INFINITY;
        for (uint32_t y = y0; y < y0 + atlas.tile_height; ++y)
          for (uint32_t x = x0; x < x0 + atlas.tile_width; ++x) {
            lo = std::min(lo, half(size_t(y) * atlas.width + x, c));
            hi = std::max(hi, half(size_t(y) * atlas.width + x, c));
          }
        const float scale = hi > lo ? (hi - lo) / 255.0f : 1.0f;
        sbs[tile].scale[c] = scale;
        sbs[tile].bias[c] = lo;
        for (uint32_t y = y0; y < y0 + atlas.tile_height; ++y)
          for (uint32_t x = x0; x < x0 + atlas.tile_width; ++x) {
            const size_t i = size_t(y) * atlas.width + x;
            texels[i * 4 + size_t(c)] = uint8_t(std::clamp(std::lround((half(i, c) - lo) / scale), 0L, 255L));
          }
      }
      for (uint32_t y = y0; y < y0 + atlas.tile_height; ++y)
        for (uint32_t x = x0; x < x0 + atlas.tile_width; ++x) texels[(size_t(y) * atlas.width + x) * 4 + 3] = 255;
    }
    atlas.format = TexelFormat::Rgba8;
    atlas.texels = std::move(texels);
    atlas.tile_scale_bias = std::move(sbs);
  }
  return out;
}

Result<LfmFile> toBc1Atlases(const LfmFile& file) {
  LfmFile out = file;
  for (Atlas& atlas : out.atlases) {
    // The packed atlases decode with the TERM's identity scale/bias (as in lfmconvert's
    // compression stage); the encoder gives each tile its own.
    LFM_ASSIGN_OR_RETURN(atlas, compressAtlasBc1(atlas, ScaleBias{}, Bc1Quality::RangeFit, 0, nullptr));
  }
  return out;
}

LfmFile withWeakLastTerm(LfmFile file, float factor) {
  if (file.terms.empty()) return file;
  const uint32_t last = uint32_t(file.terms.size()) - 1;
  auto scaleBy = [&](ScaleBias* sb) {
    for (int c = 0; c < 3; ++c) sb->scale[c] *= factor, sb->bias[c] *= factor;
  };
  scaleBy(&file.terms[last].view);
  std::set<std::pair<uint32_t, uint32_t>> tiles;  // (atlas, tile): a tile shared by vertices is scaled once
  for (uint32_t v = 0; v < file.geometry.vertexCount(); ++v) {
    const TileRef& ref = file.viewRef(last, v);
    if (!ref.isNone() && !file.atlases[ref.atlas].tile_scale_bias.empty()) tiles.insert({ref.atlas, ref.tile});
  }
  for (const auto& [atlas, tile] : tiles) scaleBy(&file.atlases[atlas].tile_scale_bias[tile]);
  return file;
}

Camera cameraLookingAtOrigin(const std::array<double, 3>& eye, uint32_t size) {
  CameraRig rig;
  rig.width = rig.height = size;
  rig.object_radius = 1.5;
  return lookAtCamera(rig, eye);
}

renderer::ViewCamera toViewCamera(const Camera& camera) {
  renderer::ViewCamera v;
  v.width = camera.intrinsics.width;
  v.height = camera.intrinsics.height;
  v.fx = camera.intrinsics.fx;
  v.fy = camera.intrinsics.fy;
  v.cx = camera.intrinsics.cx;
  v.cy = camera.intrinsics.cy;
  v.rotation = camera.rotation;
  v.position = camera.position;
  return v;
}

}  // namespace lfm::render_testing

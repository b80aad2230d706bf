#include "offline/decode/reference_decoder.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <thread>

#include "lfmformat/atlas_texels.h"
#include "lfmformat/sample_file.h"
#include "offline/compress/map_atlas.h"

namespace lfm {
namespace {

constexpr float kHalfUlpRelative = 1.0f / 2048.0f;  // fp16 rounds to within 2^-11 of |value|

float roundHalf(float v) { return float(Eigen::half(v)); }

Vec3 sub(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 scale(Vec3 a, float s) { return {a.x * s, a.y * s, a.z * s}; }
float dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 normalize(Vec3 a) { return scale(a, 1.0f / std::sqrt(dot(a, a))); }

// The frame docs/light-field-maps.md prescribes (Duff et al. 2017).
VertexFrame duffFrame(Vec3 z) {
  const float s = std::copysign(1.0f, z.z), a = -1.0f / (s + z.z), b = z.x * z.y * a;
  return {{1 + s * z.x * z.x * a, s * b, -s * z.x}, {b, s + z.y * z.y * a, -z.y}, z};
}

struct SplitMix {
  uint64_t state;
  double next() {  // [0, 1)
    uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    z ^= z >> 31;
    return double(z >> 11) / double(1ull << 53);
  }
  float uniform(float lo, float hi) { return lo + (hi - lo) * float(next()); }
  Vec3 unitUpper() {  // a unit vector with z > 0.3, for frames that do not flip
    for (;;) {
      Vec3 v{uniform(-1, 1), uniform(-1, 1), uniform(0.3f, 1)};
      if (dot(v, v) <= 1 && dot(v, v) > 0.1f) return normalize(v);
    }
  }
};

Vec3 vertexOf(const Geometry& g, uint32_t v) {
  return {g.positions[v * 3], g.positions[v * 3 + 1], g.positions[v * 3 + 2]};
}

// Maps given as functions; every corner and vertex has maps unless the id function says -1.
struct MapFunctions {
  int s = 5, n = 5, k = 1;
  // diffuse(t, b1, b2, channel), surface(term, t, corner, b1, b2, channel), view(term, v, X, Y, channel)
  std::function<float(uint32_t, float, float, int)> diffuse;
  std::function<float(uint32_t, uint32_t, uint32_t, float, float, int)> surface;
  std::function<float(uint32_t, uint32_t, float, float, int)> view;
  std::function<bool(uint32_t, uint32_t, uint32_t)> has_surface = [](uint32_t, uint32_t, uint32_t) { return true; };
  std::function<bool(uint32_t, uint32_t)> has_view = [](uint32_t, uint32_t) { return true; };
};

LightFieldMaps sampleMaps(const Geometry& g, const MapFunctions& f) {
  LightFieldMaps m;
  m.surface_resolution = f.s;
  m.view_resolution = f.n;
  m.term_count = f.k;
  const uint32_t triangles = g.triangleCount(), vertices = g.vertexCount();
  auto nodes = [&](const std::function<float(float, float, int)>& value, std::vector<float>* out) {
    for (int j = 0; j < f.s; ++j)
      for (int i = 0; i + j < f.s; ++i)
        for (int c = 0; c < 3; ++c)
          out->push_back(roundHalf(value(float(i) / float(f.s - 1), float(j) / float(f.s - 1), c)));
  };
  for (uint32_t t = 0; t < triangles; ++t)
    nodes([&](float b1, float b2, int c) { return f.diffuse(t, b1, b2, c); }, &m.diffuse);
  for (uint32_t k = 0; k < uint32_t(f.k); ++k)
    for (uint32_t t = 0; t < triangles; ++t)
      for (uint32_t j = 0; j < 3; ++j) {
        if (!f.has_surface(k, t, j)) {
          m.surface_map.push_back(-1);
          continue;
        }
        m.surface_map.push_back(int32_t(m.surface_texels.size() / (size_t(surfaceNodeCount(f.s)) * 3)));
        nodes([&](float b1, float b2, int c) { return f.surface(k, t, j, b1, b2, c); }, &m.surface_texels);
      }
  for (uint32_t k = 0; k < uint32_t(f.k); ++k)
    for (uint32_t v = 0; v < vertices; ++v) {
      if (!f.has_view(k, v)) {
        m.view_map.push_back(-1);
        continue;
      }
      m.view_map.push_back(int32_t(m.view_texels.size() / (size_t(f.n) * f.n * 3)));
      for (int b = 0; b < f.n; ++b)
        for (int a = 0; a < f.n; ++a)
          for (int c = 0; c < 3; ++c)
            m.view_texels.push_back(
                roundHalf(f.view(k, v, -1.0f + 2.0f * a / float(f.n - 1), -1.0f + 2.0f * b / float(f.n - 1), c)));
    }
  return m;
}

// `parameterisations`: TERM view_parameterisation of term k is entry k (missing entries: 0).
ReferenceDecoder decoderFor(const Geometry& g, const std::vector<VertexFrame>& frames, const MapFunctions& f,
                            const std::vector<ViewParameterisation>& parameterisations = {}) {
  Result<LfmFile> file = packLightFieldMaps(g, frames, sampleMaps(g, f));
  EXPECT_TRUE(file.isOk()) << file.status().toString();
  for (size_t k = 0; k < parameterisations.size() && k < file.value().terms.size(); ++k)
    file.value().terms[k].view_parameterisation = parameterisations[k];
  Result<ReferenceDecoder> decoder = ReferenceDecoder::create(file.value());
  EXPECT_TRUE(decoder.isOk()) << decoder.status().toString();
  return std::move(decoder).value();
}

// d reflected about the unit normal n: 2 (n · d) n − d (docs/light-field-maps.md, "Reflected
// view maps").
Vec3 reflectAbout(Vec3 d, Vec3 n) { return sub(scale(n, 2 * dot(n, d)), d); }

// Steps 1–3 of docs/light-field-maps.md with the analytic maps instead of stored ones; term k's
// directions reflected about the vertex normals where parameterisations[k] says so.
Rgb analytic(const Geometry& g, const std::vector<VertexFrame>& frames, const MapFunctions& f, uint32_t t, float b1,
             float b2, Vec3 eye, uint32_t terms, const std::vector<ViewParameterisation>& parameterisations = {}) {
  Rgb out;
  for (int c = 0; c < 3; ++c) out[c] = f.diffuse(t, b1, b2, c);
  const float b[3] = {1 - b1 - b2, b1, b2};
  const uint32_t* v = &g.indices[t * 3];
  Vec3 view[3], reflected[3];
  for (int i = 0; i < 3; ++i) {
    view[i] = normalize(sub(eye, vertexOf(g, v[i])));
    reflected[i] = reflectAbout(view[i], frames[v[i]].normal);
  }
  for (uint32_t k = 0; k < terms; ++k)
    for (uint32_t j = 0; j < 3; ++j) {
      const bool reflects =
          k < parameterisations.size() && parameterisations[k] == ViewParameterisation::ReflectedAboutNormal;
      const Vec3* d = reflects ? reflected : view;
      if (!f.has_surface(k, t, j) || !f.has_view(k, v[j])) continue;
      float x = 0, y = 0;
      for (int i = 0; i < 3; ++i) {
        x += b[i] * dot(d[i], frames[v[j]].tangent);
        y += b[i] * dot(d[i], frames[v[j]].bitangent);
      }
      for (int c = 0; c < 3; ++c) out[c] += f.surface(k, t, j, b1, b2, c) * f.view(k, v[j], x, y, c);
    }
  return out;
}

// A bent strip of four triangles; indices in assorted corner orders.
Geometry bentStrip() {
  Geometry g;
  g.positions = {0, 0, 0, 1, 0, 0.2f, 0, 1, 0.1f, 1, 1, 0.4f, 2, 0, 0.7f, 2, 1, 0.9f};
  g.indices = {0, 1, 2, 3, 2, 1, 1, 4, 3, 5, 3, 4};
  return g;
}

std::vector<VertexFrame> randomFrames(const Geometry& g, uint64_t seed) {
  SplitMix rng{seed};
  std::vector<VertexFrame> frames;
  for (uint32_t v = 0; v < g.vertexCount(); ++v) frames.push_back(duffFrame(rng.unitUpper()));
  return frames;
}

// Linear maps whose node values are dyadic with few bits (coefficients multiples of 1/64, nodes
// at multiples of 1/4 in b and 1/2 in X, Y), so that fp16 stores them exactly, extrapolated
// texels included, and only float arithmetic separates the decoder from the analytic value.
MapFunctions dyadicLinearMaps(uint64_t seed, int terms) {
  SplitMix rng{seed};
  auto coefficient = [&] { return float(int(rng.uniform(-64, 64))) / 64.0f; };
  std::vector<float> c(2000);
  for (float& x : c) x = coefficient();
  MapFunctions f;
  f.s = 5;
  f.n = 5;
  f.k = terms;
  f.diffuse = [c](uint32_t t, float b1, float b2, int ch) {
    const size_t o = (t * 3 + size_t(ch)) * 3;
    return c[o] + c[o + 1] * b1 + c[o + 2] * b2;
  };
  f.surface = [c](uint32_t k, uint32_t t, uint32_t j, float b1, float b2, int ch) {
    const size_t o = 100 + (((k * 8 + t) * 3 + j) * 3 + size_t(ch)) * 3;
    return c[o] + c[o + 1] * b1 + c[o + 2] * b2;
  };
  f.view = [c](uint32_t k, uint32_t v, float x, float y, int ch) {
    const size_t o = 1000 + ((k * 8 + v) * 3 + size_t(ch)) * 3;
    return c[o] + c[o + 1] * x + c[o + 2] * y;
  };
  return f;
}

TEST(ReferenceDecoder, ReproducesLinearMapsAtRandomPointsAndEyes) {
  const Geometry g = bentStrip();
  const std::vector<VertexFrame> frames = randomFrames(g, 11);
  const MapFunctions f = dyadicLinearMaps(12, 2);
  const ReferenceDecoder decoder = decoderFor(g, frames, f);
  ASSERT_EQ(decoder.termCount(), 2u);
  SplitMix rng{13};
  for (int n = 0; n < 2000; ++n) {
    const uint32_t t = uint32_t(rng.next() * g.triangleCount());
    float b1 = rng.uniform(0, 1), b2 = rng.uniform(0, 1);
    if (b1 + b2 > 1) b1 = 1 - b1, b2 = 1 - b2;
    const Vec3 eye{rng.uniform(-3, 5), rng.uniform(-3, 4), rng.uniform(1.5f, 4)};
    const Rgb got = decoder.evaluate(t, b1, b2, eye, 2);
    const Rgb want = analytic(g, frames, f, t, b1, b2, eye, 2);
    // Values are O(1): diffuse ≤ 3, each of the 6 products ≤ 9 with cancellations, so 1e-5 is
    // about 100 float ulps, well below any sampling mistake (which moves values by ~1e-2).
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(got[c], want[c], 1e-5f) << "triangle " << t << " channel " << c;
  }
}

TEST(ReferenceDecoder, ReproducesGeneralLinearMapsWithinHalfRounding) {
  // Coefficients that fp16 does not store exactly, and resolutions whose node spacing is not
  // dyadic. Bound: a node is off by ≤ 2^-11 |value| ≤ 2^-11 · 2; an extrapolated texel by three
  // node errors plus its own rounding, ≤ 4 · 2^-11 · 2.5; bilinear weights are convex, so a
  // surface lookup is off by εs ≤ 4.9e-3 and a view lookup by εv ≤ 2^-11 · 2 ≈ 1e-3. One corner's
  // product: ≤ 2.5 εv + 2 εs ≈ 1.2e-2; diffuse ≤ εs; in all ≤ εs + 3 · 1.2e-2 ≈ 4.1e-2.
  const Geometry g = bentStrip();
  const std::vector<VertexFrame> frames = randomFrames(g, 21);
  SplitMix rng{22};
  std::vector<float> c(400);
  for (float& x : c) x = rng.uniform(-0.5f, 0.5f);
  MapFunctions f;
  f.s = 7;
  f.n = 9;
  f.k = 1;
  f.diffuse = [c](uint32_t t, float b1, float b2, int ch) {
    return 2 * c[t * 9 + size_t(ch) * 3] + c[t * 9 + size_t(ch) * 3 + 1] * b1 + c[t * 9 + size_t(ch) * 3 + 2] * b2;
  };
  f.surface = [c](uint32_t, uint32_t t, uint32_t j, float b1, float b2, int ch) {
    const size_t o = 40 + ((t * 3 + j) * 3 + size_t(ch)) * 3;
    return 2 * c[o] + c[o + 1] * b1 + c[o + 2] * b2;
  };
  f.view = [c](uint32_t, uint32_t v, float x, float y, int ch) {
    const size_t o = 200 + (v * 3 + size_t(ch)) * 3;
    return 2 * c[o] + c[o + 1] * x + c[o + 2] * y;
  };
  const ReferenceDecoder decoder = decoderFor(g, frames, f);
  double worst = 0;
  for (int n = 0; n < 2000; ++n) {
    const uint32_t t = uint32_t(rng.next() * g.triangleCount());
    float b1 = rng.uniform(0, 1), b2 = rng.uniform(0, 1);
    if (b1 + b2 > 1) b1 = 1 - b1, b2 = 1 - b2;
    const Vec3 eye{rng.uniform(-3, 5), rng.uniform(-3, 4), rng.uniform(1.5f, 4)};
    const Rgb got = decoder.evaluate(t, b1, b2, eye, 1);
    const Rgb want = analytic(g, frames, f, t, b1, b2, eye, 1);
    for (int ch = 0; ch < 3; ++ch) worst = std::max(worst, double(std::fabs(got[ch] - want[ch])));
  }
  EXPECT_LT(worst, 4.1e-2);
  // The bound is loose: 7e-4 was measured, and a sampling slip gives ~1e-2 or more.
  EXPECT_LT(worst, 5e-3);
}

// Reflected view maps, against the analytic rule: linear maps are reproduced exactly by bilinear
// lookups, so the decoder must equal the rule evaluated in float at any point of any triangle,
// term 0 reflected and term 1 not in the same file.
TEST(ReferenceDecoder, ReproducesLinearMapsWithReflectedDirections) {
  const Geometry g = bentStrip();
  const std::vector<VertexFrame> frames = randomFrames(g, 71);
  const MapFunctions f = dyadicLinearMaps(72, 2);
  const std::vector<ViewParameterisation> mixed = {ViewParameterisation::ReflectedAboutNormal,
                                                   ViewParameterisation::VertexFrame};
  const ReferenceDecoder decoder = decoderFor(g, frames, f, mixed);
  const ReferenceDecoder view_only = decoderFor(g, frames, f);
  SplitMix rng{73};
  double largest_change = 0;
  for (int n = 0; n < 2000; ++n) {
    const uint32_t t = uint32_t(rng.next() * g.triangleCount());
    float b1 = rng.uniform(0, 1), b2 = rng.uniform(0, 1);
    if (b1 + b2 > 1) b1 = 1 - b1, b2 = 1 - b2;
    const Vec3 eye{rng.uniform(-3, 5), rng.uniform(-3, 4), rng.uniform(1.5f, 4)};
    const Rgb got = decoder.evaluate(t, b1, b2, eye, 2);
    const Rgb want = analytic(g, frames, f, t, b1, b2, eye, 2, mixed);
    // Same bound and reasons as ReproducesLinearMapsAtRandomPointsAndEyes.
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(got[c], want[c], 1e-5f) << "triangle " << t << " channel " << c;
    // The term left in the vertex frame decodes exactly as in a file without reflected terms.
    EXPECT_EQ(decoder.evaluateTerm(t, b1, b2, eye, 1), view_only.evaluateTerm(t, b1, b2, eye, 1));
    const Rgb was = view_only.evaluateTerm(t, b1, b2, eye, 0), is = decoder.evaluateTerm(t, b1, b2, eye, 0);
    for (int c = 0; c < 3; ++c) largest_change = std::max(largest_change, double(std::fabs(is[c] - was[c])));
  }
  // The reflected term reads other view-map points (values O(1), coefficients ≥ 1/64).
  EXPECT_GT(largest_change, 0.1);
}

// The rule by hand at a corner, where interpolation is exact: at barycentric (1, 0, 0) corner j's
// XY point is r · (x_j, y_j) with r = 2 (n_0 · d_0) n_0 − d_0, d_0 the unit direction from vertex
// 0 to the eye and n_0 its frame normal. For corner 0 itself that is (−X, −Y) of the view
// direction (x_0, y_0 ⟂ n_0): only its own map is read rotated by 180°; corners 1 and 2 read
// points that are no rotation of their view-direction points, because their normals differ.
TEST(ReferenceDecoder, ReflectedLookupAtACornerIsTheHandComputedRule) {
  const Geometry g = bentStrip();
  const std::vector<VertexFrame> frames = randomFrames(g, 81);
  MapFunctions f = dyadicLinearMaps(82, 1);
  const uint32_t t = 1;  // corners 3, 2, 1
  const Vec3 eye{0.7f, -1.9f, 3.1f};
  const uint32_t* v = &g.indices[t * 3];
  const Vec3 d0 = normalize(sub(eye, vertexOf(g, v[0])));
  const Vec3 r0 = reflectAbout(d0, frames[v[0]].normal);
  for (uint32_t corner = 0; corner < 3; ++corner) {
    // Only this corner of triangle t has maps, so the term is its product alone.
    f.has_surface = [&](uint32_t, uint32_t tri, uint32_t j) { return tri != t || j == corner; };
    const ReferenceDecoder reflected = decoderFor(g, frames, f, {ViewParameterisation::ReflectedAboutNormal});
    const ReferenceDecoder view = decoderFor(g, frames, f);
    const VertexFrame& frame = frames[v[corner]];
    const Rgb got = reflected.evaluateTerm(t, 0, 0, eye, 0);
    const Rgb got_view = view.evaluateTerm(t, 0, 0, eye, 0);
    for (int c = 0; c < 3; ++c) {
      const float s = f.surface(0, t, corner, 0, 0, c);
      const float want = s * f.view(0, v[corner], dot(r0, frame.tangent), dot(r0, frame.bitangent), c);
      EXPECT_NEAR(got[c], want, 1e-5f) << "corner " << corner << " channel " << c;
      const float rotated = s * f.view(0, v[corner], -dot(d0, frame.tangent), -dot(d0, frame.bitangent), c);
      const float unreflected = s * f.view(0, v[corner], dot(d0, frame.tangent), dot(d0, frame.bitangent), c);
      EXPECT_NEAR(got_view[c], unreflected, 1e-5f) << "corner " << corner << " channel " << c;
      if (corner == 0) {
        EXPECT_NEAR(got[c], rotated, 1e-5f) << "channel " << c;
      }
    }
    if (corner == 0) continue;
    // The point read is not the rotated view point (the frames' normals are ~tens of degrees apart).
    const float rx = dot(r0, frame.tangent), ry = dot(r0, frame.bitangent);
    const float dx = dot(d0, frame.tangent), dy = dot(d0, frame.bitangent);
    EXPECT_GT(std::hypot(rx + dx, ry + dy), 0.05f) << "corner " << corner;
  }
}

// The eye on a vertex: its direction is 0 and so is its reflection (XY 0), not a NaN.
TEST(ReferenceDecoder, ReflectedDirectionOfAnEyeOnAVertexIsZero) {
  const Geometry g = bentStrip();
  const std::vector<VertexFrame> frames = randomFrames(g, 91);
  const MapFunctions f = dyadicLinearMaps(92, 1);
  const ReferenceDecoder reflected = decoderFor(g, frames, f, {ViewParameterisation::ReflectedAboutNormal});
  const ReferenceDecoder view = decoderFor(g, frames, f);
  const Vec3 eye = vertexOf(g, g.indices[0]);
  // At corner 0 every corner's XY point is vertex 0's, 0 for both parameterisations.
  EXPECT_EQ(reflected.evaluate(0, 0, 0, eye, 1), view.evaluate(0, 0, 0, eye, 1));
  for (float x : reflected.evaluate(0, 0.3f, 0.3f, eye, 1)) EXPECT_TRUE(std::isfinite(x));
}

TEST(ReferenceDecoder, NodesDecodeToTheirNodeValues) {
  Geometry g;
  g.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  g.indices = {0, 1, 2};
  const std::vector<VertexFrame> frames(3, VertexFrame{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
  // Values that no filter reproduces between nodes: a node must be read alone.
  auto bumpy = [](float a, float b, int ch) { return std::sin(7.0f * a + 3.0f * ch) * std::cos(5.0f * b); };
  MapFunctions f;
  f.s = 5;  // nodes at multiples of 1/4: b · (S − 1) is exact in float, so fx = fy = 0 exactly
  f.n = 5;
  f.diffuse = [&](uint32_t, float b1, float b2, int ch) { return bumpy(b1, b2, ch); };
  f.surface = [&](uint32_t, uint32_t, uint32_t, float b1, float b2, int ch) { return 1.5f + bumpy(b2, b1, ch); };
  f.view = [&](uint32_t, uint32_t v, float x, float y, int ch) { return bumpy(x + float(v), y, ch); };
  f.has_surface = [](uint32_t, uint32_t, uint32_t j) { return j == 0; };
  const ReferenceDecoder decoder = decoderFor(g, frames, f);
  for (int j = 0; j < f.s; ++j)
    for (int i = 0; i + j < f.s; ++i) {
      const float b1 = float(i) / 4, b2 = float(j) / 4;
      const Rgb got = decoder.evaluateDiffuse(0, b1, b2);
      for (int ch = 0; ch < 3; ++ch) EXPECT_EQ(got[ch], roundHalf(bumpy(b1, b2, ch))) << i << "," << j;
    }
  // View nodes: at corner 0 (b = 0) only vertex 0's direction counts; put the eye along a node's
  // direction. All frames are equal, so every corner would see the same XY point.
  for (int b = 1; b < f.n - 1; ++b)
    for (int a = 1; a < f.n - 1; ++a) {
      const float x = -1.0f + 0.5f * float(a), y = -1.0f + 0.5f * float(b);
      const Vec3 eye = scale(Vec3{x, y, std::sqrt(1 - x * x - y * y)}, 3.0f);
      const Rgb got = decoder.evaluateTerm(0, 0, 0, eye, 0);
      for (int ch = 0; ch < 3; ++ch) {
        const float want = roundHalf(1.5f + bumpy(0, 0, ch)) * roundHalf(bumpy(x, y, ch));
        // XY is computed from a normalised float direction, ~1e-7 off the node; the map's slope
        // is at most ~7 per unit, so 1e-5 is ample and far below a neighbouring node's difference.
        EXPECT_NEAR(got[ch], want, 1e-5f) << a << "," << b;
      }
    }
}

// Two triangles P Q R and Q P T sharing edge P Q, with each triangle's corner order rotated so
// that the edge is each one's b2 = 0 edge, hypotenuse or b1 = 0 edge, in both windings of the
// second. Maps sample smooth functions of position; surface maps carry the corner's hat
// function, as fitted maps do, so that a corner off the edge contributes 0 there.
TEST(ReferenceDecoder, SharedEdgesDecodeIdenticallyFromBothSides) {
  const Vec3 p{0, 0, 0}, q{1, 0.2f, 0.1f}, r{0.3f, 1, 0.2f}, tt{0.6f, -0.9f, -0.3f};
  auto smooth = [](Vec3 x, float phase, int ch) {
    return 0.6f * std::sin(2.1f * x.x + 1.3f * x.y + phase + float(ch)) + 0.4f * std::cos(1.7f * x.z - phase);
  };
  int combinations = 0;
  for (int rot_a = 0; rot_a < 3; ++rot_a)
    for (int rot_b = 0; rot_b < 3; ++rot_b)
      for (int flip_b = 0; flip_b < 2; ++flip_b) {
        Geometry g;
        for (Vec3 v : {p, q, r, tt}) g.positions.insert(g.positions.end(), {v.x, v.y, v.z});
        uint32_t a[3] = {0, 1, 2};
        uint32_t b[3] = {1, 0, 3};
        if (flip_b) std::swap(b[1], b[2]);
        for (int i = 0; i < 3; ++i) g.indices.push_back(a[(i + rot_a) % 3]);
        for (int i = 0; i < 3; ++i) g.indices.push_back(b[(i + rot_b) % 3]);
        const std::vector<VertexFrame> frames = randomFrames(g, 31);
        MapFunctions f;
        f.s = 6;
        f.n = 7;
        f.k = 2;
        // Maps are sampled at nodes only. A node's position is summed in vertex order from integer
        // weights, so that both triangles compute a shared node bit for bit: a last-bit difference
        // could flip its fp16 rounding and fake a seam.
        auto weights = [&](float b1, float b2, int w[3]) {
          w[1] = int(std::lround(b1 * float(f.s - 1))), w[2] = int(std::lround(b2 * float(f.s - 1)));
          w[0] = f.s - 1 - w[1] - w[2];
        };
        auto position = [&](uint32_t t, float b1, float b2) {
          int w[3];
          weights(b1, b2, w);
          double sum[3] = {0, 0, 0};
          for (uint32_t v = 0; v < g.vertexCount(); ++v)
            for (int i = 0; i < 3; ++i)
              if (g.indices[t * 3 + uint32_t(i)] == v)
                for (int axis = 0; axis < 3; ++axis)
                  sum[axis] += double(w[i]) * double(g.positions[v * 3 + uint32_t(axis)]);
          const double n = double(f.s - 1);
          return Vec3{float(sum[0] / n), float(sum[1] / n), float(sum[2] / n)};
        };
        f.diffuse = [&](uint32_t t, float b1, float b2, int ch) { return smooth(position(t, b1, b2), 0, ch); };
        f.surface = [&](uint32_t k, uint32_t t, uint32_t j, float b1, float b2, int ch) {
          int w[3];
          weights(b1, b2, w);
          const float hat = float(w[j]) / float(f.s - 1);
          const float phase = float(k) + 0.7f * float(g.indices[t * 3 + j]);
          return hat * (1.0f + smooth(position(t, b1, b2), phase, ch));
        };
        f.view = [&](uint32_t k, uint32_t v, float x, float y, int ch) {
          return 0.5f + 0.3f * std::sin(1.5f * x + float(v + k + ch)) * std::cos(1.1f * y);
        };
        const ReferenceDecoder decoder = decoderFor(g, frames, f);
        // Barycentrics of the edge point (1 − s) P + s Q in triangle t.
        auto edgePoint = [&](uint32_t t, float s, float* b1, float* b2) {
          float w[3];
          for (int i = 0; i < 3; ++i) {
            const uint32_t v = g.indices[t * 3 + i];
            w[i] = v == 0 ? 1 - s : v == 1 ? s : 0;
          }
          *b1 = w[1], *b2 = w[2];
        };
        SplitMix rng{uint64_t(32 + combinations)};
        for (int n = 0; n <= 40; ++n) {
          const float s = float(n) / 40.0f + (n % 2 ? 0.0037f : 0.0f);
          float a1, a2, c1, c2;
          edgePoint(0, s, &a1, &a2);
          edgePoint(1, s, &c1, &c2);
          const Rgb da = decoder.evaluateDiffuse(0, a1, a2), db = decoder.evaluateDiffuse(1, c1, c2);
          const Vec3 eye{rng.uniform(-2, 3), rng.uniform(-2, 3), rng.uniform(1, 3)};
          const Rgb ea = decoder.evaluate(0, a1, a2, eye, 2), eb = decoder.evaluate(1, c1, c2, eye, 2);
          for (int ch = 0; ch < 3; ++ch) {
            // Both sides read the same edge nodes; only on a hypotenuse does an extrapolated
            // texel enter, with weight fx(1 − fx) ≤ 1/4 and its fp16 rounding ≤ 2^-11 · 2, so
            // ≤ 2.5e-4 per map. Diffuse: that plus float noise. Full value: diffuse and two
            // corners × two terms, each surface error times a view value ≤ 0.8: ≤ 1.5e-3.
            ASSERT_NEAR(da[ch], db[ch], 3e-4f)
                << "rotations " << rot_a << "," << rot_b << " flip " << flip_b << " s " << s;
            ASSERT_NEAR(ea[ch], eb[ch], 1.5e-3f)
                << "rotations " << rot_a << "," << rot_b << " flip " << flip_b << " s " << s;
          }
        }
        ++combinations;
      }
  EXPECT_EQ(combinations, 18);
}

TEST(ReferenceDecoder, MissingMapsContributeNothing) {
  const Geometry g = bentStrip();
  const std::vector<VertexFrame> frames = randomFrames(g, 41);
  MapFunctions f = dyadicLinearMaps(42, 2);
  f.has_surface = [](uint32_t k, uint32_t t, uint32_t j) { return (k + t + j) % 3 != 0; };
  f.has_view = [](uint32_t k, uint32_t v) { return (k + v) % 4 != 1; };
  const ReferenceDecoder decoder = decoderFor(g, frames, f);
  MapFunctions all = f;  // the same maps without holes, to prove the holes matter
  all.has_surface = [](uint32_t, uint32_t, uint32_t) { return true; };
  all.has_view = [](uint32_t, uint32_t) { return true; };
  SplitMix rng{43};
  double largest_hole_effect = 0;
  for (int n = 0; n < 300; ++n) {
    const uint32_t t = uint32_t(rng.next() * g.triangleCount());
    const float b1 = rng.uniform(0, 0.5f), b2 = rng.uniform(0, 0.5f);
    const Vec3 eye{rng.uniform(-3, 5), rng.uniform(-3, 4), rng.uniform(1.5f, 4)};
    const Rgb got = decoder.evaluate(t, b1, b2, eye, 2);
    const Rgb want = analytic(g, frames, f, t, b1, b2, eye, 2);
    const Rgb full = analytic(g, frames, all, t, b1, b2, eye, 2);
    for (int c = 0; c < 3; ++c) {
      ASSERT_NEAR(got[c], want[c], 1e-5f);  // as in ReproducesLinearMapsAtRandomPointsAndEyes
      largest_hole_effect = std::max(largest_hole_effect, double(std::fabs(full[c] - want[c])));
    }
  }
  EXPECT_GT(largest_hole_effect, 0.1);
}

TEST(ReferenceDecoder, ZeroTermsIsTheDiffuseLayer) {
  const Geometry g = bentStrip();
  const std::vector<VertexFrame> frames = randomFrames(g, 51);
  const ReferenceDecoder decoder = decoderFor(g, frames, dyadicLinearMaps(52, 2));
  MapFunctions diffuse_only = dyadicLinearMaps(52, 0);
  const ReferenceDecoder matte = decoderFor(g, frames, diffuse_only);
  EXPECT_EQ(matte.termCount(), 0u);
  const Vec3 eye{0.5f, 0.5f, 3};
  for (uint32_t t = 0; t < g.triangleCount(); ++t) {
    const Rgb d = decoder.evaluateDiffuse(t, 0.2f, 0.3f);
    EXPECT_EQ(decoder.evaluate(t, 0.2f, 0.3f, eye, 0), d);
    EXPECT_EQ(matte.evaluate(t, 0.2f, 0.3f, eye, 5), d);  // more terms than the file has: none
    EXPECT_EQ(matte.evaluateTerm(t, 0.2f, 0.3f, eye, 0), (Rgb{0, 0, 0}));
    EXPECT_NE(decoder.evaluate(t, 0.2f, 0.3f, eye, 2), d);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(d[c], diffuse_only.diffuse(t, 0.2f, 0.3f, c), 1e-5f);
  }
}

// One triangle, every map a constant tile in RGBA8 atlases built by hand.
LfmFile handBuiltRgba8File() {
  LfmFile f;
  f.geometry.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  f.geometry.indices = {0, 1, 2};
  f.frames.assign(3, VertexFrame{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
  TermRecord term;
  term.surface_resolution = 2;
  term.view_resolution = 2;
  term.surface = {{0.5f, 0.25f, 2}, {0.1f, -0.2f, 0.3f}};
  term.view = {{100, 100, 100}, {50, 50, 50}};  // replaced by the view atlas's per-tile values
  f.terms = {term};
  f.segments = {{0, 1, 1, {0, 0, 0}, {1, 1, 0}}};
  // Two 4 × 4 tiles side by side (S = N = 2, gutter 1); tile i's texels are (40 + 60 i, 90 + 50 i, 200 − 70 i).
  auto atlas = [](AtlasUsage usage, std::vector<ScaleBias> per_tile) {
    Atlas a;
    a.usage = usage;
    a.format = TexelFormat::Rgba8;
    a.width = 8;
    a.height = 4;
    a.tile_width = a.tile_height = 4;
    a.tile_count = 2;
    a.gutter = 1;
    for (uint32_t y = 0; y < 4; ++y)
      for (uint32_t x = 0; x < 8; ++x) {
        const int i = int(x / 4);
        a.texels.insert(a.texels.end(), {uint8_t(40 + 60 * i), uint8_t(90 + 50 * i), uint8_t(200 - 70 * i), 255});
      }
    a.tile_scale_bias = std::move(per_tile);
    return a;
  };
  f.atlases.push_back(atlas(AtlasUsage::Diffuse, {{{1, 1, 1}, {0, 0, 0}}, {{2, 3, 4}, {-1, 0.5f, 0.25f}}}));
  f.atlases.push_back(atlas(AtlasUsage::Surface, {}));
  f.atlases.push_back(atlas(AtlasUsage::View, {{{1, 2, 3}, {0, 0, 0}}, {{-1, 0.5f, 2}, {1, 1, -1}}}));
  f.diffuse = {{0, 1}};
  f.surface_refs = {{1, 0}, {1, 1}, {1, 0}};
  f.view_refs = {{2, 1}, {2, 0}, {2, 1}};
  return f;
}

TEST(ReferenceDecoder, HonoursTermAndPerTileScaleBias) {
  Result<ReferenceDecoder> decoder = ReferenceDecoder::create(handBuiltRgba8File());
  ASSERT_TRUE(decoder.isOk()) << decoder.status().toString();
  auto stored = [](int tile, int c) {
    return float(c == 0 ? 40 + 60 * tile : c == 1 ? 90 + 50 * tile : 200 - 70 * tile) / 255.0f;
  };
  const float surface_scale[3] = {0.5f, 0.25f, 2}, surface_bias[3] = {0.1f, -0.2f, 0.3f};
  const float diffuse_scale[3] = {2, 3, 4}, diffuse_bias[3] = {-1, 0.5f, 0.25f};
  const float view_scale[2][3] = {{1, 2, 3}, {-1, 0.5f, 2}}, view_bias[2][3] = {{0, 0, 0}, {1, 1, -1}};
  const int surface_tile[3] = {0, 1, 0}, view_tile[3] = {1, 0, 1};
  const Rgb got = decoder.value().evaluate(0, 0.3f, 0.2f, Vec3{0.2f, 0.1f, 2}, 1);
  for (int c = 0; c < 3; ++c) {
    float want = stored(1, c) * diffuse_scale[c] + diffuse_bias[c];
    for (int j = 0; j < 3; ++j) {
      const float s = stored(surface_tile[j], c) * surface_scale[c] + surface_bias[c];
      const float v = stored(view_tile[j], c) * view_scale[view_tile[j]][c] + view_bias[view_tile[j]][c];
      want += s * v;
    }
    // Constant tiles: bilinear weights sum to 1 up to float rounding, so ~1e-6 relative.
    EXPECT_NEAR(got[c], want, 1e-5f) << "channel " << c;
  }
}

TEST(ReferenceDecoder, DecodesBc1ThroughTheReferenceBc1Decoder) {
  // One block, endpoints pure red (0xF800) and pure blue (0x001F), c0 > c1: the four palette
  // entries are red, blue, (2 red + blue) / 3 and (red + 2 blue) / 3; rows use indices 0 … 3.
  Atlas a;
  a.usage = AtlasUsage::Diffuse;
  a.format = TexelFormat::Bc1Rgb;
  a.width = a.height = a.tile_width = a.tile_height = 4;
  a.tile_count = 1;
  a.texels = {0x00, 0xF8, 0x1F, 0x00, 0x00, 0x55, 0xAA, 0xFF};
  const std::vector<float> rgb = decodeAtlasRgb(a);
  ASSERT_EQ(rgb.size(), 4u * 4u * 3u);
  const float want[4][3] = {{1, 0, 0}, {0, 0, 1}, {170 / 255.0f, 0, 85 / 255.0f}, {85 / 255.0f, 0, 170 / 255.0f}};
  for (int y = 0; y < 4; ++y)
    for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(rgb[(size_t(y) * 4 + 1) * 3 + size_t(c)], want[y][c]) << y << c;

  // The built-in sample file stores BC1 atlases: it decodes, and every value is finite.
  Result<ReferenceDecoder> decoder = ReferenceDecoder::create(makeSampleLfm());
  ASSERT_TRUE(decoder.isOk()) << decoder.status().toString();
  const Rgb v = decoder.value().evaluate(0, 0.25f, 0.25f, Vec3{0, 0, 5}, decoder.value().termCount());
  for (float x : v) EXPECT_TRUE(std::isfinite(x));
}

TEST(ReferenceDecoder, RejectsInvalidFiles) {
  LfmFile bad_ref = handBuiltRgba8File();
  bad_ref.surface_refs[1].tile = 2;  // the atlas has two tiles
  Result<ReferenceDecoder> decoder = ReferenceDecoder::create(bad_ref);
  ASSERT_FALSE(decoder.isOk());
  EXPECT_EQ(decoder.status().code(), StatusCode::InvalidData);
  EXPECT_NE(decoder.status().message().find("SREF"), std::string::npos) << decoder.status().message();

  LfmFile small_tiles = handBuiltRgba8File();
  small_tiles.terms[0].view_resolution = 3;  // a 3 × 3 map and its gutter need 5 × 5 texels
  decoder = ReferenceDecoder::create(small_tiles);
  ASSERT_FALSE(decoder.isOk());
  EXPECT_EQ(decoder.status().code(), StatusCode::InvalidData);
  EXPECT_NE(decoder.status().message().find("cannot hold a map of resolution 3"), std::string::npos)
      << decoder.status().message();
}

// Valid files whose view maps need a projection evaluateTerm does not implement, whatever the
// parameterisation: refused, not decoded as XY maps.
TEST(ReferenceDecoder, RefusesViewMappingsItDoesNotEvaluate) {
  LfmFile reflected = makeSampleLfm();
  reflected.terms[1].view_parameterisation = ViewParameterisation::ReflectedAboutNormal;
  EXPECT_TRUE(ReferenceDecoder::create(reflected).isOk());
  reflected.terms[1].view_projection = ViewProjection::Concentric;
  Result<ReferenceDecoder> decoder = ReferenceDecoder::create(reflected);
  ASSERT_FALSE(decoder.isOk());
  EXPECT_EQ(decoder.status().code(), StatusCode::Unsupported);
  EXPECT_NE(decoder.status().message().find("term 2 of 2 has view_projection 2"), std::string::npos)
      << decoder.status().message();

  LfmFile projected = makeSampleLfm();
  projected.terms[0].view_projection = ViewProjection::HemiOctahedral;
  decoder = ReferenceDecoder::create(projected);
  ASSERT_FALSE(decoder.isOk());
  EXPECT_EQ(decoder.status().code(), StatusCode::Unsupported);
  EXPECT_NE(decoder.status().message().find("term 1 of 2 has view_projection 1"), std::string::npos)
      << decoder.status().message();

  EXPECT_TRUE(ReferenceDecoder::create(makeSampleLfm()).isOk());
}

TEST(ReferenceDecoder, ConcurrentCallsAgreeWithSequentialOnes) {
  const Geometry g = bentStrip();
  const std::vector<VertexFrame> frames = randomFrames(g, 61);
  const ReferenceDecoder decoder = decoderFor(g, frames, dyadicLinearMaps(62, 2));
  auto run = [&](int worker, std::vector<Rgb>* out) {
    SplitMix rng{uint64_t(63 + worker)};
    for (int n = 0; n < 500; ++n) {
      const uint32_t t = uint32_t(rng.next() * g.triangleCount());
      const Vec3 eye{rng.uniform(-3, 5), rng.uniform(-3, 4), rng.uniform(1.5f, 4)};
      out->push_back(decoder.evaluate(t, rng.uniform(0, 0.5f), rng.uniform(0, 0.5f), eye, 2));
    }
  };
  std::vector<std::vector<Rgb>> parallel(4), sequential(4);
  std::vector<std::thread> threads;
  for (int w = 0; w < 4; ++w) threads.emplace_back(run, w, &parallel[size_t(w)]);
  for (std::thread& t : threads) t.join();
  for (int w = 0; w < 4; ++w) run(w, &sequential[size_t(w)]);
  EXPECT_EQ(parallel, sequential);
}

}  // namespace
}  // namespace lfm

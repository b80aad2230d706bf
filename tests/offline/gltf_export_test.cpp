// --export-gltf read back as a glTF viewer reads it: tinygltf loads the .glb (and decodes its
// PNGs), and each triangle's texture, looked up through its glTF UVs with a viewer's bilinear
// filter, must show what the CPU reference decoder gives for the diffuse layer.

#include "offline/export/gltf_export.h"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "capture_test_files.h"
#include "export_test_files.h"
#include "lfmformat/atomic_file.h"
#include "lfmformat/reader.h"
#include "offline/capture/image.h"
#include "offline/capture/up_axis.h"
#include "offline/decode/reference_decoder.h"

namespace lfm {
namespace {

using export_testing::sampleWithBc1Diffuse;
using export_testing::sampleWithHalfDiffuse;

tinygltf::Model loadGlb(const std::vector<uint8_t>& glb) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string error, warning;
  const bool ok = loader.LoadBinaryFromMemory(&model, &error, &warning, glb.data(), unsigned(glb.size()));
  EXPECT_TRUE(ok) << error;
  EXPECT_EQ(warning, "");
  return model;
}

// The accessor's values as floats (FLOAT) or indices (UNSIGNED_INT), tightly packed as the
// exporter writes them.
template <typename T>
std::vector<T> accessorValues(const tinygltf::Model& m, int index, int components) {
  const tinygltf::Accessor& a = m.accessors.at(size_t(index));
  const tinygltf::BufferView& view = m.bufferViews.at(size_t(a.bufferView));
  EXPECT_EQ(view.byteStride, 0u);
  const unsigned char* begin = m.buffers.at(size_t(view.buffer)).data.data() + view.byteOffset + a.byteOffset;
  std::vector<T> values(a.count * size_t(components));
  std::memcpy(values.data(), begin, values.size() * sizeof(T));
  return values;
}

float srgbCode(float linear) { return 255.0f * linearToSrgb(std::clamp(linear, 0.0f, 1.0f)); }

// What a viewer shows at UV (u, v): the sRGB texture decoded to linear light, filtered
// bilinearly (texel centres at + 0.5, clamp to edge), encoded back to sRGB code values.
std::array<float, 3> viewerLookup(const tinygltf::Image& image, float u, float v) {
  const float x = u * float(image.width) - 0.5f, y = v * float(image.height) - 0.5f;
  const int i0 = int(std::floor(x)), j0 = int(std::floor(y));
  const float fx = x - float(i0), fy = y - float(j0);
  auto linear = [&](int i, int j, int c) {
    i = std::clamp(i, 0, image.width - 1);
    j = std::clamp(j, 0, image.height - 1);
    return srgbToLinear(float(image.image[(size_t(j) * size_t(image.width) + size_t(i)) * 4 + size_t(c)]) / 255.0f);
  };
  std::array<float, 3> out{};
  for (int c = 0; c < 3; ++c) {
    const float top = linear(i0, j0, c) + fx * (linear(i0 + 1, j0, c) - linear(i0, j0, c));
    const float bottom = linear(i0, j0 + 1, c) + fx * (linear(i0 + 1, j0 + 1, c) - linear(i0, j0 + 1, c));
    out[size_t(c)] = srgbCode(top + fy * (bottom - top));
  }
  return out;
}

// Barycentric points (b1, b2) of a triangle: strictly inside, off the texel grid, or exactly at
// the S × (S + 1) / 2 nodes of its diffuse tile.
std::vector<std::array<float, 2>> insidePoints() {
  std::vector<std::array<float, 2>> points;
  const int n = 7;
  for (int i = 0; i < n; ++i)
    for (int j = 0; i + j < n - 1; ++j) points.push_back({(float(i) + 0.37f) / n, (float(j) + 0.41f) / n});
  return points;
}
std::vector<std::array<float, 2>> nodePoints(uint32_t s) {
  std::vector<std::array<float, 2>> points;
  for (uint32_t i = 0; i < s; ++i)
    for (uint32_t j = 0; i + j < s; ++j) points.push_back({float(i) / float(s - 1), float(j) / float(s - 1)});
  return points;
}

struct Comparison {
  float max_difference = 0;  // sRGB code values
  size_t points = 0;
  std::vector<int> primitive_of_triangle;  // -1: not found in the .glb
};

// Finds each glTF triangle's .lfm triangle by its corner positions (in order) and compares the
// viewer's lookup with the decoder's diffuse layer at `points` of every triangle.
Comparison compare(const LfmFile& file, const tinygltf::Model& m, const std::vector<std::array<float, 2>>& points) {
  std::map<std::array<float, 9>, uint32_t> triangle_at;
  for (uint32_t t = 0; t < file.geometry.triangleCount(); ++t) {
    std::array<float, 9> key{};
    for (size_t c = 0; c < 3; ++c)
      for (size_t k = 0; k < 3; ++k) key[c * 3 + k] = file.geometry.positions[file.geometry.indices[t * 3 + c] * 3 + k];
    triangle_at[key] = t;
  }
  Result<ReferenceDecoder> decoder = ReferenceDecoder::create(file);
  EXPECT_TRUE(decoder.isOk()) << decoder.status().message();
  Comparison result;
  result.primitive_of_triangle.assign(file.geometry.triangleCount(), -1);
  const std::vector<tinygltf::Primitive>& primitives = m.meshes.at(0).primitives;
  for (size_t p = 0; p < primitives.size(); ++p) {
    const tinygltf::Primitive& primitive = primitives[p];
    const std::vector<float> positions = accessorValues<float>(m, primitive.attributes.at("POSITION"), 3);
    const std::vector<uint32_t> indices = accessorValues<uint32_t>(m, primitive.indices, 1);
    const tinygltf::Material& material = m.materials.at(size_t(primitive.material));
    const int texture = material.pbrMetallicRoughness.baseColorTexture.index;
    std::vector<float> uvs;
    if (texture >= 0) uvs = accessorValues<float>(m, primitive.attributes.at("TEXCOORD_0"), 2);
    for (size_t i = 0; i + 2 < indices.size(); i += 3) {
      std::array<float, 9> key{};
      for (size_t c = 0; c < 3; ++c)
        for (size_t k = 0; k < 3; ++k) key[c * 3 + k] = positions[indices[i + c] * 3 + k];
      auto found = triangle_at.find(key);
      if (found == triangle_at.end()) {
        ADD_FAILURE() << "primitive " << p << " has a triangle that is not in the .lfm";
        continue;
      }
      const uint32_t t = found->second;
      EXPECT_EQ(result.primitive_of_triangle[t], -1) << "triangle " << t << " twice";
      result.primitive_of_triangle[t] = int(p);
      for (const auto& [b1, b2] : points) {
        const Rgb expected = decoder.value().evaluateDiffuse(t, b1, b2);
        std::array<float, 3> shown{};
        if (texture >= 0) {
          const tinygltf::Image& image = m.images.at(size_t(m.textures.at(size_t(texture)).source));
          const float b0 = 1.0f - b1 - b2;
          auto uv = [&](size_t axis) {
            return b0 * uvs[indices[i] * 2 + axis] + b1 * uvs[indices[i + 1] * 2 + axis] +
                   b2 * uvs[indices[i + 2] * 2 + axis];
          };
          shown = viewerLookup(image, uv(0), uv(1));
        } else {
          for (int c = 0; c < 3; ++c)
            shown[size_t(c)] = srgbCode(float(material.pbrMetallicRoughness.baseColorFactor[size_t(c)]));
        }
        for (int c = 0; c < 3; ++c)
          result.max_difference =
              std::max(result.max_difference, std::fabs(shown[size_t(c)] - srgbCode(expected[size_t(c)])));
        ++result.points;
      }
    }
  }
  return result;
}

void expectUnlit(const tinygltf::Model& m) {
  EXPECT_NE(std::find(m.extensionsUsed.begin(), m.extensionsUsed.end(), "KHR_materials_unlit"), m.extensionsUsed.end());
  ASSERT_FALSE(m.materials.empty());
  for (const tinygltf::Material& material : m.materials)
    EXPECT_EQ(material.extensions.count("KHR_materials_unlit"), 1u) << material.name;
  for (const tinygltf::Texture& texture : m.textures) {
    const tinygltf::Sampler& sampler = m.samplers.at(size_t(texture.sampler));
    EXPECT_EQ(sampler.magFilter, TINYGLTF_TEXTURE_FILTER_LINEAR);
    EXPECT_EQ(sampler.minFilter, TINYGLTF_TEXTURE_FILTER_LINEAR);  // no mipmaps: they would mix tiles
    EXPECT_EQ(m.images.at(size_t(texture.source)).mimeType, "image/png");
    EXPECT_EQ(m.images.at(size_t(texture.source)).component, 4);
  }
}

// Tolerance: 1 sRGB code value. Each texel is rounded to the nearest 8-bit code (at most half a
// step), and a viewer filters decoded texels in linear light; to first order the filtered value's
// error, re-encoded, stays within the half step of its texels (a texel's linear error shrinks by
// the same factor as the curve's slope when a darker neighbour pulls the mix down), so 1 step
// covers the rounding with margin for float arithmetic, while any wrong texel, offset or tile
// is off by many steps (random texels).
constexpr float kSrgbSteps = 1.0f;

TEST(GltfExport, SampleFileShowsTheDecodersDiffuseLayer) {
  const LfmFile file = makeSampleLfm();  // RGBA8 diffuse atlas, 4-texel tiles: S = 2
  Result<std::vector<uint8_t>> glb = exportDiffuseGlb(file);
  ASSERT_TRUE(glb.isOk()) << glb.status().message();
  const tinygltf::Model m = loadGlb(glb.value());
  expectUnlit(m);
  ASSERT_EQ(m.meshes.size(), 1u);
  EXPECT_EQ(m.meshes[0].primitives.size(), 1u);
  const Comparison c = compare(file, m, insidePoints());
  for (uint32_t t = 0; t < 8; ++t) EXPECT_EQ(c.primitive_of_triangle[t], 0) << t;
  EXPECT_LE(c.max_difference, kSrgbSteps);
  EXPECT_EQ(c.points, 8 * insidePoints().size());
  std::printf("sample (RGBA8): max |glTF - decoder| = %.3f sRGB steps over %zu points\n", c.max_difference, c.points);
}

TEST(GltfExport, TwoBc1AtlasesWithScaleBiasGiveOnePrimitiveEachAndBlackForNoMap) {
  const LfmFile file = sampleWithBc1Diffuse();
  Result<std::vector<uint8_t>> glb = exportDiffuseGlb(file);
  ASSERT_TRUE(glb.isOk()) << glb.status().message();
  const tinygltf::Model m = loadGlb(glb.value());
  expectUnlit(m);
  ASSERT_EQ(m.meshes.at(0).primitives.size(), 3u);  // atlas 3, atlas 4, no map
  EXPECT_EQ(m.images.size(), 2u);
  for (const std::vector<std::array<float, 2>>& points : {insidePoints(), nodePoints(6)}) {
    const Comparison c = compare(file, m, points);
    for (uint32_t t = 0; t < 7; ++t) EXPECT_EQ(c.primitive_of_triangle[t], int(t % 2)) << t;
    EXPECT_EQ(c.primitive_of_triangle[7], 2);
    EXPECT_LE(c.max_difference, kSrgbSteps);
    std::printf("BC1 + scale/bias: max |glTF - decoder| = %.3f sRGB steps over %zu points\n", c.max_difference,
                c.points);
  }
  const tinygltf::Material& black = m.materials.at(size_t(m.meshes[0].primitives[2].material));
  EXPECT_EQ(black.pbrMetallicRoughness.baseColorTexture.index, -1);
  EXPECT_EQ(black.pbrMetallicRoughness.baseColorFactor, (std::vector<double>{0, 0, 0, 1}));
}

// Radiance beyond [0, 1] is clamped per texel before filtering (a PNG holds nothing else), so
// only where the lookup reads one texel — at the tile's nodes — does the clamp commute with the
// filter and the 1-step tolerance hold.
TEST(GltfExport, HalfFloatRadianceIsClampedAtTheNodes) {
  const LfmFile file = sampleWithHalfDiffuse();
  Result<std::vector<uint8_t>> glb = exportDiffuseGlb(file);
  ASSERT_TRUE(glb.isOk()) << glb.status().message();
  const tinygltf::Model m = loadGlb(glb.value());
  const Comparison c = compare(file, m, nodePoints(6));
  EXPECT_LE(c.max_difference, kSrgbSteps);
  std::printf("RGBA16F at nodes: max |glTF - decoder| = %.3f sRGB steps over %zu points\n", c.max_difference, c.points);
  // Texels beyond 1 and below 0 reach the PNG as 255 and 0.
  const std::vector<unsigned char>& texels = m.images.at(0).image;
  EXPECT_NE(std::find(texels.begin(), texels.end(), 255), texels.end());
  EXPECT_NE(std::find(texels.begin(), texels.end(), 0), texels.end());
}

TEST(GltfExport, NormalsComeFromTheVertexFrames) {
  const LfmFile file = makeSampleLfm();
  const tinygltf::Model m = loadGlb(exportDiffuseGlb(file).value());
  const tinygltf::Primitive& p = m.meshes.at(0).primitives.at(0);
  const std::vector<float> normals = accessorValues<float>(m, p.attributes.at("NORMAL"), 3);
  ASSERT_EQ(normals.size(), 8u * 3 * 3);
  for (uint32_t t = 0; t < 8; ++t)
    for (uint32_t c = 0; c < 3; ++c) {
      const Vec3& n = file.frames[file.geometry.indices[t * 3 + c]].normal;
      EXPECT_EQ(normals[(t * 3 + c) * 3], n.x) << t << " " << c;
      EXPECT_EQ(normals[(t * 3 + c) * 3 + 1], n.y) << t << " " << c;
      EXPECT_EQ(normals[(t * 3 + c) * 3 + 2], n.z) << t << " " << c;
    }
}

// q · v · q⁻¹ for a unit quaternion (x, y, z, w); none (empty) is the identity.
std::array<double, 3> rotate(const std::vector<double>& q, const std::array<double, 3>& v) {
  if (q.empty()) return v;
  const std::array<double, 3> u{q[0], q[1], q[2]};
  auto cross = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return std::array<double, 3>{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  };
  const std::array<double, 3> t = cross(u, v), tt = cross(u, t);
  return {v[0] + 2 * (q[3] * t[0] + tt[0]), v[1] + 2 * (q[3] * t[1] + tt[1]), v[2] + 2 * (q[3] * t[2] + tt[2])};
}

// The node turns the capture's up to glTF's +y, whichever axis META records; +z without one.
TEST(GltfExport, TheNodeTurnsTheCapturesUpToGltfUp) {
  for (const char* name : {"+x", "-x", "+y", "-y", "+z", "-z", "", "sideways"}) {
    SCOPED_TRACE(name);
    LfmFile file = makeSampleLfm();
    file.metadata_json = *name ? std::string("{\"capture\": {\"up_axis\": \"") + name + "\"}}" : "";
    const tinygltf::Model m = loadGlb(exportDiffuseGlb(file).value());
    ASSERT_EQ(m.nodes.size(), 1u);
    const std::vector<double>& q = m.nodes[0].rotation;
    const UpAxis up = parseUpAxis(name).value_or(UpAxis{});  // "" and "sideways": +z, as lfmview's orbit
    const std::array<double, 3> turned = rotate(q, upVector(up));
    // Tolerance: the quaternion's √½ components in double; a wrong turn is off by 1 or more.
    EXPECT_NEAR(turned[0], 0, 1e-12);
    EXPECT_NEAR(turned[1], 1, 1e-12);
    EXPECT_NEAR(turned[2], 0, 1e-12);
    if (!q.empty()) {
      EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1, 1e-12);
    }
  }
}

TEST(GltfExport, FileWithoutDiffuseLayerIsUnsupported) {
  LfmFile file = makeSampleLfm();
  file.diffuse.clear();
  Result<std::vector<uint8_t>> glb = exportDiffuseGlb(file);
  ASSERT_FALSE(glb.isOk());
  EXPECT_EQ(glb.status().code(), StatusCode::Unsupported);
  EXPECT_NE(glb.status().message().find("no diffuse layer"), std::string::npos) << glb.status().message();
  file = makeSampleLfm();
  for (TileRef& ref : file.diffuse) ref = TileRef{};
  glb = exportDiffuseGlb(file);
  ASSERT_FALSE(glb.isOk());
  EXPECT_EQ(glb.status().code(), StatusCode::Unsupported);
}

TEST(GltfExport, InvalidModelIsRejectedNotExported) {
  LfmFile file = makeSampleLfm();
  file.diffuse[2].tile = 99;  // beyond the atlas's 8 tiles
  Result<std::vector<uint8_t>> glb = exportDiffuseGlb(file);
  ASSERT_FALSE(glb.isOk());
  EXPECT_EQ(glb.status().code(), StatusCode::InvalidData) << glb.status().message();
}

// The same comparison on a converted file of one's own (docs/lfminfo.md's measurements):
// LFM_EXPORT_TEST_FILE=F.lfm export_tests --gtest_filter=GltfExport.AgreesOnTheFileNamedByTheEnvironment
TEST(GltfExport, AgreesOnTheFileNamedByTheEnvironment) {
  const char* path = std::getenv("LFM_EXPORT_TEST_FILE");
  if (!path) GTEST_SKIP() << "LFM_EXPORT_TEST_FILE is not set";
  Result<LfmFile> file = readLfmFile(path);
  ASSERT_TRUE(file.isOk()) << file.status().message();
  ASSERT_FALSE(file.value().diffuse.empty());
  Result<std::vector<uint8_t>> glb = exportDiffuseGlb(file.value());
  ASSERT_TRUE(glb.isOk()) << glb.status().message();
  const tinygltf::Model m = loadGlb(glb.value());
  expectUnlit(m);
  // The nodes of the first diffuse tile's size (the converter gives every diffuse tile one size).
  const Atlas& first = file.value().atlases.at(file.value().diffuse.at(0).atlas);
  const uint32_t nodes = first.tile_width - 2 * first.gutter;
  for (const std::vector<std::array<float, 2>>& points : {insidePoints(), nodePoints(nodes)}) {
    const Comparison c = compare(file.value(), m, points);
    EXPECT_LE(c.max_difference, kSrgbSteps);
    std::printf("%s: max |glTF - decoder| = %.3f sRGB steps over %zu points\n", path, c.max_difference, c.points);
  }
}

// The done-point: the export opens in Blender. Blender is 87 MB+ of Debian packages and
// not a project dependency, so this runs only where it is installed.
TEST(GltfExport, OpensInBlenderWhenInstalled) {
  if (std::system("command -v blender >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "blender is not on PATH: the Blender import check is skipped (apt-get install blender to run it)";
  const std::filesystem::path folder = testing_files::freshTempFolder();
  const std::string glb_path = (folder / "sample.glb").string();
  Result<std::vector<uint8_t>> glb = exportDiffuseGlb(sampleWithBc1Diffuse());
  ASSERT_TRUE(glb.isOk());
  ASSERT_TRUE(writeFileAtomically(glb_path, glb.value()).isOk());
  // Blender 3.4's importer (Debian 12's) fails on any glTF with its default shading option
  // under numpy 1.24 (np.bool: KhronosGroup/glTF-Blender-IO#1844, fixed in 3.5), so the
  // script picks "SMOOTH" where the option exists; later Blenders have no such option.
  const std::string script =
      "import bpy; bpy.ops.wm.read_factory_settings(use_empty=True); op = bpy.ops.import_scene.gltf; "
      "kw = {'import_shading': 'SMOOTH'} if 'import_shading' in op.get_rna_type().properties.keys() else {}; "
      "r = op(filepath='" +
      glb_path +
      "', **kw); meshes = [o for o in bpy.data.objects if o.type == 'MESH']; "
      "print('LFM_IMPORT', r, len(meshes), sum(len(o.data.polygons) for o in meshes), "
      "sorted(len(m.node_tree.nodes) > 0 for m in bpy.data.materials if m.name.startswith('diffuse atlas')))";
  const std::string log = (folder / "blender.log").string();
  const int status = std::system(
      ("blender -b --factory-startup --python-exit-code 1 --python-expr \"" + script + "\" >" + log + " 2>&1").c_str());
  std::ifstream in(log);
  const std::string output{std::istreambuf_iterator<char>(in), {}};
  EXPECT_EQ(status, 0) << output;
  // One mesh object of 8 triangles; the two atlas materials made it in with their node trees.
  EXPECT_NE(output.find("LFM_IMPORT {'FINISHED'} 1 8 [True, True]"), std::string::npos) << output;
}

}  // namespace
}  // namespace lfm

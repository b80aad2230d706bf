// --export-atlases read back with OpenImageIO (Debian's 2.4: DDS with DXT1 decoded by its own
// squish copy, OpenEXR) and compared with the stored texels; the index against the file's tables.

#include "offline/export/atlas_export.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>

#include "capture_test_files.h"
#include "export_test_files.h"
#include "lfmformat/bc1_decode.h"
#include "lfmformat/half_float.h"
#include "offline/export/dds_bc1.h"

namespace lfm {
namespace {

using nlohmann::json;

// Writes the export's files into a fresh folder; returns it.
std::filesystem::path writeExport(const std::vector<ExportedFile>& files) {
  const std::filesystem::path folder = testing_files::freshTempFolder();
  for (const ExportedFile& f : files) {
    std::ofstream out(folder / f.name, std::ios::binary);
    out.write(reinterpret_cast<const char*>(f.bytes.data()), std::streamsize(f.bytes.size()));
    EXPECT_TRUE(out.good()) << f.name;
  }
  return folder;
}

struct ReadBack {
  OIIO::ImageSpec spec;
  std::vector<uint8_t> pixels;  // in `type`, all channels
};

ReadBack readWithOiio(const std::string& path, OIIO::TypeDesc type) {
  ReadBack r;
  std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path);
  EXPECT_TRUE(in) << path << ": " << OIIO::geterror();
  if (!in) return r;
  r.spec = in->spec();
  r.pixels.resize(size_t(r.spec.width) * size_t(r.spec.height) * size_t(r.spec.nchannels) * type.size());
  EXPECT_TRUE(in->read_image(0, 0, 0, r.spec.nchannels, type, r.pixels.data())) << in->geterror();
  return r;
}

// OIIO's DXT1 decoder (squish) computes the palette's middle entries with truncating division,
// where ours (lfmformat/bc1_decode.h, the Vulkan rule) rounds to nearest; endpoints are exact. So
// texels may differ by 1 code value, never more. Measured on random blocks: see the printout.
constexpr int kBc1CodeValues = 1;

TEST(AtlasExport, EveryAtlasReadsBackAsStored) {
  LfmFile file = export_testing::sampleWithBc1Diffuse();                          // BC1, RGBA8 and RGBA16F atlases
  file.atlases.push_back(export_testing::diffuseAtlas(TexelFormat::Rgba16f, 9));  // random halves
  Result<std::vector<ExportedFile>> files = exportAtlases(file, "sample.lfm");
  ASSERT_TRUE(files.isOk()) << files.status().message();
  ASSERT_EQ(files.value().size(), file.atlases.size() + 1);
  const std::filesystem::path folder = writeExport(files.value());
  for (uint32_t a = 0; a < file.atlases.size(); ++a) {
    const Atlas& atlas = file.atlases[a];
    const std::string path = (folder / atlasFileName(a, atlas.format)).string();
    SCOPED_TRACE(path);
    const size_t texels = size_t(atlas.width) * atlas.height;
    if (atlas.format == TexelFormat::Bc1Rgb) {
      // The blocks behind the header are the stored ones, byte for byte.
      const std::vector<uint8_t>& bytes = files.value()[a].bytes;
      ASSERT_EQ(bytes.size(), kDdsHeaderBytes + atlas.texels.size());
      EXPECT_EQ(std::memcmp(bytes.data() + 84, "DXT1", 4), 0);  // DDS_PIXELFORMAT.dwFourCC
      EXPECT_TRUE(std::equal(atlas.texels.begin(), atlas.texels.end(), bytes.begin() + kDdsHeaderBytes));
      const ReadBack r = readWithOiio(path, OIIO::TypeDesc::UINT8);
      ASSERT_EQ(r.spec.width, int(atlas.width));
      ASSERT_EQ(r.spec.height, int(atlas.height));
      ASSERT_GE(r.spec.nchannels, 3);
      const std::vector<uint8_t> ours = decodeBc1ToRgba8(atlas.texels, atlas.width, atlas.height);
      int worst = 0;
      size_t differing = 0;
      for (size_t i = 0; i < texels; ++i)
        for (size_t c = 0; c < 3; ++c) {  // RGB: BC1_RGB has no alpha (OIIO gives index 3 alpha 0)
          const int d = std::abs(int(r.pixels[i * size_t(r.spec.nchannels) + c]) - int(ours[i * 4 + c]));
          worst = std::max(worst, d);
          differing += d != 0;
        }
      EXPECT_LE(worst, kBc1CodeValues);
      std::printf("%s: OIIO DXT1 vs bc1_decode: max %d code values, %zu of %zu channel values differ\n",
                  atlasFileName(a, atlas.format).c_str(), worst, differing, texels * 3);
    } else if (atlas.format == TexelFormat::Rgba16f) {
      const ReadBack r = readWithOiio(path, OIIO::TypeDesc::HALF);
      EXPECT_EQ(r.spec.format, OIIO::TypeDesc::HALF);  // stored as half, not widened
      ASSERT_EQ(r.spec.nchannels, 4);
      ASSERT_EQ(r.pixels.size(), atlas.texels.size());
      EXPECT_EQ(r.pixels, atlas.texels);  // the halves, bit for bit (both little-endian)
    } else {
      const ReadBack r = readWithOiio(path, OIIO::TypeDesc::FLOAT);
      EXPECT_EQ(r.spec.format, OIIO::TypeDesc::FLOAT);
      ASSERT_EQ(r.spec.nchannels, 4);
      std::vector<float> values(texels * 4);
      std::memcpy(values.data(), r.pixels.data(), r.pixels.size());
      for (size_t i = 0; i < values.size(); ++i) {
        ASSERT_EQ(values[i], float(atlas.texels[i]) / 255.0f) << i;  // exactly what decodeAtlasRgb reads
        ASSERT_EQ(std::lround(values[i] * 255.0f), atlas.texels[i]) << i;
      }
    }
  }
}

TEST(AtlasExport, IndexListsAtlasesAndEveryReference) {
  const LfmFile file = export_testing::sampleWithBc1Diffuse();
  Result<std::vector<ExportedFile>> files = exportAtlases(file, "sample.lfm");
  ASSERT_TRUE(files.isOk());
  const ExportedFile& last = files.value().back();
  ASSERT_EQ(last.name, kAtlasIndexName);
  const json index = json::parse(last.bytes.begin(), last.bytes.end());
  EXPECT_EQ(index["lfm_atlas_index"], 1);
  EXPECT_EQ(index["source"], "sample.lfm");
  ASSERT_EQ(index["atlases"].size(), file.atlases.size());
  for (uint32_t a = 0; a < file.atlases.size(); ++a) {
    const json& e = index["atlases"][a];
    const Atlas& atlas = file.atlases[a];
    EXPECT_EQ(e["file"], files.value()[a].name);
    EXPECT_EQ(e["width"], atlas.width);
    EXPECT_EQ(e["height"], atlas.height);
    EXPECT_EQ(e["tile_width"], atlas.tile_width);
    EXPECT_EQ(e["columns"], atlas.tileColumns());
    EXPECT_EQ(e["tile_count"], atlas.tile_count);
    EXPECT_EQ(e["gutter"], atlas.gutter);
    EXPECT_EQ(e.contains("tile_scale_bias"), !atlas.tile_scale_bias.empty());
    for (size_t t = 0; t < atlas.tile_scale_bias.size(); ++t)
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(e["tile_scale_bias"][t][c].get<float>(), atlas.tile_scale_bias[t].scale[c]);
        EXPECT_EQ(e["tile_scale_bias"][t][3 + c].get<float>(), atlas.tile_scale_bias[t].bias[c]);
      }
  }
  EXPECT_EQ(index["atlases"][1]["format"], "bc1");
  EXPECT_EQ(index["atlases"][0]["usage"], "diffuse");
  auto same = [](const json& j, const TileRef& ref) {
    return ref.isNone() ? j.is_null() : j == json::array({ref.atlas, ref.tile});
  };
  ASSERT_EQ(index["diffuse"].size(), file.geometry.triangleCount());
  for (uint32_t t = 0; t < file.geometry.triangleCount(); ++t)
    EXPECT_TRUE(same(index["diffuse"][t], file.diffuse[t])) << t;
  EXPECT_TRUE(index["diffuse"][7].is_null());
  ASSERT_EQ(index["terms"].size(), file.terms.size());
  for (uint32_t k = 0; k < file.terms.size(); ++k) {
    EXPECT_EQ(index["terms"][k]["surface_resolution"], file.terms[k].surface_resolution);
    EXPECT_EQ(index["terms"][k]["view_scale_bias"][0].get<float>(), file.terms[k].view.scale[0]);
    for (uint32_t t = 0; t < file.geometry.triangleCount(); ++t)
      for (uint32_t c = 0; c < 3; ++c)
        EXPECT_TRUE(same(index["surface"][k][t][c], file.surfaceRef(k, t, c))) << k << " " << t << " " << c;
    for (uint32_t v = 0; v < file.geometry.vertexCount(); ++v)
      EXPECT_TRUE(same(index["view"][k][v], file.viewRef(k, v))) << k << " " << v;
  }
}

// A view mapping the renderer does not evaluate is still a valid file: the index says which it is.
TEST(AtlasExport, IndexCarriesEachTermsViewMapping) {
  LfmFile file = export_testing::sampleWithBc1Diffuse();
  ASSERT_EQ(file.terms.size(), 2u);
  file.terms[1].view_parameterisation = ViewParameterisation::ReflectedAboutNormal;
  file.terms[1].view_projection = ViewProjection::Concentric;
  Result<std::vector<ExportedFile>> files = exportAtlases(file, "sample.lfm");
  ASSERT_TRUE(files.isOk()) << files.status().toString();
  const ExportedFile& last = files.value().back();
  const json index = json::parse(last.bytes.begin(), last.bytes.end());
  EXPECT_EQ(index["terms"][0]["view_parameterisation"], 0);
  EXPECT_EQ(index["terms"][0]["view_projection"], 0);
  EXPECT_EQ(index["terms"][1]["view_parameterisation"], 1);
  EXPECT_EQ(index["terms"][1]["view_projection"], 2);
}

TEST(AtlasExport, FileWithoutAtlasesIsUnsupported) {
  LfmFile file;
  file.geometry = makeSampleLfm().geometry;
  Result<std::vector<ExportedFile>> files = exportAtlases(file, "bare.lfm");
  ASSERT_FALSE(files.isOk());
  EXPECT_EQ(files.status().code(), StatusCode::Unsupported);
  EXPECT_NE(files.status().message().find("no atlases"), std::string::npos) << files.status().message();
}

}  // namespace
}  // namespace lfm

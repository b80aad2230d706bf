#include "offline/convert/convert.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <random>

#include "capture_test_files.h"
#include "convert_test_scenes.h"
#include "lfmformat/validate.h"
#include "offline/convert/convert_report.h"
#include "lfmformat/writer.h"
#include "offline/capture/cameras_nerf.h"
#include "offline/capture/image_error.h"
#include "offline/capture/mesh_loader.h"
#include "offline/decode/reference_decoder.h"
#include "offline/decode/reference_render.h"
#include "offline/fit/resample.h"
#include "offline/fit/vertex_fit_codec.h"
#include "offline/fit/visibility.h"
#include "offline/synth/synth_dataset.h"
#include "offline/synth/synth_scenes.h"

namespace lfm {
namespace {

namespace fs = std::filesystem;
using convert_testing::cameraAt;
using convert_testing::constantView;
using convert_testing::planeGrid;

// A small glossy capture, rendered once per test binary: the brushed-metal torus at 32 × 16
// facets, 48 training views and 4 test views at 64², 4 samples per pixel.
struct SmallCapture {
  TriangleMesh mesh;
  std::vector<CaptureView> train, test;
};

const SmallCapture& smallCapture() {
  static const SmallCapture capture = [] {
    SmallCapture c;
    const fs::path dir = fs::path(::testing::TempDir()) / ("lfm_convert_capture_" + std::to_string(::getpid()));
    SceneDetail detail;
    detail.segments = 32;
    detail.rings = 16;
    SynthDatasetOptions options;
    options.train_views = 48;
    options.test_views = 4;
    options.width = options.height = 64;
    options.samples_per_pixel = 4;
    options.quiet = true;
    Result<SynthDatasetReport> written = writeSynthDatasetForScene(dir.string(), makeTorusScene(detail), options);
    EXPECT_TRUE(written.isOk()) << written.status().toString();
    Result<TriangleMesh> mesh = loadMesh((dir / "mesh.glb").string());
    EXPECT_TRUE(mesh.isOk()) << mesh.status().toString();
    c.mesh = mesh.value();
    for (const char* split : {"train", "test"}) {
      Result<std::vector<CaptureFrame>> frames =
          loadNerfTransforms((dir / (std::string("transforms_") + split + ".json")).string());
      EXPECT_TRUE(frames.isOk()) << frames.status().toString();
      Result<std::vector<CaptureView>> views = loadCaptureViews(frames.value(), {}, nullptr);
      EXPECT_TRUE(views.isOk()) << views.status().toString();
      (std::string(split) == "train" ? c.train : c.test) = views.value();
    }
    fs::remove_all(dir);
    return c;
  }();
  return capture;
}

// Pooled over the foreground pixels of all views, like the converter's report.
double testViewPsnr(const ReferenceDecoder& decoder, const std::vector<CaptureView>& views, uint32_t terms) {
  ImageErrorSums pooled;
  for (const CaptureView& view : views) {
    Result<Image> image = renderReferenceView(decoder, view.camera, terms);
    EXPECT_TRUE(image.isOk()) << image.status().toString();
    pooled += foregroundError(image.value(), view.image).value();
  }
  return psnrDb(pooled);
}

ConvertOptions allTerms(int terms, TermMethod method = TermMethod::Pca) {
  ConvertOptions options;
  options.method = method;
  options.max_terms = terms;
  options.max_error = 0;
  options.min_term_gain = 0;
  options.threads = 2;
  // These tests check the factorisation and the maps as factorised; compression has its own.
  options.compression.vq = options.compression.bc1 = false;
  return options;
}

// The default conversion (VQ+BC1) against the same capture converted without compression:
// what the compression costs in file size and in rendered error on held-out and fitted views.
TEST(Convert, DefaultCompressionIsVqBc1AndCostsLittleRenderedError) {
  const SmallCapture& capture = smallCapture();
  ConvertOptions compressed;
  compressed.threads = 2;
  compressed.compression.compare = true;
  compressed.compression.test_views = &capture.test;
  ConvertReport report;
  Result<LfmFile> file = convertCapture(capture.mesh, capture.train, compressed, &report);
  ASSERT_TRUE(file.isOk()) << file.status().toString();
  for (const Atlas& a : file.value().atlases) {
    EXPECT_EQ(a.format, TexelFormat::Bc1Rgb);
    EXPECT_EQ(a.tile_scale_bias.size(), a.tile_count);
  }
  ASSERT_EQ(report.compression.configs.size(), 4u);
  const CompressionConfig& written = report.compression.configs[0];
  EXPECT_EQ(written.name, "VQ+BC1");
  const CompressionConfig& maps = *std::find_if(report.compression.configs.begin(), report.compression.configs.end(),
                                                [](const CompressionConfig& c) { return c.name == "maps"; });
  std::printf("maps %llu bytes, test PSNR %.2f dB; VQ+BC1 %llu bytes, test PSNR %.2f dB\n",
              (unsigned long long)maps.map_texel_bytes, maps.test_psnr_db, (unsigned long long)written.map_texel_bytes,
              written.test_psnr_db);
  // Measured 3.9× smaller: this 48-view 64² capture leaves noisy maps (matrix PSNR 39 dB at 3
  // terms), which the distortion target keeps many code vectors for. Shrinking less than 3× would
  // mean VQ or BC1 no longer compress.
  EXPECT_LT(written.map_texel_bytes * 3, maps.map_texel_bytes);
  // The bound: at most 1.5 dB of rendered PSNR against ground truth for the compression.
  EXPECT_GE(written.test_psnr_db, maps.test_psnr_db - 1.5);
  EXPECT_EQ(maps.compression_energy, 0.0);  // RGBA16F keeps the fp16 maps exactly

  // The written file decodes to what the report measured: same PSNR from an independent render.
  Result<ReferenceDecoder> decoder = ReferenceDecoder::create(file.value());
  ASSERT_TRUE(decoder.isOk()) << decoder.status().toString();
  EXPECT_NEAR(testViewPsnr(decoder.value(), capture.test, decoder.value().termCount()), written.test_psnr_db, 1e-9);
}

TEST(Convert, ConstantLightFieldDecodesToItsColourEverywhere) {
  // Every photograph is one colour: the light field is that colour at every point and direction,
  // so the diffuse layer (three hat-weighted corner means summed) must give it back exactly and no
  // term is needed.
  const std::array<float, 3> colour = {0.2f, 0.45f, 0.7f};
  std::vector<CaptureView> views;
  for (int i = 0; i < 9; ++i) {
    views.push_back(constantView(cameraAt({-1.5 + 1.5 * (i % 3), -1.5 + 1.5 * (i / 3), 6}, 96), colour));
  }
  ConvertOptions options;
  options.surface_resolution = 4;
  options.view_resolution = 8;
  ConvertReport report;
  Result<LfmFile> file = convertCapture(planeGrid(3), views, options, &report);
  ASSERT_TRUE(file.isOk()) << file.status().toString();
  EXPECT_EQ(report.term_histogram[0], report.vertices);
  EXPECT_TRUE(validateModel(file.value()).isOk());
  Result<ReferenceDecoder> decoder = ReferenceDecoder::create(file.value());
  ASSERT_TRUE(decoder.isOk()) << decoder.status().toString();
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> unit(0, 1);
  for (int i = 0; i < 200; ++i) {
    float b1 = unit(rng), b2 = unit(rng);
    if (b1 + b2 > 1) b1 = 1 - b1, b2 = 1 - b2;
    const uint32_t t = uint32_t(rng() % file.value().geometry.triangleCount());
    const Rgb rgb = decoder.value().evaluate(t, b1, b2, Vec3{unit(rng), unit(rng), 5}, 3);
    // Three float16 corner values, summed and rounded to float16 again: ≤ 4 half-ulps of 0.7.
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(rgb[c], colour[c], 4 * 0.7 / 2048) << "triangle " << t;
  }
}

TEST(Convert, PcaErrorFallsWithTermsAndTestViewsDoNotGetWorse) {
  const SmallCapture& capture = smallCapture();
  ConvertReport report;
  Result<LfmFile> file = convertCapture(capture.mesh, capture.train, allTerms(3), &report);
  ASSERT_TRUE(file.isOk()) << file.status().toString();
  ASSERT_EQ(report.error_curve.size(), 4u);
  for (size_t k = 1; k < report.error_curve.size(); ++k) {
    EXPECT_LE(report.error_curve[k].rms, report.error_curve[k - 1].rms) << "k = " << k;
  }
  // A glossy object: the first term must matter (more than 1 dB over the diffuse layer).
  EXPECT_GT(report.error_curve[1].psnr_db, report.error_curve[0].psnr_db + 1.0);
  // Hemisphere cameras never see the torus's underside.
  EXPECT_LT(report.vertices_without_views, report.vertices / 2);

  Result<ReferenceDecoder> decoder = ReferenceDecoder::create(file.value());
  ASSERT_TRUE(decoder.isOk()) << decoder.status().toString();
  const std::vector<CaptureView> some_train(capture.train.begin(), capture.train.begin() + 6);
  const double train0 = testViewPsnr(decoder.value(), some_train, 0);
  const double train3 = testViewPsnr(decoder.value(), some_train, 3);
  const double test0 = testViewPsnr(decoder.value(), capture.test, 0);
  const double test3 = testViewPsnr(decoder.value(), capture.test, 3);
  std::printf(
      "PSNR diffuse only → 3 terms: matrices %.2f → %.2f dB, training views %.2f → %.2f dB, test views %.2f → %.2f "
      "dB\n",
      report.error_curve[0].psnr_db, report.error_curve[3].psnr_db, train0, train3, test0, test3);
  // The views the maps were fitted to must show the terms' gain (measured +3.5 dB; 1 dB leaves
  // room for noise while a decoder that ignored the terms, or read them in the wrong frame, fails).
  EXPECT_GT(train3, train0 + 1.0);
  // Novel views also carry the resampling error of 48 sparse views on brushed metal, so they gain
  // less, but terms must not make them worse (0.1 dB: the noise of four 64² images).
  EXPECT_GE(test3, test0 - 0.1);
}

// The torus is closed and outward-wound: the file says so, the report counts nothing wrong, and
// the flag agrees with the check of the geometry as stored. With a hole cut into it (a few
// triangles dropped), the same capture converts unflagged and the report says why.
TEST(Convert, ClosedMeshIsFlaggedAndAnOpenOneIsNot) {
  const SmallCapture& capture = smallCapture();
  ConvertOptions options = allTerms(1);
  ConvertReport report;
  Result<LfmFile> file = convertCapture(capture.mesh, capture.train, options, &report);
  ASSERT_TRUE(file.isOk()) << file.status().toString();
  EXPECT_TRUE(file.value().geometry.closed_oriented) << report.closure.reason;
  EXPECT_TRUE(report.closure.closed_oriented);
  EXPECT_EQ(report.closure.boundary_edges + report.closure.misoriented_edges + report.closure.non_manifold_edges, 0u);
  EXPECT_GT(report.closure.signed_volume, 0.0);
  EXPECT_NE(convertReportTable(report, {}).find("mesh is closed and outward-oriented"), std::string::npos);

  TriangleMesh holed = capture.mesh;
  holed.indices.resize(holed.indices.size() - 3 * 4);
  if (!holed.material_of_triangle.empty()) holed.material_of_triangle.resize(holed.triangleCount());
  ConvertReport open_report;
  Result<LfmFile> open = convertCapture(holed, capture.train, options, &open_report);
  ASSERT_TRUE(open.isOk()) << open.status().toString();
  EXPECT_FALSE(open.value().geometry.closed_oriented);
  EXPECT_GT(open_report.closure.boundary_edges, 0u);
  EXPECT_NE(open_report.closure.reason.find("boundary edges"), std::string::npos) << open_report.closure.reason;
  const nlohmann::json j = convertReportJson(open_report, {}, false);
  EXPECT_EQ(j["mesh"]["closed_oriented"], false);
  EXPECT_GT(j["mesh"]["closure"]["boundary_edges"].get<uint64_t>(), 0u);
}

TEST(Convert, DecoderReproducesTheResampledLightFieldWithinTheReportedError) {
  // At a ring triangle's corner node, every other corner's hat is 0, so the decoded radiance in a
  // direction whose XY point is a view-grid node of that vertex is exactly one entry of the
  // vertex's approximated matrix. Compare it with the resampled F there.
  const SmallCapture& capture = smallCapture();
  const ConvertOptions options = allTerms(3);
  ConvertReport report;
  Result<LfmFile> file = convertCapture(capture.mesh, capture.train, options, &report);
  ASSERT_TRUE(file.isOk()) << file.status().toString();
  Result<ReferenceDecoder> decoder = ReferenceDecoder::create(file.value());
  ASSERT_TRUE(decoder.isOk());
  const ConversionMesh mesh = prepareConversionMesh(capture.mesh);
  Geometry as_stored = mesh.geometry;
  as_stored.closed_oriented = file.value().geometry.closed_oriented;  // set after compression
  ASSERT_EQ(as_stored, file.value().geometry);
  VisibilityOptions visibility_options;
  visibility_options.surface_resolution = report.surface_resolution;
  Result<TriangleVisibility> visibility = computeTriangleVisibility(mesh, capture.train, visibility_options);
  ASSERT_TRUE(visibility.isOk());
  ResampleOptions resample_options;
  resample_options.surface_resolution = report.surface_resolution;
  resample_options.view_resolution = options.view_resolution;
  const int s = report.surface_resolution, n = options.view_resolution;
  double energy[2] = {0, 0};  // diffuse only, all terms
  size_t count = 0;
  for (uint32_t v = 0; v < mesh.vertexCount(); v += 7) {
    std::vector<uint32_t> views = usableViews(mesh, visibility.value(), v);
    if (views.size() < 3) continue;
    const ResampledVertex r = resampleVertex(mesh, v, capture.train, views, resample_options);
    std::array<Eigen::MatrixXf, 3> dense;
    for (int c = 0; c < 3; ++c) dense[c] = denseMatrix(r.field.samples[c], r.field.interpolation);
    const VertexFrame& f = mesh.frames[v];
    const float* p = &mesh.geometry.positions[size_t(v) * 3];
    for (uint32_t k = mesh.ring_offsets[v]; k < mesh.ring_offsets[v + 1]; ++k) {
      const RingCorner& corner = mesh.ring[k];
      const float b1 = corner.corner == 1 ? 1.0f : 0.0f, b2 = corner.corner == 2 ? 1.0f : 0.0f;
      const int node = surfaceNodeIndex(corner.corner == 1 ? s - 1 : 0, corner.corner == 2 ? s - 1 : 0, s);
      const int row = int(k - mesh.ring_offsets[v]) * surfaceNodeCount(s) + node;
      for (int b = 0; b < n; b += 3) {
        for (int a = 0; a < n; a += 3) {
          const float x = -1.0f + 2.0f * a / (n - 1), y = -1.0f + 2.0f * b / (n - 1);
          if (x * x + y * y > 0.8f) continue;  // directions well above the horizon only
          const float z = std::sqrt(1 - x * x - y * y);
          const Vec3 d = {x * f.tangent.x + y * f.bitangent.x + z * f.normal.x,
                          x * f.tangent.y + y * f.bitangent.y + z * f.normal.y,
                          x * f.tangent.z + y * f.bitangent.z + z * f.normal.z};
          const Vec3 eye = {p[0] + 10 * d.x, p[1] + 10 * d.y, p[2] + 10 * d.z};
          const Rgb decoded[2] = {decoder.value().evaluate(corner.triangle, b1, b2, eye, 0),
                                  decoder.value().evaluate(corner.triangle, b1, b2, eye, 3)};
          for (int i = 0; i < 2; ++i) {
            for (int c = 0; c < 3; ++c) {
              const double e = decoded[i][c] - dense[c](row, b * n + a);
              energy[i] += e * e;
            }
          }
          count += 3;
        }
      }
    }
  }
  ASSERT_GT(count, 1000u);
  const double rms0 = std::sqrt(energy[0] / count), rms3 = std::sqrt(energy[1] / count);
  std::printf(
      "decoded vs resampled at corner nodes: RMS %.5f diffuse only, %.5f with 3 terms; reported "
      "matrix RMS %.5f and %.5f\n",
      rms0, rms3, report.error_curve[0].rms, report.error_curve[3].rms);
  // Corner rows carry the full radiance (hat 1) where the reported RMS averages over rows whose
  // hat weights shrink towards 0, so their error is larger, about 1.5 to 3 times; terms must
  // remove most of it.
  EXPECT_LT(rms3, 3.0 * report.error_curve[3].rms);
  EXPECT_LT(rms3, 0.6 * rms0);
}

TEST(Convert, SameBytesAtOneAndTwoThreads) {
  const SmallCapture& capture = smallCapture();
  ConvertOptions options = allTerms(2);
  options.compression.vq = options.compression.bc1 = true;  // VQ and BC1 run threads too
  options.threads = 1;
  Result<LfmFile> one = convertCapture(capture.mesh, capture.train, options, nullptr);
  options.threads = 2;
  Result<LfmFile> two = convertCapture(capture.mesh, capture.train, options, nullptr);
  ASSERT_TRUE(one.isOk() && two.isOk());
  Result<std::vector<uint8_t>> a = serializeLfm(one.value());
  Result<std::vector<uint8_t>> b = serializeLfm(two.value());
  ASSERT_TRUE(a.isOk() && b.isOk());
  EXPECT_TRUE(a.value() == b.value());
}

// NMF's factorisation is per vertex and channel (HALS from a seeded start), so the thread count
// must not reach it either; SameBytesAtOneAndTwoThreads covers PCA only.
TEST(Convert, NmfSameBytesAtOneAndTwoThreads) {
  const SmallCapture& capture = smallCapture();
  ConvertOptions options = allTerms(2, TermMethod::Nmf);
  options.threads = 1;
  Result<LfmFile> one = convertCapture(capture.mesh, capture.train, options, nullptr);
  options.threads = 2;
  Result<LfmFile> two = convertCapture(capture.mesh, capture.train, options, nullptr);
  ASSERT_TRUE(one.isOk() && two.isOk());
  EXPECT_TRUE(serializeLfm(one.value()).value() == serializeLfm(two.value()).value());
}

// lfmconvert's default: every allocation of the price search (terms, VQ, BC1/RGBA8 choice) runs
// threads, and the chosen file must not depend on their count.
TEST(Convert, SameBytesAtOneAndTwoThreadsUnderQualityAuto) {
  const SmallCapture& capture = smallCapture();
  ConvertOptions options;
  options.quality_auto = true;
  options.max_terms = 4;
  options.compression.bc1_quality = Bc1Quality::StbDxt;
  options.threads = 1;
  ConvertReport report;
  Result<LfmFile> one = convertCapture(capture.mesh, capture.train, options, &report);
  options.threads = 2;
  Result<LfmFile> two = convertCapture(capture.mesh, capture.train, options, nullptr);
  ASSERT_TRUE(one.isOk() && two.isOk()) << one.status().toString() << two.status().toString();
  EXPECT_GE(report.compression.rate_points.size(), 1u);
  EXPECT_TRUE(serializeLfm(one.value()).value() == serializeLfm(two.value()).value());
}

TEST(Convert, ErrorTargetGivesMatteVerticesFewerTerms) {
  const SmallCapture& capture = smallCapture();
  ConvertOptions options;
  options.max_terms = 3;
  options.threads = 2;
  options.max_error = 0.004;
  ConvertReport report;
  Result<LfmFile> file = convertCapture(capture.mesh, capture.train, options, &report);
  ASSERT_TRUE(file.isOk()) << file.status().toString();
  // The sphere's matte south half needs no term, its mirror-like north half does.
  EXPECT_GT(report.term_histogram[0], 0u);
  EXPECT_GT(report.term_histogram[1] + report.term_histogram[2] + report.term_histogram[3], 0u);
  EXPECT_TRUE(validateModel(file.value()).isOk());
}

TEST(Convert, NmfGivesNonNegativeMapsAndLowerErrorThanDiffuseOnly) {
  const SmallCapture& capture = smallCapture();
  ConvertReport report;
  ConvertOptions options = allTerms(2, TermMethod::Nmf);
  options.compare_methods = true;
  Result<LfmFile> file = convertCapture(capture.mesh, capture.train, options, &report);
  ASSERT_TRUE(file.isOk()) << file.status().toString();
  EXPECT_LT(report.error_curve[2].rms, report.error_curve[0].rms);
  // PCA's K-term error is the optimum for rank-K residuals of the mean-subtracted matrix; NMF
  // adds a non-negativity constraint, so it cannot beat PCA by more than float16 rounding.
  ASSERT_EQ(report.other_method_error_curve.size(), 3u);
  for (int k = 1; k <= 2; ++k) {
    EXPECT_LE(report.other_method_error_curve[k].rms, report.error_curve[k].rms * 1.001) << "k = " << k;
  }
  Result<ReferenceDecoder> decoder = ReferenceDecoder::create(file.value());
  ASSERT_TRUE(decoder.isOk()) << decoder.status().toString();
  // NMF terms are sums of non-negative products: each one's contribution is ≥ 0.
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> unit(0, 1);
  for (int i = 0; i < 300; ++i) {
    float b1 = unit(rng), b2 = unit(rng);
    if (b1 + b2 > 1) b1 = 1 - b1, b2 = 1 - b2;
    const uint32_t t = uint32_t(rng() % file.value().geometry.triangleCount());
    const Rgb term = decoder.value().evaluateTerm(t, b1, b2, Vec3{4 * unit(rng) - 2, 4 * unit(rng) - 2, 5}, 0);
    for (float value : term) EXPECT_GE(value, 0.0f);
  }
}

TEST(Convert, VerticesWithoutViewsAreCountedAndTakeTheirNeighboursColour) {
  // Half of every image is background: the vertices there are never seen.
  std::vector<CaptureView> views;
  for (int i = 0; i < 6; ++i) {
    CaptureView view = constantView(cameraAt({-0.5 + 0.2 * i, 0.3, 6}, 96), {0.5f, 0.5f, 0.5f});
    for (uint32_t y = 0; y < view.image.height; ++y) {
      for (uint32_t x = 0; x < view.image.width / 2; ++x) view.image.pixel(x, y)[3] = 0;
    }
    views.push_back(view);
  }
  ConvertOptions options = allTerms(1);
  options.surface_resolution = 3;
  options.view_resolution = 8;
  ConvertReport report;
  Result<LfmFile> file = convertCapture(planeGrid(6), views, options, &report);
  ASSERT_TRUE(file.isOk()) << file.status().toString();
  EXPECT_GT(report.vertices_without_views, 0u);
  EXPECT_LT(report.vertices_without_views, report.vertices);
  EXPECT_GE(report.vertices_under_three_views, report.vertices_without_views);
  EXPECT_EQ(report.vertices_filled, report.vertices_without_views);  // one connected plane
  EXPECT_TRUE(validateModel(file.value()).isOk());
  // The unseen half takes the seen half's grey instead of black: every point of the plane decodes
  // to it (float16 rounding of hat-weighted sums: a few ulps of 0.5).
  Result<ReferenceDecoder> decoder = ReferenceDecoder::create(file.value());
  ASSERT_TRUE(decoder.isOk());
  for (uint32_t t = 0; t < file.value().geometry.triangleCount(); ++t) {
    const Rgb rgb = decoder.value().evaluate(t, 0.3f, 0.3f, Vec3{0, 0, 6}, 1);
    for (float value : rgb) EXPECT_NEAR(value, 0.5f, 2e-3f) << "triangle " << t;
  }
}

TEST(Convert, NonFinitePixelsAreMaskedNotFitted) {
  Image image;
  image.width = 2, image.height = 2;
  image.rgba = {1, 1, 1, 1, NAN, 0, 0, 1, 0, INFINITY, 0, 1, 0.5f, 0.5f, 0.5f, 1};
  EXPECT_EQ(maskNonFinitePixels(&image), 2u);
  EXPECT_EQ(image.pixel(1, 0)[3], 0.0f);
  EXPECT_EQ(image.pixel(0, 1)[3], 0.0f);
  EXPECT_EQ(image.pixel(1, 1)[3], 1.0f);
}

TEST(Convert, NonFiniteExrPixelsAreMaskedWhenLoading) {
  const fs::path folder = testing_files::freshTempFolder();
  Image image;
  image.width = 4, image.height = 3;
  image.rgba.assign(4 * 3 * 4, 0.5f);
  for (size_t p = 3; p < image.rgba.size(); p += 4) image.rgba[p] = 1.0f;
  image.pixel(2, 1)[1] = NAN;
  image.pixel(0, 2)[0] = INFINITY;
  ASSERT_TRUE(writeExr((folder / "v.exr").string(), image).isOk());
  CaptureFrame frame;
  frame.camera = cameraAt({0, 0, 6}, 4);
  frame.camera.intrinsics.height = 3;
  frame.image_path = (folder / "v.exr").string();
  CaptureLoadStats stats;
  Result<std::vector<CaptureView>> views = loadCaptureViews({frame}, {.threads = 1}, &stats);
  ASSERT_TRUE(views.isOk()) << views.status().toString();
  EXPECT_EQ(stats.non_finite_pixels, 2u);
  EXPECT_EQ(stats.images_with_non_finite, 1u);
  EXPECT_EQ(stats.foreground_pixels, 10u);
  EXPECT_EQ(views.value()[0].image.pixel(2, 1)[3], 0.0f);
}

TEST(Convert, NoSeamsAcrossSharedEdgesOfAConvertedMesh) {
  // Vertex-centred partitioning (§4.1): both triangles of an edge decode the same light field on
  // it. Checked at the midpoint and quarter points of every shared edge, from several eyes.
  const SmallCapture& capture = smallCapture();
  Result<LfmFile> file = convertCapture(capture.mesh, capture.train, allTerms(3), nullptr);
  ASSERT_TRUE(file.isOk()) << file.status().toString();
  Result<ReferenceDecoder> decoder = ReferenceDecoder::create(file.value());
  ASSERT_TRUE(decoder.isOk());
  const Geometry& g = file.value().geometry;
  // Barycentric coordinates (b1, b2) of the point at fraction f from corner a to corner b.
  auto along = [](int a, int b, float f) {
    float w[3] = {0, 0, 0};
    w[a] = 1 - f, w[b] = f;
    return std::array<float, 2>{w[1], w[2]};
  };
  std::map<std::pair<uint32_t, uint32_t>, std::pair<uint32_t, int>> first_side;  // edge → (triangle, corner)
  double worst = 0;
  int edges = 0;
  const Vec3 eyes[3] = {{3, 0.5f, 2}, {-1, 3, 2.5f}, {0.2f, -0.4f, 4}};
  for (uint32_t t = 0; t < g.triangleCount(); ++t) {
    for (int c = 0; c < 3; ++c) {
      const uint32_t a = g.indices[t * 3 + c], b = g.indices[t * 3 + (c + 1) % 3];
      auto [it, inserted] = first_side.emplace(std::minmax(a, b), std::make_pair(t, c));
      if (inserted) continue;
      const auto [t0, c0] = it->second;
      const bool same_direction = g.indices[t0 * 3 + c0] == a;
      ++edges;
      for (float f : {0.25f, 0.5f, 0.75f}) {
        const auto p1 = along(c, (c + 1) % 3, f);
        const auto p0 = along(c0, (c0 + 1) % 3, same_direction ? f : 1 - f);
        for (const Vec3& eye : eyes) {
          const Rgb x = decoder.value().evaluate(t, p1[0], p1[1], eye, 3);
          const Rgb y = decoder.value().evaluate(t0, p0[0], p0[1], eye, 3);
          for (int k = 0; k < 3; ++k) worst = std::max(worst, double(std::abs(x[k] - y[k])));
        }
      }
    }
  }
  std::printf("%d shared edges, largest difference across them %.2e\n", edges, worst);
  EXPECT_GT(edges, 500);
  // Both sides read float16 texels of the same samples; what differs is float rounding in the
  // filter and the view-map coordinates, about one float16 ulp of radiance ~1 (2⁻¹⁰; measured
  // 1e-4). A seam from independent fits would be of the order of the terms' error, ~1e-2.
  EXPECT_LT(worst, 1.0 / 1024);
}

TEST(Convert, RejectsBadOptions) {
  std::vector<CaptureView> views = {constantView(cameraAt({0, 0, 6}), {1, 1, 1})};
  ConvertOptions options;
  options.max_terms = 65;
  EXPECT_EQ(convertCapture(planeGrid(1), views, options, nullptr).status().code(), StatusCode::InvalidArgument);
  options = {};
  options.view_resolution = 1;
  EXPECT_EQ(convertCapture(planeGrid(1), views, options, nullptr).status().code(), StatusCode::InvalidArgument);
  options = {};
  EXPECT_EQ(convertCapture(planeGrid(1), {}, options, nullptr).status().code(), StatusCode::InvalidArgument);
}

// A distributed conversion's shares (VertexFitOptions::share), each fitted apart and gathered
// through the codec, are the single fit bit for bit, NMF alternatives included; each share
// reports progress over its own vertices only.
TEST(Convert, FitSharesGatheredEqualTheWholeFit) {
  const SmallCapture& capture = smallCapture();
  const ConversionMesh mesh = prepareConversionMesh(capture.mesh);
  VisibilityOptions visibility_options;
  visibility_options.surface_resolution = 4;
  Result<TriangleVisibility> visibility = computeTriangleVisibility(mesh, capture.train, visibility_options);
  ASSERT_TRUE(visibility.isOk()) << visibility.status().toString();
  VertexFitOptions options;
  options.method = TermMethod::Nmf;
  options.surface_resolution = 4;
  options.view_resolution = 8;
  options.keep_alternatives = true;
  options.threads = 2;
  const std::vector<VertexFit> whole = fitVertices(mesh, capture.train, visibility.value(), options, {}, nullptr);
  std::vector<VertexFit> gathered(whole.size());
  size_t progress_total = 0;
  for (uint32_t share = 0; share < 3; ++share) {
    options.share = share;
    options.shares = 3;
    const auto progress = [&](size_t, size_t total) { progress_total = std::max(progress_total, total); };
    const std::vector<VertexFit> part = fitVertices(mesh, capture.train, visibility.value(), options, progress, nullptr);
    const Status decoded = decodeVertexFits(encodeVertexFits(part, share, 3), &gathered);
    ASSERT_TRUE(decoded.isOk()) << decoded.toString();
  }
  EXPECT_LE(progress_total, (whole.size() + 2) / 3);
  size_t with_alternatives = 0;
  for (size_t v = 0; v < whole.size(); ++v) {
    EXPECT_EQ(whole[v].terms, gathered[v].terms) << v;
    EXPECT_EQ(whole[v].base, gathered[v].base) << v;
    EXPECT_EQ(whole[v].u, gathered[v].u) << v;
    EXPECT_EQ(whole[v].v, gathered[v].v) << v;
    EXPECT_EQ(whole[v].energy, gathered[v].energy) << v;
    EXPECT_EQ(whole[v].alternatives.size(), gathered[v].alternatives.size()) << v;
    with_alternatives += whole[v].alternatives.empty() ? 0 : 1;
  }
  EXPECT_GT(with_alternatives, 0u);  // the NMF path was exercised
}

}  // namespace
}  // namespace lfm

// The benchmark's JSON/CSV schema and its derived numbers (layer costs, per-fetch ratio).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/bench_output.h"

namespace lfm::app {
namespace {

BenchmarkRow row(uint32_t terms, const std::string& mode, double ms, double covered, double layer_pixels) {
  BenchmarkRow r;
  r.terms = terms;
  r.mode = mode;
  r.format = "bc1";
  r.frames = 5;
  r.frame_ms_median = ms;
  r.frame_ms_p10 = ms - 0.5;
  r.frame_ms_p90 = ms + 0.5;
  r.fps = 1000 / ms;
  r.covered_pixels = covered;
  r.layer_pixels = layer_pixels;
  r.gpu_bytes = 4096;
  r.buffer_bytes = 1024;
  r.psnr_db = 30 + terms;
  r.ape = 2.5 - terms * 0.5;
  return r;
}

BenchmarkReport sampleReport() {
  BenchmarkReport report;
  report.device_name = "llvmpipe";
  report.device_driver = "llvmpipe Mesa";
  report.device_type = "CPU";
  report.width = 128;
  report.height = 96;
  report.file = "scene.lfm";
  report.file_bytes = 12345;
  report.term_count = 2;
  report.frames = 5;
  report.baseline_ms = 1.0;
  report.reference = "transforms_test.json";
  // Diffuse: 3 ms − 1 ms baseline over 1000 px = 0.002 ms per fetch. Term 1: 1.2 ms over
  // 6 × 500 fetches = 0.0004 ms per fetch → ratio 0.2. Term 2: 4.8 ms over 6 × 400 → 0.002 → 1.
  report.rows = {row(0, "multipass", 3.0, 1000, 1000), row(1, "multipass", 4.2, 1000, 500),
                 row(2, "multipass", 9.0, 1000, 400), row(0, "fused", 5.0, 1000, 1000)};
  report.rows[2].psnr_db = std::numeric_limits<double>::infinity();
  return report;
}

TEST(BenchOutput, LayerCostsAndPerFetchRatio) {
  BenchmarkReport report = sampleReport();
  computeLayerCosts(&report);
  EXPECT_NEAR(report.rows[0].layer_ms, 2.0, 1e-12);
  EXPECT_TRUE(std::isnan(report.rows[0].per_fetch_ratio));  // the diffuse pass is the unit
  EXPECT_NEAR(report.rows[1].layer_ms, 1.2, 1e-12);
  EXPECT_NEAR(report.rows[1].per_fetch_ratio, 0.2, 1e-12);
  EXPECT_NEAR(report.rows[2].per_fetch_ratio, 1.0, 1e-12);
  EXPECT_NEAR(report.rows[3].layer_ms, 4.0, 1e-12);  // each mode against the same baseline
}

TEST(BenchOutput, JsonSchema) {
  BenchmarkReport report = sampleReport();
  computeLayerCosts(&report);
  const nlohmann::json json = nlohmann::json::parse(formatJson(report));
  EXPECT_EQ(json["device"]["name"], "llvmpipe");
  EXPECT_EQ(json["device"]["driver"], "llvmpipe Mesa");
  EXPECT_EQ(json["device"]["type"], "CPU");
  EXPECT_EQ(json["resolution"]["width"], 128);
  EXPECT_EQ(json["resolution"]["height"], 96);
  EXPECT_EQ(json["file_bytes"], 12345);
  EXPECT_DOUBLE_EQ(json["baseline_ms"].get<double>(), 1.0);
  ASSERT_EQ(json["rows"].size(), 4u);
  for (const auto& r : json["rows"]) {
    for (const char* key : {"terms", "mode", "format", "fps", "frame_ms_median", "frame_ms_p10", "frame_ms_p90",
                            "gpu_bytes", "psnr_db", "ape", "per_fetch_ratio", "covered_pixels", "buffer_bytes"}) {
      EXPECT_TRUE(r.contains(key)) << key;
    }
  }
  EXPECT_EQ(json["rows"][1]["terms"], 1);
  EXPECT_EQ(json["rows"][1]["mode"], "multipass");
  EXPECT_EQ(json["rows"][1]["format"], "bc1");
  EXPECT_DOUBLE_EQ(json["rows"][1]["frame_ms_median"].get<double>(), 4.2);
  EXPECT_DOUBLE_EQ(json["rows"][1]["psnr_db"].get<double>(), 31);
  EXPECT_EQ(json["rows"][1]["gpu_bytes"], 4096);
  EXPECT_NEAR(json["rows"][1]["per_fetch_ratio"].get<double>(), 0.2, 1e-12);
  // JSON cannot hold NaN or infinity: null, with the infinite PSNR flagged.
  EXPECT_TRUE(json["rows"][0]["per_fetch_ratio"].is_null());
  EXPECT_TRUE(json["rows"][0]["gpu_ms_median"].is_null());
  EXPECT_TRUE(json["rows"][2]["psnr_db"].is_null());
  EXPECT_EQ(json["rows"][2]["psnr_infinite"], true);
  EXPECT_FALSE(json["rows"][1].contains("psnr_infinite"));
  EXPECT_EQ(json["reference"]["path"], "transforms_test.json");
}

TEST(BenchOutput, CsvHasTheSameRowsAndColumns) {
  BenchmarkReport report = sampleReport();
  computeLayerCosts(&report);
  std::istringstream csv(formatCsv(report));
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("terms,mode,format,", 0), 0u) << header;
  const size_t columns = std::count(header.begin(), header.end(), ',') + 1;
  std::vector<std::string> lines;
  while (std::getline(csv, line)) lines.push_back(line);
  ASSERT_EQ(lines.size(), report.rows.size());
  for (const std::string& l : lines) EXPECT_EQ(size_t(std::count(l.begin(), l.end(), ',') + 1), columns) << l;
  EXPECT_EQ(lines[1].rfind("1,multipass,bc1,5,", 0), 0u) << lines[1];
  EXPECT_NE(lines[2].find(",inf,"), std::string::npos) << "infinite PSNR: " << lines[2];
}

// Rows without culling are a series of their own: their layer costs come from their own rows, and
// every output says which rows they are; per-pass GPU times appear in all three outputs.
TEST(BenchOutput, CullingRowsAndPassTimesInEveryOutput) {
  BenchmarkReport report = sampleReport();
  report.rows.resize(2);  // multipass 0 and 1 terms, culling on
  for (int i = 0; i < 2; ++i) {
    BenchmarkRow off = report.rows[size_t(i)];
    off.culling = false;
    off.frame_ms_median *= 2;
    report.rows.push_back(off);
  }
  report.rows[1].gpu_ms_per_pass = {{"diffuse", 1.5}, {"term1", 2.25}, {"resolve", 0.5}};
  report.rows[1].draws = 7.5;
  report.rows[1].cpu_ms_median = 12.25;
  report.pass_frames = 3;
  computeLayerCosts(&report);
  EXPECT_NEAR(report.rows[1].layer_ms, 4.2 - 3.0, 1e-12);
  EXPECT_NEAR(report.rows[3].layer_ms, 8.4 - 6.0, 1e-12) << "against the row without culling";

  const nlohmann::json json = nlohmann::json::parse(formatJson(report));
  EXPECT_EQ(json["rows"][1]["culling"], true);
  EXPECT_EQ(json["rows"][3]["culling"], false);
  EXPECT_EQ(json["pass_frames"], 3);
  ASSERT_EQ(json["rows"][1]["gpu_ms_per_pass"].size(), 3u);
  EXPECT_EQ(json["rows"][1]["gpu_ms_per_pass"][1]["pass"], "term1");
  EXPECT_DOUBLE_EQ(json["rows"][1]["gpu_ms_per_pass"][1]["ms"].get<double>(), 2.25);
  EXPECT_TRUE(json["rows"][0]["gpu_ms_per_pass"].empty());
  EXPECT_DOUBLE_EQ(json["rows"][1]["draws"].get<double>(), 7.5);
  EXPECT_DOUBLE_EQ(json["rows"][1]["cpu_ms_median"].get<double>(), 12.25);

  std::istringstream csv(formatCsv(report));
  std::string header, line;
  std::getline(csv, header);
  EXPECT_NE(header.find(",culling,segments_drawn,chunks_culled,gpu_ms_per_pass,draws,cpu_ms_median"), std::string::npos) << header;
  std::vector<std::string> lines;
  while (std::getline(csv, line)) lines.push_back(line);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_NE(lines[1].find(",on,0,0,diffuse=1.5;term1=2.25;resolve=0.5,7.5,12.25"), std::string::npos) << lines[1];
  EXPECT_NE(lines[3].find(",off,0,0,"), std::string::npos) << lines[3];

  const std::string table = formatTable(report);
  EXPECT_NE(table.find("multipass/bc1 1 terms: diffuse 1.500 term1 2.250 resolve 0.500; sum 4.250"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("per-fetch cost ratio multipass/bc1/nocull"), std::string::npos) << table;
}

// Term LOD rows: their own series for layer costs (not compared with LOD-off rows), and the
// term_lod, mean_terms_drawn, segments_reduced and psnr_vs_full_db columns in every output;
// psnr_vs_full_db null (empty in CSV) for LOD-off rows, flagged when infinite.
TEST(BenchOutput, TermLodRowsInEveryOutput) {
  BenchmarkReport report = sampleReport();
  report.rows.resize(2);  // multipass 0 and 1 terms, LOD off
  report.rows[1].mean_terms_drawn = 1;
  for (int i = 0; i < 2; ++i) {
    BenchmarkRow on = report.rows[size_t(i)];
    on.term_lod = true;
    on.frame_ms_median *= 0.5;
    on.mean_terms_drawn = 0.25 * i;
    on.segments_reduced = 3;
    on.psnr_vs_full_db = i == 0 ? INFINITY : 47.5;
    report.rows.push_back(on);
  }
  computeLayerCosts(&report);
  EXPECT_NEAR(report.rows[3].layer_ms, 2.1 - 1.5, 1e-12) << "against the LOD row with one term fewer";

  const nlohmann::json json = nlohmann::json::parse(formatJson(report));
  EXPECT_EQ(json["rows"][1]["term_lod"], false);
  EXPECT_TRUE(json["rows"][1]["psnr_vs_full_db"].is_null());
  EXPECT_FALSE(json["rows"][1].contains("psnr_vs_full_infinite"));
  EXPECT_EQ(json["rows"][3]["term_lod"], true);
  EXPECT_DOUBLE_EQ(json["rows"][3]["mean_terms_drawn"].get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(json["rows"][3]["segments_reduced"].get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(json["rows"][3]["psnr_vs_full_db"].get<double>(), 47.5);
  EXPECT_TRUE(json["rows"][2]["psnr_vs_full_db"].is_null());
  EXPECT_EQ(json["rows"][2]["psnr_vs_full_infinite"], true);

  std::istringstream csv(formatCsv(report));
  std::string header, line;
  std::getline(csv, header);
  EXPECT_NE(header.find(",term_lod,mean_terms_drawn,segments_reduced,psnr_vs_full_db"), std::string::npos) << header;
  std::vector<std::string> lines;
  while (std::getline(csv, line)) lines.push_back(line);
  ASSERT_EQ(lines.size(), 4u);
  // Then the back-face columns (backface on, back_faces_culled 0: these rows leave them default).
  EXPECT_TRUE(lines[1].ends_with(",off,1,0,,on,0")) << lines[1];
  EXPECT_TRUE(lines[2].ends_with(",on,0,3,inf,on,0")) << lines[2];
  EXPECT_TRUE(lines[3].ends_with(",on,0.25,3,47.5,on,0")) << lines[3];

  const std::string table = formatTable(report);
  EXPECT_NE(table.find("per-fetch cost ratio multipass/bc1/lod"), std::string::npos) << table;
  EXPECT_NE(table.find("psnr_full"), std::string::npos) << table;
  EXPECT_NE(table.find("47.50"), std::string::npos) << table;
}

// --backface on,off rows: their own series (layer costs against their own 0-term row), and the
// fields in every output.
TEST(BenchOutput, BackfaceRowsInEveryOutput) {
  BenchmarkReport report = sampleReport();
  report.rows.resize(2);  // multipass 0 and 1 terms, back faces culled
  for (BenchmarkRow& row : report.rows) row.back_faces_culled = 1;
  for (int i = 0; i < 2; ++i) {
    BenchmarkRow off = report.rows[size_t(i)];
    off.backface = false;
    off.back_faces_culled = 0;
    off.frame_ms_median *= 2;
    report.rows.push_back(off);
  }
  computeLayerCosts(&report);
  EXPECT_NEAR(report.rows[3].layer_ms, 8.4 - 6.0, 1e-12) << "against the row without back-face culling";

  const nlohmann::json json = nlohmann::json::parse(formatJson(report));
  EXPECT_EQ(json["rows"][1]["backface"], true);
  EXPECT_EQ(json["rows"][1]["back_faces_culled"], 1.0);
  EXPECT_EQ(json["rows"][3]["backface"], false);
  EXPECT_EQ(json["rows"][3]["back_faces_culled"], 0.0);

  std::istringstream csv(formatCsv(report));
  std::string header, line;
  std::getline(csv, header);
  EXPECT_NE(header.find(",psnr_vs_full_db,backface,back_faces_culled"), std::string::npos) << header;
  std::vector<std::string> lines;
  while (std::getline(csv, line)) lines.push_back(line);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[1].substr(lines[1].size() - 5), ",on,1") << lines[1];
  EXPECT_EQ(lines[3].substr(lines[3].size() - 6), ",off,0") << lines[3];

  const std::string table = formatTable(report);
  EXPECT_NE(table.find("multipass/bc1/nobf"), std::string::npos) << table;
}

TEST(BenchOutput, TableHasALinePerRow) {
  BenchmarkReport report = sampleReport();
  report.notes.push_back("fused skipped: because");
  computeLayerCosts(&report);
  const std::string table = formatTable(report);
  EXPECT_NE(table.find("llvmpipe"), std::string::npos);
  EXPECT_NE(table.find("note: fused skipped: because"), std::string::npos);
  size_t data_lines = 0;
  std::istringstream lines(table);
  for (std::string line; std::getline(lines, line);) data_lines += line.rfind("bc1 ", 0) == 0;
  EXPECT_EQ(data_lines, report.rows.size());
}

// A run a failure ended: the rows there are, marked in every output; a whole run is marked complete.
TEST(BenchOutput, IncompleteRunIsMarkedInJsonCsvAndTable) {
  BenchmarkReport report = sampleReport();
  computeLayerCosts(&report);
  const nlohmann::json whole = nlohmann::json::parse(formatJson(report));
  EXPECT_EQ(whole["complete"], true);
  EXPECT_TRUE(whole["error"].is_null());
  EXPECT_EQ(formatCsv(report).find('#'), std::string::npos) << "a complete CSV has no comment line";

  report.complete = false;
  report.error = "Timeout: the GPU did not finish\na submission";  // a newline must not break the CSV
  const nlohmann::json json = nlohmann::json::parse(formatJson(report));
  EXPECT_EQ(json["complete"], false);
  EXPECT_EQ(json["error"], report.error);
  EXPECT_EQ(json["rows"].size(), report.rows.size());
  std::istringstream csv(formatCsv(report));
  std::vector<std::string> lines;
  for (std::string line; std::getline(csv, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), report.rows.size() + 2);  // header, rows, the comment
  EXPECT_EQ(lines.back(), "# incomplete: Timeout: the GPU did not finish a submission");
  EXPECT_NE(formatTable(report).find("INCOMPLETE: the run ended after 4 rows: Timeout"), std::string::npos);
}

// Which pixels the error is over: "foreground" while some reference pixel is background, "all"
// when none is (references without alpha), nothing without references.
TEST(BenchOutput, PsnrPixelsSaysWhatTheErrorIsOver) {
  BenchmarkReport report = sampleReport();
  report.reference_pixels = 3 * 96 * 96;
  report.reference_foreground_pixels = 5000;
  EXPECT_STREQ(psnrPixels(report), "foreground");
  EXPECT_EQ(nlohmann::json::parse(formatJson(report))["psnr_pixels"], "foreground");
  EXPECT_NE(formatTable(report).find("5000 foreground pixels"), std::string::npos);
  report.reference_foreground_pixels = report.reference_pixels;
  report.reference_views_without_alpha = 3;
  EXPECT_STREQ(psnrPixels(report), "all");
  const nlohmann::json json = nlohmann::json::parse(formatJson(report));
  EXPECT_EQ(json["psnr_pixels"], "all");
  EXPECT_EQ(json["reference"]["views_without_alpha"], 3);
  EXPECT_NE(formatTable(report).find("pixels, background included"), std::string::npos);
  report.reference.clear();
  EXPECT_STREQ(psnrPixels(report), "");
  EXPECT_TRUE(nlohmann::json::parse(formatJson(report))["psnr_pixels"].is_null());
}

}  // namespace
}  // namespace lfm::app

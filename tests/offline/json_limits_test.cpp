// Hostile JSON: nesting is bounded before parsing (nlohmann's printing recurses per level), error
// messages quote values only as short excerpts, and both tools that read user JSON use it.
#include "offline/capture/json_limits.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "lfmformat/sample_file.h"
#include "lfmformat/writer.h"
#include "offline/capture/cameras_nerf.h"
#include "offline/tools/lfminfo_report.h"

namespace lfm {
namespace {

namespace fs = std::filesystem;

TEST(JsonLimits, DepthSkipsBracketsInStringsAndEscapes) {
  EXPECT_EQ(jsonNestingDepth("42"), 0);
  EXPECT_EQ(jsonNestingDepth(R"({"a": [1, {"b": []}]})"), 4);
  EXPECT_EQ(jsonNestingDepth(R"(["[[[[", "\"[[[", "\\"])"), 1);  // brackets inside strings do not count
  EXPECT_EQ(jsonNestingDepth("]]]][[]"), 2);  // unmatched closers are ignored: the parser reports them
  EXPECT_EQ(jsonNestingDepth(std::string(1000, '['), 10), 11);  // stops counting past the limit
}

TEST(JsonLimits, DeepNestingIsRejectedBeforeParsing) {
  const std::string deep = std::string(100'000, '[') + std::string(100'000, ']');
  Result<nlohmann::json> parsed = parseBoundedJson(deep, "x.json");
  ASSERT_FALSE(parsed.isOk());
  EXPECT_EQ(parsed.status().code(), StatusCode::InvalidData);
  EXPECT_NE(parsed.status().message().find("x.json: nested deeper than 64 levels"), std::string::npos);
  const std::string at_limit = std::string(kMaxJsonDepth, '[') + std::string(kMaxJsonDepth, ']');
  EXPECT_TRUE(parseBoundedJson(at_limit, "x.json").isOk());
  EXPECT_FALSE(parseBoundedJson("{not json", "x.json").isOk());
}

TEST(JsonLimits, ExcerptsAreShort) {
  EXPECT_EQ(jsonExcerpt(nlohmann::json("abc")), "\"abc\"");
  const std::string excerpt = jsonExcerpt(nlohmann::json(std::string(1'000'000, 'x')));
  EXPECT_EQ(excerpt.size(), 63u);  // 60 characters and "..."
  EXPECT_EQ(excerpt.substr(60), "...");
}

class HostileJsonFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::path(::testing::TempDir()) / ("lfm_json_limits_" + std::to_string(::getpid()));
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }
  fs::path folder_;
};

TEST_F(HostileJsonFiles, TransformsFieldNestedDeeplyIsAnErrorNotACrash) {
  // Each field a reader quotes in its error message, as 100,000 nested arrays.
  for (const char* field : {"file_path", "camera_model", "fl_x"}) {
    const std::string path = (folder_ / "transforms.json").string();
    std::ofstream(path) << R"({"fl_x": 10, "frames": [{")" << field << R"(": )" << std::string(100'000, '[')
                        << std::string(100'000, ']') << "}]}";
    Result<std::vector<CaptureFrame>> frames = loadNerfTransforms(path);
    ASSERT_FALSE(frames.isOk()) << field;
    EXPECT_NE(frames.status().message().find("nested deeper than"), std::string::npos) << frames.status().message();
  }
}

TEST_F(HostileJsonFiles, LfminfoRejectsADeeplyNestedMetaChunk) {
  // The checksums are right (the writer computes them): only the contents are hostile.
  LfmFile file = makeSampleLfm();
  file.metadata_json = R"({"a": )" + std::string(200'000, '[') + std::string(200'000, ']') + "}";
  const std::string path = (folder_ / "deep_meta.lfm").string();
  ASSERT_TRUE(writeLfmFile(path, file).isOk());
  std::ostringstream out, err;
  InfoOptions options;
  options.validate = true;
  EXPECT_EQ(runLfmInfo(path, options, out, err), 3);
  EXPECT_NE(err.str().find("chunk META: nested deeper than 64 levels"), std::string::npos) << err.str();
}

}  // namespace
}  // namespace lfm

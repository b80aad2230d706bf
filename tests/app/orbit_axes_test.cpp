// --up: the axis the option names, or (auto) the one the file's META records, else +z.
#include "app/orbit_axes.h"

#include <gtest/gtest.h>

namespace lfm::app {
namespace {

LfmFile withMeta(const std::string& meta) {
  LfmFile file;
  file.metadata_json = meta;
  return file;
}

TEST(OrbitAxes, AutoReadsTheFilesUpAxisElsePlusZ) {
  const UpChoice recorded = chooseUpAxis("auto", withMeta(R"({"capture": {"up_axis": "-y"}})"));
  EXPECT_EQ(recorded.axis, (UpAxis{1, -1}));
  EXPECT_NE(recorded.source.find("META"), std::string::npos) << recorded.source;
  // Files without it (converted before it was written, or without META) keep +z.
  for (const char* meta : {"", R"({"provenance": {}})", R"({"capture": {}})", R"({"capture": 3})"}) {
    const UpChoice none = chooseUpAxis("auto", withMeta(meta));
    EXPECT_EQ(none.axis, UpAxis{}) << meta;
    EXPECT_NE(none.source.find("records no capture up axis"), std::string::npos) << none.source;
  }
  // A value that is no axis, or META that is not JSON or nests too deep: +z, and the source says so
  // for the value (a reader never needs META to render).
  const UpChoice bad = chooseUpAxis("auto", withMeta(R"({"capture": {"up_axis": "sideways"}})"));
  EXPECT_EQ(bad.axis, UpAxis{});
  EXPECT_NE(bad.source.find("\"sideways\" is not an axis name"), std::string::npos) << bad.source;
  EXPECT_EQ(chooseUpAxis("auto", withMeta("{not json")).axis, UpAxis{});
  EXPECT_EQ(chooseUpAxis("auto", withMeta(std::string(100000, '[') + std::string(100000, ']'))).axis, UpAxis{});
}

TEST(OrbitAxes, TheOptionWinsOverTheFile) {
  const LfmFile file = withMeta(R"({"capture": {"up_axis": "-y"}})");
  for (const std::string& name : upOptionNames()) {
    if (name == "auto") continue;
    const UpChoice given = chooseUpAxis(name, file);
    EXPECT_EQ(given.axis, parseUpAxis(name).value()) << name;
    EXPECT_EQ(given.source, "--up");
  }
}

}  // namespace
}  // namespace lfm::app

// GEOM's flags (1.2): closed_oriented round-trips, is absent from 1.0 and 1.1 files, unknown bits
// are refused unless the file is newer, and a flag the mesh does not bear out is refused by the
// writer and by the reader (whose check lfminfo --validate runs).

#include <gtest/gtest.h>

#include "lfm_test_files.h"
#include "lfmformat/byte_cursor.h"
#include "lfmformat/geometry_codec.h"
#include "lfmformat/layout.h"
#include "lfmformat/reader.h"

namespace {

namespace L = lfm::layout;

// The sample's octahedron (closed, counter-clockwise from outside) with the flag set.
lfm::LfmFile closedModel() {
  lfm::LfmFile f = lfm::test::minimalLfm();
  f.geometry.closed_oriented = true;
  return f;
}

// The octahedron less one triangle: a hole.
lfm::LfmFile openModel() {
  lfm::LfmFile f = lfm::test::minimalLfm();
  f.geometry.indices.resize(f.geometry.indices.size() - 3);
  return f;
}

uint32_t geometryFlags(const std::vector<uint8_t>& bytes) {
  return lfm::loadU32(&bytes[lfm::test::rawChunk(bytes, L::kTagGeometry).offset + L::kGeometryOffFlags]);
}

void setGeometryFlags(std::vector<uint8_t>& bytes, uint32_t flags) {
  lfm::test::patchU32(bytes, lfm::test::rawChunk(bytes, L::kTagGeometry).offset + L::kGeometryOffFlags, flags);
  lfm::test::resealChecksums(bytes);
}

TEST(GeometryFlags, ClosedOrientedRoundTripsAsBitZero) {
  const lfm::LfmFile model = closedModel();
  const std::vector<uint8_t> bytes = lfm::test::bytesOf(model);
  EXPECT_EQ(lfm::readDirectory(bytes).value().minor_version, 2);
  EXPECT_EQ(geometryFlags(bytes), L::kGeometryFlagClosedOriented);
  lfm::Result<lfm::LfmFile> back = lfm::readLfm(bytes);
  ASSERT_TRUE(back.isOk()) << back.status().toString();
  EXPECT_TRUE(back.value().geometry.closed_oriented);
  EXPECT_TRUE(back.value() == model);
  EXPECT_EQ(lfm::test::bytesOf(back.value()), bytes);

  lfm::LfmFile unflagged = model;
  unflagged.geometry.closed_oriented = false;
  EXPECT_EQ(geometryFlags(lfm::test::bytesOf(unflagged)), 0u);
}

// Quantised positions keep the flag through storedGeometry's fixed point.
TEST(GeometryFlags, QuantisedGeometryKeepsTheFlag) {
  lfm::LfmFile model = closedModel();
  model.geometry.position_quantization_bits = 12;
  lfm::Result<lfm::Geometry> stored = lfm::storedGeometry(model.geometry);
  ASSERT_TRUE(stored.isOk()) << stored.status().toString();
  EXPECT_TRUE(stored.value().closed_oriented);
  model.geometry = stored.value();
  lfm::Result<lfm::LfmFile> back = lfm::readLfm(lfm::test::bytesOf(model));
  ASSERT_TRUE(back.isOk()) << back.status().toString();
  EXPECT_TRUE(back.value() == model);
}

// 1.0 and 1.1 have no flags: the writer leaves the field zero and the flag is lost, as it must be
// for their readers, which reject a non-zero reserved field.
TEST(GeometryFlags, OlderFilesWriteZeroAndReadUnflagged) {
  lfm::WriteOptions legacy;
  legacy.legacy_1_0 = true;
  lfm::WriteOptions minor_1;
  minor_1.minor_version_override = 1;
  for (const lfm::WriteOptions& options : {legacy, minor_1}) {
    const std::vector<uint8_t> bytes = lfm::test::bytesOf(closedModel(), options);
    EXPECT_EQ(geometryFlags(bytes), 0u);
    lfm::Result<lfm::LfmFile> back = lfm::readLfm(bytes);
    ASSERT_TRUE(back.isOk()) << back.status().toString();
    EXPECT_FALSE(back.value().geometry.closed_oriented);
  }
}

TEST(GeometryFlags, FlagInA11FileIsRejected) {
  for (bool legacy : {true, false}) {
    lfm::WriteOptions options;
    options.legacy_1_0 = legacy;
    options.minor_version_override = legacy ? 0 : 1;
    std::vector<uint8_t> bytes = lfm::test::bytesOf(closedModel(), options);
    setGeometryFlags(bytes, L::kGeometryFlagClosedOriented);
    lfm::Result<lfm::LfmFile> back = lfm::readLfm(bytes);
    ASSERT_FALSE(back.isOk());
    EXPECT_NE(back.status().message().find("reserved before version 1.2"), std::string::npos)
        << back.status().message();
  }
}

TEST(GeometryFlags, UnknownBitsAreRejectedUnlessTheFileIsNewer) {
  for (uint32_t bit = 1; bit < 32; ++bit) {
    std::vector<uint8_t> bytes = lfm::test::bytesOf(closedModel());
    setGeometryFlags(bytes, L::kGeometryFlagClosedOriented | 1u << bit);
    lfm::Result<lfm::LfmFile> back = lfm::readLfm(bytes);
    ASSERT_FALSE(back.isOk()) << "bit " << bit;
    EXPECT_EQ(back.status().code(), lfm::StatusCode::InvalidData);
    EXPECT_NE(back.status().message().find("GEOM at offset"), std::string::npos) << back.status().message();
    EXPECT_NE(back.status().message().find("flags"), std::string::npos) << back.status().message();

    // A 1.3 file may give the bit a meaning; this reader keeps what it knows (bit 0).
    lfm::WriteOptions newer;
    newer.minor_version_override = L::kMinorVersion + 1;
    std::vector<uint8_t> future = lfm::test::bytesOf(closedModel(), newer);
    setGeometryFlags(future, L::kGeometryFlagClosedOriented | 1u << bit);
    lfm::Result<lfm::LfmFile> read = lfm::readLfm(future);
    ASSERT_TRUE(read.isOk()) << "bit " << bit << ": " << read.status().toString();
    EXPECT_TRUE(read.value().geometry.closed_oriented);
  }
}

// A lying flag would make a renderer drop visible faces: neither writer nor reader lets it by.
TEST(GeometryFlags, FlagTheMeshDoesNotBearOutIsRejected) {
  lfm::LfmFile lying = openModel();
  lying.geometry.closed_oriented = true;
  lfm::Result<std::vector<uint8_t>> written = lfm::serializeLfm(lying);
  ASSERT_FALSE(written.isOk());
  EXPECT_NE(written.status().message().find("closed_oriented"), std::string::npos) << written.status().message();

  std::vector<uint8_t> bytes = lfm::test::bytesOf(openModel());
  setGeometryFlags(bytes, L::kGeometryFlagClosedOriented);
  lfm::Result<lfm::LfmFile> back = lfm::readLfm(bytes);
  ASSERT_FALSE(back.isOk());
  const std::string& message = back.status().message();
  EXPECT_NE(message.find("GEOM at offset"), std::string::npos) << message;
  EXPECT_NE(message.find("closed_oriented"), std::string::npos) << message;
  EXPECT_NE(message.find("boundary edges"), std::string::npos) << message;

  // Inside out: every edge pairs up, only the winding is wrong.
  lfm::LfmFile inverted = lfm::test::minimalLfm();
  for (size_t t = 0; t < inverted.geometry.indices.size(); t += 3)
    std::swap(inverted.geometry.indices[t + 1], inverted.geometry.indices[t + 2]);
  std::vector<uint8_t> inverted_bytes = lfm::test::bytesOf(inverted);
  setGeometryFlags(inverted_bytes, L::kGeometryFlagClosedOriented);
  lfm::Result<lfm::LfmFile> inverted_back = lfm::readLfm(inverted_bytes);
  ASSERT_FALSE(inverted_back.isOk());
  EXPECT_NE(inverted_back.status().message().find("inside out"), std::string::npos) << inverted_back.status().message();
}

}  // namespace

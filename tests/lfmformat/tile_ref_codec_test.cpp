// DIFC/SRFC/VRFC (lfmformat/tile_ref_codec.h): references round-trip at every plane width, and
// the decoder refuses every way a table can be malformed — counts, sizes, the zstd frame, the
// canonical widths, padding bits and the "no map" sentinel.

#include "lfmformat/tile_ref_codec.h"

#include <gtest/gtest.h>

#include <random>

#include "lfmformat/layout.h"
#include "lfmformat/zstd_frame.h"

namespace {

using lfm::TileRef;

const lfm::TileRefTableShape kSref{"term_count", "triangle_count", 3, "SRFC"};

lfm::Status decode(const std::vector<uint8_t>& body, uint32_t terms, uint32_t triangles, std::vector<TileRef>* out) {
  lfm::ByteReader in(body, 0, "SRFC");
  return lfm::decodeTileRefTableCompact(in, {}, kSref, terms, triangles, out);
}

std::vector<uint8_t> encode(uint32_t terms, uint32_t triangles, const std::vector<TileRef>& refs) {
  lfm::ByteWriter w;
  lfm::encodeTileRefTableCompact(terms, triangles, refs, w);
  return w.buffer();
}

// A body with the given header fields around a zstd frame of `planes`.
std::vector<uint8_t> handMade(uint32_t terms, uint32_t triangles, uint32_t atlas_bits, uint32_t tile_bits,
                              const std::vector<uint8_t>& planes) {
  const std::vector<uint8_t> z = lfm::zstdCompress(planes);
  lfm::ByteWriter w;
  w.u32(terms);
  w.u32(triangles);
  w.u32(lfm::layout::kTileRefEncodingBytePlanes);
  w.u32(atlas_bits | tile_bits << 8);
  w.u64(planes.size());
  w.u64(z.size());
  w.bytes(z);
  return w.buffer();
}

TEST(TileRefCodec, RoundTripsAtEveryWidth) {
  std::mt19937 rng(3);
  for (uint32_t atlases : {1u, 2u, 3u, 200u, 65536u}) {
    for (uint32_t tiles : {1u, 2u, 255u, 256u, 4097u, 1u << 28}) {
      const uint32_t terms = 2, triangles = 37;
      std::vector<TileRef> refs(terms * triangles * 3);
      for (TileRef& r : refs)
        if (rng() % 5) r = {uint32_t(rng() % atlases), uint32_t(rng() % tiles)};
      refs[0] = {atlases - 1, tiles - 1};  // the largest values, so the widths are exercised
      std::vector<TileRef> back;
      lfm::Status s = decode(encode(terms, triangles, refs), terms, triangles, &back);
      ASSERT_TRUE(s.isOk()) << atlases << " " << tiles << ": " << s.toString();
      EXPECT_TRUE(back == refs) << atlases << " " << tiles;
    }
  }
  // All "no map": two empty planes.
  std::vector<TileRef> none(6), back;
  const std::vector<uint8_t> body = encode(1, 2, none);
  EXPECT_EQ(body[12], 0);
  EXPECT_EQ(body[13], 0);
  ASSERT_TRUE(decode(body, 1, 2, &back).isOk());
  EXPECT_TRUE(back == none);
}

TEST(TileRefCodec, CountsOtherThanTheTrustedOnesAreRefusedBeforeAllocating) {
  const std::vector<uint8_t> body = encode(1, 2, std::vector<TileRef>(6, TileRef{0, 1}));
  std::vector<TileRef> out;
  EXPECT_FALSE(decode(body, 1, 3, &out).isOk());
  EXPECT_FALSE(decode(body, 2, 2, &out).isOk());
  EXPECT_TRUE(out.empty());
}

TEST(TileRefCodec, MalformedTablesAreRefused) {
  std::vector<TileRef> out;
  // 6 references, atlas codes 1 (1 bit), tile codes 1 (1 bit): one byte plane each.
  const std::vector<uint8_t> good = handMade(1, 2, 1, 1, {1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1});
  ASSERT_TRUE(decode(good, 1, 2, &out).isOk());
  struct Case {
    const char* what;
    std::vector<uint8_t> body;
  } cases[] = {
      {"wider atlas plane than needed", handMade(1, 2, 2, 1, {1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1})},
      {"wider tile plane than needed", handMade(1, 2, 1, 9, {1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0, 0, 0, 0, 0})},
      {"value wider than its plane", handMade(1, 2, 1, 1, {1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 3})},
      {"no-map with a tile code", handMade(1, 2, 1, 1, {0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1})},
      {"atlas_bits over 17", handMade(1, 2, 18, 1, std::vector<uint8_t>(24, 0))},
      {"tile_bits over 28", handMade(1, 2, 1, 29, std::vector<uint8_t>(30, 0))},
      {"packed_size off by one", handMade(1, 2, 1, 1, std::vector<uint8_t>(13, 1))},
  };
  for (const Case& c : cases) {
    out.clear();
    EXPECT_FALSE(decode(c.body, 1, 2, &out).isOk()) << c.what;
  }
  // The frame declares a content size other than packed_size.
  std::vector<uint8_t> lying = handMade(1, 2, 1, 1, std::vector<uint8_t>(13, 1));
  lying[16] = 12;  // packed_size 12 (right for the counts), frame content 13
  EXPECT_FALSE(decode(lying, 1, 2, &out).isOk());
  // Trailing bytes after the frame, with compressed_size covering them or not.
  std::vector<uint8_t> trailing = good;
  trailing.push_back(0);
  EXPECT_FALSE(decode(trailing, 1, 2, &out).isOk());
  trailing[24] += 1;
  EXPECT_FALSE(decode(trailing, 1, 2, &out).isOk());
  // A frame cut short.
  std::vector<uint8_t> cut(good.begin(), good.end() - 1);
  cut[24] -= 1;
  EXPECT_FALSE(decode(cut, 1, 2, &out).isOk());
  // Unknown encoding, reserved parameter bytes.
  std::vector<uint8_t> encoding = good;
  encoding[8] = 2;
  EXPECT_FALSE(decode(encoding, 1, 2, &out).isOk());
  std::vector<uint8_t> reserved = good;
  reserved[15] = 1;
  EXPECT_FALSE(decode(reserved, 1, 2, &out).isOk());
}

// A frame without a declared content size (streaming zstd) is refused: the size must be known
// before decompressing.
TEST(TileRefCodec, FrameWithoutContentSizeIsRefused) {
  std::vector<uint8_t> body = handMade(1, 2, 1, 1, std::vector<uint8_t>(12, 1));
  // Hand-made frame: magic, descriptor 0x00 (no content size, window descriptor follows),
  // window 0x00, one last raw block of 12 bytes (header 1 | 12 << 3).
  std::vector<uint8_t> frame = {0x28, 0xB5, 0x2F, 0xFD, 0x00, 0x00, 0x61, 0x00, 0x00};
  frame.insert(frame.end(), 12, 1);
  body.resize(32);
  lfm::storeU64(&body[24], frame.size());
  body.insert(body.end(), frame.begin(), frame.end());
  std::vector<TileRef> out;
  lfm::Status s = decode(body, 1, 2, &out);
  ASSERT_FALSE(s.isOk());
  EXPECT_NE(s.message().find("content size"), std::string::npos) << s.message();
}

}  // namespace

#include "offline/export/dds_bc1.h"

namespace lfm {
namespace {

// DDS_HEADER.dwFlags: CAPS | HEIGHT | WIDTH | PIXELFORMAT | LINEARSIZE (compressed data).
constexpr uint32_t kHeaderFlags = 0x1 | 0x2 | 0x4 | 0x1000 | 0x80000;
constexpr uint32_t kPixelFormatFourCc = 0x4;  // DDS_PIXELFORMAT.dwFlags: DDPF_FOURCC
constexpr uint32_t kCapsTexture = 0x1000;     // DDS_HEADER.dwCaps: DDSCAPS_TEXTURE

void putU32(std::vector<uint8_t>* out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out->push_back(uint8_t(v >> (8 * i)));
}

}  // namespace

std::vector<uint8_t> encodeDdsBc1(const Atlas& atlas) {
  std::vector<uint8_t> out;
  out.reserve(kDdsHeaderBytes + atlas.texels.size());
  out.insert(out.end(), {'D', 'D', 'S', ' '});
  putU32(&out, 124);  // dwSize
  putU32(&out, kHeaderFlags);
  putU32(&out, atlas.height);
  putU32(&out, atlas.width);
  putU32(&out, uint32_t(atlas.texels.size()));   // dwPitchOrLinearSize: bytes of the top level
  putU32(&out, 0);                               // dwDepth
  putU32(&out, 1);                               // dwMipMapCount
  for (int i = 0; i < 11; ++i) putU32(&out, 0);  // dwReserved1
  putU32(&out, 32);                              // DDS_PIXELFORMAT.dwSize
  putU32(&out, kPixelFormatFourCc);
  out.insert(out.end(), {'D', 'X', 'T', '1'});
  for (int i = 0; i < 5; ++i) putU32(&out, 0);  // bit count and the four masks: unused with FourCC
  putU32(&out, kCapsTexture);
  for (int i = 0; i < 4; ++i) putU32(&out, 0);  // dwCaps2, dwCaps3, dwCaps4, dwReserved2
  out.insert(out.end(), atlas.texels.begin(), atlas.texels.end());
  return out;
}

}  // namespace lfm

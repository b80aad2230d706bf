#include "lfmformat/zstd_frame.h"

#include <zstd.h>

#include <new>

namespace lfm {

std::vector<uint8_t> zstdCompress(std::span<const uint8_t> bytes) {
  std::vector<uint8_t> out(ZSTD_compressBound(bytes.size()));
  ZSTD_CCtx* cctx = ZSTD_createCCtx();
  ZSTD_CCtx_setParameter(cctx, ZSTD_c_compressionLevel, kZstdLevel);
  ZSTD_CCtx_setParameter(cctx, ZSTD_c_contentSizeFlag, 1);
  ZSTD_CCtx_setParameter(cctx, ZSTD_c_checksumFlag, 0);  // the chunk CRC covers it
  const size_t n = ZSTD_compress2(cctx, out.data(), out.size(), bytes.data(), bytes.size());
  ZSTD_freeCCtx(cctx);
  // Compressing into a buffer of ZSTD_compressBound bytes cannot fail but for allocation.
  if (ZSTD_isError(n)) throw std::bad_alloc();
  out.resize(n);
  return out;
}

Status zstdDecompressExact(ByteReader& in, const char* field, uint64_t compressed_size, uint64_t expected_size,
                           std::vector<uint8_t>* out) {
  const uint64_t at = in.position();
  std::span<const uint8_t> frame;
  LFM_RETURN_IF_ERROR(in.readBytes(field, compressed_size, &frame));
  auto fail = [&](const std::string& what) {
    ByteReader where = in;
    (void)where.seek(field, at);
    return where.error(field, what);
  };
  const unsigned long long declared = ZSTD_getFrameContentSize(frame.data(), frame.size());
  if (declared == ZSTD_CONTENTSIZE_ERROR) return fail("is not a zstd frame");
  if (declared == ZSTD_CONTENTSIZE_UNKNOWN) return fail("zstd frame does not declare its content size");
  if (declared != expected_size)
    return fail("zstd frame declares " + std::to_string(declared) + " bytes, the counts imply " +
                std::to_string(expected_size));
  const size_t frame_size = ZSTD_findFrameCompressedSize(frame.data(), frame.size());
  if (ZSTD_isError(frame_size) || frame_size != frame.size())
    return fail("the zstd frame does not end where the chunk does (one frame, no trailing bytes)");
  out->resize(expected_size);
  ZSTD_DCtx* dctx = ZSTD_createDCtx();
  if (!dctx) return {StatusCode::Internal, "zstd: cannot create a decompression context"};
  // A hostile frame may ask for a huge window to make the decoder allocate: the content is at
  // most expected_size bytes, so a window larger than that (or than 2^27) is refused.
  ZSTD_DCtx_setParameter(dctx, ZSTD_d_windowLogMax, 27);
  const size_t n = ZSTD_decompressDCtx(dctx, out->data(), out->size(), frame.data(), frame.size());
  ZSTD_freeDCtx(dctx);
  if (ZSTD_isError(n)) return fail(std::string("zstd: ") + ZSTD_getErrorName(n));
  if (n != expected_size)
    return fail("zstd frame decompressed to " + std::to_string(n) + " bytes, expected " +
                std::to_string(expected_size));
  return Status::ok();
}

}  // namespace lfm

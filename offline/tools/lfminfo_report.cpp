#include "offline/tools/lfminfo_report.h"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <ostream>

#include "lfmformat/chunk_describe.h"
#include "lfmformat/cli/exit_codes.h"
#include "lfmformat/reader.h"
#include "offline/capture/json_limits.h"

namespace lfm {
namespace {

using nlohmann::json;

std::string hex32(uint32_t v) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "0x%08x", v);
  return buffer;
}

// readDirectory has checked that every chunk lies inside the file.
std::string encodingOf(std::span<const uint8_t> file, const ChunkEntry& e) {
  return describeChunkEncoding(e.type, file.subspan(e.offset, e.size));
}

json chunkTable(std::span<const uint8_t> file, const FileDirectory& dir) {
  json chunks = json::array();
  for (const ChunkEntry& e : dir.chunks)
    chunks.push_back({{"type", e.typeName()},
                      {"required", e.required()},
                      {"offset", e.offset},
                      {"size", e.size},
                      {"crc32", hex32(e.crc32)},
                      {"encoding", encodingOf(file, e)}});
  return chunks;
}

json modelSummary(const LfmFile& f) {
  uint64_t texel_bytes = 0;
  for (const Atlas& a : f.atlases) texel_bytes += a.texels.size();
  return {{"vertices", f.geometry.vertexCount()},
          {"triangles", f.geometry.triangleCount()},
          {"terms", f.terms.size()},
          {"segments", f.segments.size()},
          {"atlases", f.atlases.size()},
          {"atlas_texel_bytes", texel_bytes},
          {"has_diffuse", !f.diffuse.empty()},
          {"closed_oriented", f.geometry.closed_oriented}};
}

void printText(const std::string& path, std::span<const uint8_t> file, const FileDirectory& dir, const json& meta,
               std::ostream& out) {
  out << path << ": .lfm " << dir.major_version << "." << dir.minor_version << ", " << dir.file_size << " bytes, "
      << dir.chunks.size() << " chunks\n";
  char line[160];
  std::snprintf(line, sizeof line, "  %-4s %-6s %-9s %12s %12s  %-10s  %s\n", "#", "type", "flags", "offset", "size",
                "crc32", "encoding");
  out << line;
  for (size_t i = 0; i < dir.chunks.size(); ++i) {
    const ChunkEntry& e = dir.chunks[i];
    std::snprintf(line, sizeof line, "  %-4zu %-6s %-9s %12llu %12llu  %-10s  %s\n", i, e.typeName().c_str(),
                  e.required() ? "required" : "optional", static_cast<unsigned long long>(e.offset),
                  static_cast<unsigned long long>(e.size), hex32(e.crc32).c_str(), encodingOf(file, e).c_str());
    out << line;
  }
  if (!meta.is_null()) out << "metadata:\n" << meta.dump(2) << "\n";
}

}  // namespace

int runLfmInfo(const std::string& path, const InfoOptions& options, std::ostream& out, std::ostream& err) {
  Result<std::vector<uint8_t>> bytes = readFileBytes(path);
  if (!bytes.isOk()) {
    err << "lfminfo: " << bytes.status().message() << "\n";
    return exitCodeFor(bytes.status());
  }
  Result<FileDirectory> dir = readDirectory(bytes.value());
  if (!dir.isOk()) {
    err << "lfminfo: " << path << ": " << dir.status().message() << "\n";
    return exitCodeFor(dir.status());
  }
  json meta;
  Result<std::string> meta_text = readMetadataJson(bytes.value(), dir.value());
  Status failure = meta_text.isOk() ? Status::ok() : meta_text.status();
  if (meta_text.isOk() && !meta_text.value().empty()) {
    // Bounded nesting: a META of 200,000 nested '[' passes every checksum, and printing it recurses.
    Result<json> parsed = parseBoundedJson(meta_text.value(), "chunk META");
    if (parsed.isOk())
      meta = std::move(parsed).value();
    else
      failure = parsed.status();
  }
  json summary;
  if (options.validate && failure.isOk()) {
    Result<LfmFile> model = readLfm(bytes.value());
    if (model.isOk())
      summary = modelSummary(model.value());
    else
      failure = model.status();
  }
  if (options.json) {
    json report = {{"file", path},
                   {"version", {{"major", dir.value().major_version}, {"minor", dir.value().minor_version}}},
                   {"bytes", dir.value().file_size},
                   {"chunks", chunkTable(bytes.value(), dir.value())},
                   {"metadata", meta}};
    if (options.validate) {
      report["valid"] = failure.isOk();
      if (failure.isOk())
        report["summary"] = summary;
      else
        report["error"] = failure.message();
    }
    out << report.dump(2) << "\n";
  } else {
    printText(path, bytes.value(), dir.value(), meta, out);
    if (options.validate && failure.isOk()) out << "valid: " << summary.dump() << "\n";
  }
  if (!failure.isOk()) {
    err << "lfminfo: " << path << ": invalid: " << failure.message() << "\n";
    return exitCodeFor(failure);
  }
  return kExitOk;
}

}  // namespace lfm

#include "offline/export/atlas_export.h"

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "lfmformat/half_float.h"
#include "lfmformat/validate.h"
#include "offline/capture/image.h"
#include "offline/export/dds_bc1.h"

namespace lfm {
namespace {

using nlohmann::json;

const char* usageName(AtlasUsage usage) {
  switch (usage) {
    case AtlasUsage::Diffuse: return "diffuse";
    case AtlasUsage::Surface: return "surface";
    case AtlasUsage::View: return "view";
  }
  return "unknown";
}

const char* formatName(TexelFormat format) {
  switch (format) {
    case TexelFormat::Bc1Rgb: return "bc1";
    case TexelFormat::Rgba8: return "rgba8";
    case TexelFormat::Rgba16f: return "rgba16f";
  }
  return "unknown";
}

// The four stored channels of every texel as floats: halves exactly, bytes / 255.
Image storedRgba(const Atlas& atlas) {
  Image image;
  image.width = atlas.width;
  image.height = atlas.height;
  image.rgba.resize(size_t(atlas.width) * atlas.height * 4);
  for (size_t i = 0; i < image.rgba.size(); ++i) {
    if (atlas.format == TexelFormat::Rgba16f)
      image.rgba[i] = halfToFloat(uint16_t(atlas.texels[i * 2] | (atlas.texels[i * 2 + 1] << 8)));
    else
      image.rgba[i] = float(atlas.texels[i]) / 255.0f;
  }
  return image;
}

Result<std::vector<uint8_t>> encodeAtlas(const Atlas& atlas, const std::string& name) {
  if (atlas.format == TexelFormat::Bc1Rgb) return encodeDdsBc1(atlas);
  return encodeExrBytes(name, storedRgba(atlas),
                        atlas.format == TexelFormat::Rgba16f ? ExrPixelType::Half : ExrPixelType::Float);
}

// The double whose shortest decimal form is the float's ("0.1", not "0.10000000149011612"):
// a third of the index's size, and a reader that parses it to float gets the stored value back.
double shortest(float value) {
  char text[32];
  const std::to_chars_result end = std::to_chars(text, text + sizeof text, value);
  return std::strtod(std::string(text, end.ptr).c_str(), nullptr);
}

// Scale RGB then bias RGB, as ATLS and TERM store them.
json scaleBias(const ScaleBias& sb) {
  json values = json::array();
  for (float v : {sb.scale[0], sb.scale[1], sb.scale[2], sb.bias[0], sb.bias[1], sb.bias[2]})
    values.push_back(shortest(v));
  return values;
}

json reference(const TileRef& ref) { return ref.isNone() ? json(nullptr) : json::array({ref.atlas, ref.tile}); }

json atlasEntry(const Atlas& a, uint32_t id) {
  json entry = {{"file", atlasFileName(id, a.format)},
                {"usage", usageName(a.usage)},
                {"format", formatName(a.format)},
                {"width", a.width},
                {"height", a.height},
                {"tile_width", a.tile_width},
                {"tile_height", a.tile_height},
                {"columns", a.tileColumns()},
                {"tile_count", a.tile_count},
                {"gutter", a.gutter}};
  if (!a.tile_scale_bias.empty()) {
    json per_tile = json::array();
    for (const ScaleBias& sb : a.tile_scale_bias) per_tile.push_back(scaleBias(sb));
    entry["tile_scale_bias"] = std::move(per_tile);
  }
  return entry;
}

// The view mapping as TERM stores it, so that a tool reading the maps from the export knows
// how to look its view maps up (only 0/0 renders here, but the export holds any valid file).
json termEntry(const TermRecord& t) {
  return {{"method", t.method == TermMethod::Pca ? "pca" : "nmf"},
          {"view_parameterisation", uint32_t(t.view_parameterisation)},
          {"view_projection", uint32_t(t.view_projection)},
          {"surface_resolution", t.surface_resolution},
          {"view_resolution", t.view_resolution},
          {"surface_scale_bias", scaleBias(t.surface)},
          {"view_scale_bias", scaleBias(t.view)}};
}

json buildIndex(const LfmFile& file, const std::string& source) {
  const uint32_t triangles = file.geometry.triangleCount(), vertices = file.geometry.vertexCount();
  json index = {{"lfm_atlas_index", 1}, {"source", source},         {"triangles", triangles},
                {"vertices", vertices}, {"atlases", json::array()}, {"terms", json::array()}};
  for (uint32_t a = 0; a < file.atlases.size(); ++a) index["atlases"].push_back(atlasEntry(file.atlases[a], a));
  for (const TermRecord& t : file.terms) index["terms"].push_back(termEntry(t));
  if (!file.diffuse.empty()) {
    json diffuse = json::array();
    for (const TileRef& ref : file.diffuse) diffuse.push_back(reference(ref));
    index["diffuse"] = std::move(diffuse);
  }
  if (!file.terms.empty()) {
    json surface = json::array(), view = json::array();
    for (uint32_t k = 0; k < file.terms.size(); ++k) {
      json per_triangle = json::array(), per_vertex = json::array();
      for (uint32_t t = 0; t < triangles; ++t)
        per_triangle.push_back(json::array({reference(file.surfaceRef(k, t, 0)), reference(file.surfaceRef(k, t, 1)),
                                            reference(file.surfaceRef(k, t, 2))}));
      for (uint32_t v = 0; v < vertices; ++v) per_vertex.push_back(reference(file.viewRef(k, v)));
      surface.push_back(std::move(per_triangle));
      view.push_back(std::move(per_vertex));
    }
    index["surface"] = std::move(surface);
    index["view"] = std::move(view);
  }
  return index;
}

}  // namespace

std::string atlasFileName(uint32_t id, TexelFormat format) {
  char name[32];
  std::snprintf(name, sizeof name, "atlas-%03u.%s", id, format == TexelFormat::Bc1Rgb ? "dds" : "exr");
  return name;
}

Result<std::vector<ExportedFile>> exportAtlases(const LfmFile& file, const std::string& source) {
  LFM_RETURN_IF_ERROR(validateModel(file));
  if (file.atlases.empty()) return Status(StatusCode::Unsupported, "has no atlases (no ATLS chunk) to export");
  std::vector<ExportedFile> files;
  for (uint32_t a = 0; a < file.atlases.size(); ++a) {
    const std::string name = atlasFileName(a, file.atlases[a].format);
    LFM_ASSIGN_OR_RETURN(std::vector<uint8_t> bytes, encodeAtlas(file.atlases[a], name));
    files.push_back({name, std::move(bytes)});
  }
  const std::string text = buildIndex(file, source).dump() + "\n";
  files.push_back({kAtlasIndexName, std::vector<uint8_t>(text.begin(), text.end())});
  return files;
}

}  // namespace lfm

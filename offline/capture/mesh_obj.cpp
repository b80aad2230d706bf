#include "offline/capture/mesh_obj.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "offline/capture/mesh_cleanup.h"
#include "offline/capture/mesh_file.h"

namespace lfm {
namespace {

constexpr int64_t kAbsent = -1;

struct ObjCorner {
  int64_t position = kAbsent, texcoord = kAbsent, normal = kAbsent;  // 0-based
  bool operator==(const ObjCorner&) const = default;
};
struct ObjCornerHash {
  size_t operator()(const ObjCorner& c) const {
    return size_t((uint64_t(c.position) * 0x9E3779B97F4A7C15ull) ^ (uint64_t(c.texcoord) * 0xC2B2AE3D27D4EB4Full) ^
                  (uint64_t(c.normal) * 0x165667B19E3779F9ull));
  }
};

struct ObjFace {
  size_t first_corner;
  uint32_t corner_count;
  uint32_t line;
  int32_t material;  // -1: before any usemtl
};

struct ObjFile {
  std::vector<float> positions, texcoords, normals;  // as in the file: ×3, ×2, ×3
  std::vector<ObjCorner> corners;
  std::vector<ObjFace> faces;
  std::vector<MeshMaterial> materials;  // one per usemtl name, in first-use order
  std::unordered_map<std::string, int32_t> material_ids;
  std::vector<std::string> mtllibs;
  int32_t current_material = -1;
};

struct LineContext {
  const std::string& path;
  uint32_t line;
  Status error(const std::string& message) const {
    return invalidData(path + ":" + std::to_string(line) + ": " + message);
  }
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

// Splits off the next whitespace-separated token; empty at the end of the line.
std::string_view nextToken(std::string_view* rest) {
  *rest = trim(*rest);
  size_t end = 0;
  while (end < rest->size() && (*rest)[end] != ' ' && (*rest)[end] != '\t') ++end;
  std::string_view token = rest->substr(0, end);
  rest->remove_prefix(end);
  return token;
}

std::string_view withoutPlus(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);  // from_chars takes no '+'
  return token;
}

// False for a token that is not a number or is too large for a float (floatOverflows tells which).
// One too small for a float reads as its nearest float, 0 or subnormal, as strtof gives it.
bool parseFloat(std::string_view token, float* out) {
  token = withoutPlus(token);
  const char* last = token.data() + token.size();
  const auto [end, ec] = std::from_chars(token.data(), last, *out);
  if (end != last) return false;
  if (ec == std::errc()) return true;
  long double wide = 0;  // its range tells an underflow from an overflow
  const auto [wide_end, wide_ec] = std::from_chars(token.data(), last, wide);
  if (wide_ec != std::errc() || !(std::abs(wide) < std::numeric_limits<float>::min())) return false;
  *out = float(wide);
  return true;
}

// A number whose magnitude no float holds ("1e+39").
bool floatOverflows(std::string_view token) {
  token = withoutPlus(token);
  float unused = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), unused);
  return ec == std::errc::result_out_of_range && end == token.data() + token.size();
}

// Reads between min_count and max_count numbers; missing optional ones keep out's values.
Status parseFloats(const LineContext& ctx, std::string_view rest, const char* record, int min_count, int max_count,
                   float* out) {
  for (int i = 0; i < max_count; ++i) {
    std::string_view token = nextToken(&rest);
    if (token.empty()) {
      if (i >= min_count) return Status::ok();
      return ctx.error(std::string(record) + " record has " + std::to_string(i) + " numbers, expected " +
                       std::to_string(min_count));
    }
    if (parseFloat(token, &out[i])) continue;
    if (floatOverflows(token)) {
      return ctx.error("'" + std::string(token) + "' in " + record +
                       " record is out of range: a 32-bit float holds magnitudes up to 3.4e38");
    }
    return ctx.error("'" + std::string(token) + "' in " + record + " record is not a number");
  }
  return Status::ok();
}

// One index field of a corner: 1-based, or negative counting back from the latest record.
Status resolveIndex(const LineContext& ctx, std::string_view field, const char* kind, size_t count, int64_t* out) {
  if (field.empty()) return Status::ok();
  int64_t value = 0;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (ec != std::errc() || end != field.data() + field.size())
    return ctx.error("face " + std::string(kind) + " index '" + std::string(field) + "' is not an integer");
  if (value == 0) return ctx.error(std::string("face ") + kind + " index 0 is invalid (OBJ indices start at 1)");
  if (value < 0 && value < -int64_t(count))
    return ctx.error("face relative " + std::string(kind) + " index " + std::to_string(value) +
                     " reaches before the first record (" + std::to_string(count) + " so far)");
  *out = value > 0 ? value - 1 : int64_t(count) + value;
  return Status::ok();
}

Status parseCorner(const LineContext& ctx, std::string_view token, const ObjFile& file, ObjCorner* corner) {
  const size_t slash1 = token.find('/');
  const size_t slash2 = slash1 == std::string_view::npos ? slash1 : token.find('/', slash1 + 1);
  const std::string_view p = token.substr(0, slash1);
  const std::string_view t =
      slash1 == std::string_view::npos ? std::string_view() : token.substr(slash1 + 1, slash2 - slash1 - 1);
  const std::string_view n = slash2 == std::string_view::npos ? std::string_view() : token.substr(slash2 + 1);
  if (p.empty()) return ctx.error("face corner '" + std::string(token) + "' has no vertex index");
  LFM_RETURN_IF_ERROR(resolveIndex(ctx, p, "vertex", file.positions.size() / 3, &corner->position));
  LFM_RETURN_IF_ERROR(resolveIndex(ctx, t, "texcoord", file.texcoords.size() / 2, &corner->texcoord));
  return resolveIndex(ctx, n, "normal", file.normals.size() / 3, &corner->normal);
}

Status parseFace(const LineContext& ctx, std::string_view rest, ObjFile* file) {
  ObjFace face{file->corners.size(), 0, ctx.line, file->current_material};
  for (std::string_view token = nextToken(&rest); !token.empty(); token = nextToken(&rest)) {
    ObjCorner corner;
    LFM_RETURN_IF_ERROR(parseCorner(ctx, token, *file, &corner));
    file->corners.push_back(corner);
    ++face.corner_count;
  }
  if (face.corner_count < 3)
    return ctx.error("face has " + std::to_string(face.corner_count) + " corners, expected at least 3");
  file->faces.push_back(face);
  return Status::ok();
}

void useMaterial(std::string_view name, ObjFile* file) {
  auto [it, inserted] = file->material_ids.try_emplace(std::string(name), int32_t(file->materials.size()));
  if (inserted) file->materials.push_back(MeshMaterial{.name = std::string(name)});
  file->current_material = it->second;
}

Status parseLine(const LineContext& ctx, std::string_view line, ObjFile* file) {
  const std::string_view keyword = nextToken(&line);
  if (keyword == "v") {
    float p[3];
    LFM_RETURN_IF_ERROR(parseFloats(ctx, line, "v", 3, 3, p));
    file->positions.insert(file->positions.end(), p, p + 3);
  } else if (keyword == "vt") {
    float t[2] = {0, 0};
    LFM_RETURN_IF_ERROR(parseFloats(ctx, line, "vt", 1, 2, t));
    file->texcoords.insert(file->texcoords.end(), t, t + 2);
  } else if (keyword == "vn") {
    float n[3];
    LFM_RETURN_IF_ERROR(parseFloats(ctx, line, "vn", 3, 3, n));
    file->normals.insert(file->normals.end(), n, n + 3);
  } else if (keyword == "f") {
    return parseFace(ctx, line, file);
  } else if (keyword == "usemtl") {
    useMaterial(trim(line), file);
  } else if (keyword == "mtllib") {
    file->mtllibs.emplace_back(trim(line));
  }
  return Status::ok();  // comments, g, o, s, l, p and records we do not use
}

Status checkRanges(const std::string& path, const ObjFile& file) {
  const int64_t counts[3] = {int64_t(file.positions.size() / 3), int64_t(file.texcoords.size() / 2),
                             int64_t(file.normals.size() / 3)};
  const char* kinds[3] = {"vertices", "texcoords", "normals"};
  for (const ObjFace& face : file.faces)
    for (uint32_t c = 0; c < face.corner_count; ++c) {
      const ObjCorner& corner = file.corners[face.first_corner + c];
      const int64_t fields[3] = {corner.position, corner.texcoord, corner.normal};
      for (int k = 0; k < 3; ++k)
        if (fields[k] >= counts[k])
          return LineContext{path, face.line}.error("face " +
                                                    std::string(k == 0   ? ""
                                                                : k == 1 ? "texcoord "
                                                                         : "normal ") +
                                                    "index " + std::to_string(fields[k] + 1) +
                                                    " out of range (file has " + std::to_string(counts[k]) + " " +
                                                    kinds[k] + ")");
    }
  return Status::ok();
}

// Material colours from an .mtl file; a library that cannot be read leaves the defaults.
void readMaterialLibrary(const std::string& path, ObjFile* file) {
  Result<std::string> text = readWholeFile(path);
  if (!text.isOk()) return;
  MeshMaterial* current = nullptr;
  std::string_view rest = text.value();
  while (!rest.empty()) {
    const size_t eol = rest.find('\n');
    std::string_view line = rest.substr(0, eol);
    rest.remove_prefix(eol == std::string_view::npos ? rest.size() : eol + 1);
    const std::string_view keyword = nextToken(&line);
    if (keyword == "newmtl") {
      auto it = file->material_ids.find(std::string(trim(line)));
      current = it == file->material_ids.end() ? nullptr : &file->materials[size_t(it->second)];
      continue;
    }
    float v[3] = {0, 0, 0};
    if (!current || !parseFloat(nextToken(&line), &v[0])) continue;
    if (keyword == "Kd" && parseFloat(nextToken(&line), &v[1]) && parseFloat(nextToken(&line), &v[2]))
      std::copy(v, v + 3, current->base_color);
    else if (keyword == "d")
      current->base_color[3] = v[0];
    else if (keyword == "Pr")
      current->roughness = v[0];
    else if (keyword == "Pm")
      current->metallic = v[0];
    // Blinn-Phong exponent to GGX: alpha = sqrt(2 / (Ns + 2)), and glTF roughness is sqrt(alpha).
    else if (keyword == "Ns")
      current->roughness = float(std::sqrt(std::sqrt(2.0 / (std::max(v[0], 0.0f) + 2.0))));
  }
}

}  // namespace

namespace {

// One mesh vertex per distinct corner triple, in first-use order; a file without vt and vn keeps
// its own vertex list so that its order (and its unused vertices) survive into cleanup.
std::vector<uint32_t> buildVertices(const ObjFile& file, TriangleMesh* mesh) {
  bool any_texcoord = false, any_normal = false;
  for (const ObjCorner& c : file.corners) {
    any_texcoord |= c.texcoord != kAbsent;
    any_normal |= c.normal != kAbsent;
  }
  std::vector<uint32_t> vertex_of_corner(file.corners.size());
  if (!any_texcoord && !any_normal) {
    mesh->positions = file.positions;
    for (size_t i = 0; i < file.corners.size(); ++i) vertex_of_corner[i] = uint32_t(file.corners[i].position);
    return vertex_of_corner;
  }
  std::unordered_map<ObjCorner, uint32_t, ObjCornerHash> vertex_ids;
  for (size_t i = 0; i < file.corners.size(); ++i) {
    const ObjCorner& c = file.corners[i];
    auto [it, inserted] = vertex_ids.try_emplace(c, mesh->vertexCount());
    vertex_of_corner[i] = it->second;
    if (!inserted) continue;
    mesh->positions.insert(mesh->positions.end(), &file.positions[c.position * 3], &file.positions[c.position * 3 + 3]);
    if (any_texcoord) {
      const float* t = c.texcoord == kAbsent ? nullptr : &file.texcoords[c.texcoord * 2];
      mesh->texcoords.insert(mesh->texcoords.end(), {t ? t[0] : 0.0f, t ? t[1] : 0.0f});
    }
    if (any_normal) {
      const float* n = c.normal == kAbsent ? nullptr : &file.normals[c.normal * 3];
      mesh->normals.insert(mesh->normals.end(), {n ? n[0] : 0.0f, n ? n[1] : 0.0f, n ? n[2] : 0.0f});
    }
  }
  return vertex_of_corner;
}

void buildTriangles(const ObjFile& file, const std::vector<uint32_t>& vertex_of_corner, TriangleMesh* mesh,
                    uint32_t* polygons_triangulated) {
  const bool has_materials = !file.materials.empty();
  int32_t default_material = -1;
  mesh->materials = file.materials;
  mesh->indices.reserve(file.corners.size());
  for (const ObjFace& face : file.faces) {
    const size_t before = mesh->indices.size();
    const std::span<const uint32_t> polygon(&vertex_of_corner[face.first_corner], face.corner_count);
    if (face.corner_count == 3) {
      mesh->indices.insert(mesh->indices.end(), polygon.begin(), polygon.end());
    } else {
      triangulatePolygon(mesh->positions, polygon, &mesh->indices);
      if (polygons_triangulated) ++*polygons_triangulated;
    }
    if (!has_materials) continue;
    int32_t material = face.material;
    if (material < 0) {
      if (default_material < 0) {
        default_material = int32_t(mesh->materials.size());
        mesh->materials.push_back(MeshMaterial{.name = "default"});
      }
      material = default_material;
    }
    mesh->material_of_triangle.insert(mesh->material_of_triangle.end(), (mesh->indices.size() - before) / 3,
                                      uint32_t(material));
  }
}

}  // namespace

Result<TriangleMesh> readObj(const std::string& path, uint32_t* polygons_triangulated) {
  LFM_ASSIGN_OR_RETURN(const std::string text, readWholeFile(path));
  ObjFile file;
  std::string_view rest = text;
  for (uint32_t line = 1; !rest.empty(); ++line) {
    const size_t eol = rest.find('\n');
    LFM_RETURN_IF_ERROR(parseLine(LineContext{path, line}, rest.substr(0, eol), &file));
    rest.remove_prefix(eol == std::string_view::npos ? rest.size() : eol + 1);
  }
  LFM_RETURN_IF_ERROR(checkRanges(path, file));
  for (const std::string& library : file.mtllibs) readMaterialLibrary(folderOf(path) + library, &file);
  TriangleMesh mesh;
  const std::vector<uint32_t> vertex_of_corner = buildVertices(file, &mesh);
  buildTriangles(file, vertex_of_corner, &mesh, polygons_triangulated);
  return mesh;
}

}  // namespace lfm

#include "offline/capture/mesh_ply.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <string_view>
#include <vector>

#include "offline/capture/mesh_cleanup.h"
#include "offline/capture/mesh_file.h"

namespace lfm {
namespace {

// Doubles from here on round to infinity as a float: the largest float plus half its last place.
constexpr double kFloat32RoundsToInfinity = double(std::numeric_limits<float>::max()) + 0x1p103;

enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };
enum class PlyFormat { Ascii, BinaryLittleEndian, BinaryBigEndian };

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::Float32;  // of the value, or of each list item
  bool is_list = false;
  PlyType count_type = PlyType::UInt8;
};

struct PlyElement {
  std::string name;
  uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

struct PlyHeader {
  PlyFormat format = PlyFormat::Ascii;
  std::vector<PlyElement> elements;
  size_t body_offset = 0;
};

size_t typeSize(PlyType t) {
  switch (t) {
    case PlyType::Int8:
    case PlyType::UInt8: return 1;
    case PlyType::Int16:
    case PlyType::UInt16: return 2;
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::Float32: return 4;
    case PlyType::Float64: return 8;
  }
  return 1;
}

bool parseType(std::string_view name, PlyType* out) {
  struct Named {
    std::string_view a, b;
    PlyType type;
  };
  static constexpr Named kTypes[] = {{"char", "int8", PlyType::Int8},        {"uchar", "uint8", PlyType::UInt8},
                                     {"short", "int16", PlyType::Int16},     {"ushort", "uint16", PlyType::UInt16},
                                     {"int", "int32", PlyType::Int32},       {"uint", "uint32", PlyType::UInt32},
                                     {"float", "float32", PlyType::Float32}, {"double", "float64", PlyType::Float64}};
  for (const Named& n : kTypes)
    if (name == n.a || name == n.b) {
      *out = n.type;
      return true;
    }
  return false;
}

// A value read as a double, printed as the integer it should have been where it is one.
std::string numberText(double value) {
  return value == std::floor(value) && std::fabs(value) < 9e15 ? std::to_string(int64_t(value)) : std::to_string(value);
}

std::vector<std::string_view> splitWords(std::string_view line) {
  std::vector<std::string_view> words;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

Status parseHeaderLine(const std::vector<std::string_view>& w, PlyHeader* header, bool* seen_format,
                       const std::function<Status(const std::string&)>& error) {
  if (w.empty() || w[0] == "comment" || w[0] == "obj_info") return Status::ok();
  if (w[0] == "format") {
    if (w.size() != 3 || w[2] != "1.0") return error("expected 'format <ascii|binary_*> 1.0'");
    if (w[1] == "ascii")
      header->format = PlyFormat::Ascii;
    else if (w[1] == "binary_little_endian")
      header->format = PlyFormat::BinaryLittleEndian;
    else if (w[1] == "binary_big_endian")
      header->format = PlyFormat::BinaryBigEndian;
    else
      return error("unknown format '" + std::string(w[1]) + "'");
    *seen_format = true;
  } else if (w[0] == "element") {
    PlyElement element;
    if (w.size() != 3) return error("expected 'element <name> <count>'");
    element.name = w[1];
    const auto [end, ec] = std::from_chars(w[2].data(), w[2].data() + w[2].size(), element.count);
    if (ec != std::errc() || end != w[2].data() + w[2].size())
      return error("element count '" + std::string(w[2]) + "' is not a non-negative integer");
    header->elements.push_back(std::move(element));
  } else if (w[0] == "property") {
    if (header->elements.empty()) return error("property before any element");
    PlyProperty p;
    p.is_list = w.size() == 5 && w[1] == "list";
    if (w.size() != (p.is_list ? 5u : 3u)) return error("expected 'property <type> <name>' or 'property list ...'");
    if (p.is_list && !parseType(w[2], &p.count_type))
      return error("unknown list count type '" + std::string(w[2]) + "'");
    if (!parseType(w[p.is_list ? 3 : 1], &p.type))
      return error("unknown property type '" + std::string(w[p.is_list ? 3 : 1]) + "'");
    p.name = w.back();
    header->elements.back().properties.push_back(std::move(p));
  } else {
    return error("unknown header keyword '" + std::string(w[0]) + "'");
  }
  return Status::ok();
}

Result<PlyHeader> parseHeader(const std::string& path, std::string_view bytes) {
  PlyHeader header;
  bool seen_format = false;
  size_t pos = 0;
  for (uint32_t line_number = 1;; ++line_number) {
    const size_t eol = bytes.find('\n', pos);
    if (eol == std::string_view::npos) return invalidData(path + ": PLY header has no end_header line");
    const std::string_view line = bytes.substr(pos, eol - pos);
    pos = eol + 1;
    auto error = [&](const std::string& message) {
      return invalidData(path + ": header line " + std::to_string(line_number) + ": " + message);
    };
    const std::vector<std::string_view> words = splitWords(line);
    if (line_number == 1) {
      if (words.size() != 1 || words[0] != "ply") return error("expected 'ply' (not a PLY file)");
      continue;
    }
    if (!words.empty() && words[0] == "end_header") break;
    LFM_RETURN_IF_ERROR(parseHeaderLine(words, &header, &seen_format, error));
  }
  if (!seen_format) return invalidData(path + ": PLY header has no format line");
  header.body_offset = pos;
  return header;
}

}  // namespace

namespace {

// Hands out the body's values one at a time, binary or ascii, never reading past the end. Every
// error names the file, the element, item and property being read, and the byte or line.
class PlyBodyReader {
 public:
  PlyBodyReader(const std::string& path, std::string_view bytes, const PlyHeader& header)
      : path_(path), bytes_(bytes), offset_(header.body_offset), format_(header.format) {
    // Count header lines so that ascii errors give the line of the file, not of the body.
    for (size_t i = 0; i < offset_; ++i) line_ += bytes_[i] == '\n';
  }

  void setItem(const PlyElement& element, uint64_t item) {
    element_ = &element;
    item_ = item;
  }
  uint64_t remaining() const { return bytes_.size() - offset_; }
  bool isBinary() const { return format_ != PlyFormat::Ascii; }

  Status error(const std::string& property, const std::string& what) const {
    const std::string where = isBinary() ? "byte " + std::to_string(offset_) : "line " + std::to_string(line_);
    return invalidData(path_ + ": element '" + element_->name + "' item " + std::to_string(item_) + " property '" +
                       property + "' at " + where + ": " + what);
  }

  Status read(PlyType type, const std::string& property, double* out) {
    return isBinary() ? readBinary(type, property, out) : readAscii(type, property, out);
  }

  // A list's item count, bounded by what the rest of the file can hold.
  Status readListCount(const PlyProperty& p, uint64_t* count) {
    double value = 0;
    LFM_RETURN_IF_ERROR(read(p.count_type, p.name, &value));
    if (!(value >= 0) || value != std::floor(value))
      return error(p.name, "list count " + numberText(value) + " is not a non-negative integer");
    // ascii items take a digit and a separator each, except that the file's last needs none.
    const uint64_t bytes_each = isBinary() ? typeSize(p.type) : 2;
    const uint64_t room = remaining() + (isBinary() ? 0 : 1);
    if (value > double(room / bytes_each))
      return error(p.name, "list count " + numberText(value) + " does not fit the " + std::to_string(remaining()) +
                               " bytes left; truncated?");
    *count = uint64_t(value);
    return Status::ok();
  }

  Status skip(const PlyProperty& p) {
    uint64_t count = 1;
    if (p.is_list) LFM_RETURN_IF_ERROR(readListCount(p, &count));
    if (isBinary()) {
      if (remaining() / typeSize(p.type) < count)  // only a list's count was checked to fit
        return error(p.name, "file ends (needs " + std::to_string(count * typeSize(p.type)) + " bytes, " +
                                 std::to_string(remaining()) + " left); truncated?");
      offset_ += count * typeSize(p.type);
      return Status::ok();
    }
    double ignored = 0;
    for (uint64_t i = 0; i < count; ++i) LFM_RETURN_IF_ERROR(readAscii(p.type, p.name, &ignored));
    return Status::ok();
  }

  // Fixed-size binary elements are skipped in one step; the caller checked they fit.
  void skipBytes(uint64_t n) { offset_ += n; }

 private:
  Status readBinary(PlyType type, const std::string& property, double* out) {
    const size_t size = typeSize(type);
    if (remaining() < size)
      return error(property, "file ends (needs " + std::to_string(size) + " bytes, " + std::to_string(remaining()) +
                                 " left); truncated?");
    uint8_t raw[8];
    std::memcpy(raw, bytes_.data() + offset_, size);
    offset_ += size;
    const bool file_little = format_ == PlyFormat::BinaryLittleEndian;
    if (file_little != (std::endian::native == std::endian::little)) std::reverse(raw, raw + size);
    *out = decodeScalar(type, raw);
    return Status::ok();
  }

  static double decodeScalar(PlyType type, const uint8_t* raw) {
    auto as = [raw]<typename T>(T) {
      T v;
      std::memcpy(&v, raw, sizeof v);
      return double(v);
    };
    switch (type) {
      case PlyType::Int8: return as(int8_t());
      case PlyType::UInt8: return as(uint8_t());
      case PlyType::Int16: return as(int16_t());
      case PlyType::UInt16: return as(uint16_t());
      case PlyType::Int32: return as(int32_t());
      case PlyType::UInt32: return as(uint32_t());
      case PlyType::Float32: return as(float());
      case PlyType::Float64: return as(double());
    }
    return 0;
  }

  Status readAscii(PlyType type, const std::string& property, double* out) {
    while (offset_ < bytes_.size() && std::isspace(static_cast<unsigned char>(bytes_[offset_])))
      line_ += bytes_[offset_++] == '\n';
    size_t end = offset_;
    while (end < bytes_.size() && !std::isspace(static_cast<unsigned char>(bytes_[end]))) ++end;
    const std::string_view token = bytes_.substr(offset_, end - offset_);
    if (token.empty()) return error(property, "file ends; truncated?");
    const char* first = token.data() + (token.front() == '+' ? 1 : 0);
    const auto [stop, ec] = std::from_chars(first, token.data() + token.size(), *out);
    const bool whole_token = stop == token.data() + token.size();
    if (ec == std::errc::result_out_of_range && whole_token)
      return error(property,
                   "'" + std::string(token) + "' is out of range: a 64-bit float holds magnitudes up to 1.8e308");
    if (ec != std::errc() || !whole_token)
      return error(property, "expected a number, found '" + std::string(token) + "'");
    if (type == PlyType::Float32 && std::abs(*out) >= kFloat32RoundsToInfinity)
      return error(property,
                   "'" + std::string(token) + "' is out of range: a 32-bit float holds magnitudes up to 3.4e38");
    offset_ = end;
    return Status::ok();
  }

  const std::string& path_;
  std::string_view bytes_;
  size_t offset_;
  PlyFormat format_;
  uint64_t line_ = 1;
  const PlyElement* element_ = nullptr;
  uint64_t item_ = 0;
};

// Smallest number of bytes one item can take: binary scalars and list counts; ascii a character
// and a separator per value.
uint64_t minItemBytes(const PlyElement& e, bool binary) {
  uint64_t bytes = 0;
  for (const PlyProperty& p : e.properties) bytes += binary ? typeSize(p.is_list ? p.count_type : p.type) : 2;
  return bytes;
}

Status checkElementFits(const std::string& path, const PlyElement& e, const PlyBodyReader& reader) {
  const uint64_t each = minItemBytes(e, reader.isBinary());
  const uint64_t room = reader.remaining() + (reader.isBinary() ? 0 : 1);  // the last ascii value needs no separator
  if (each > 0 && e.count > room / each)
    return invalidData(path + ": element '" + e.name + "' count " + std::to_string(e.count) + " does not fit the " +
                       std::to_string(reader.remaining()) + " bytes left (at least " + std::to_string(each) +
                       " bytes per item)");
  return Status::ok();
}

}  // namespace

namespace {

enum VertexRole { kSkip = -1, kX, kY, kZ, kNx, kNy, kNz, kU, kV, kRoleCount };

// The role each vertex property plays; texcoords come from the first pair the element has.
std::vector<int> vertexRoles(const PlyElement& e) {
  static constexpr std::string_view kNames[] = {"x", "y", "z", "nx", "ny", "nz"};
  static constexpr std::string_view kUvPairs[][2] = {
      {"s", "t"}, {"u", "v"}, {"texture_u", "texture_v"}, {"texture_s", "texture_t"}};
  std::vector<int> roles(e.properties.size(), kSkip);
  auto find = [&](std::string_view name) {
    for (size_t i = 0; i < e.properties.size(); ++i)
      if (e.properties[i].name == name) return int(i);
    return -1;
  };
  for (int r = kX; r <= kNz; ++r)
    if (int i = find(kNames[r]); i >= 0) roles[size_t(i)] = r;
  for (const auto& pair : kUvPairs) {
    const int u = find(pair[0]), v = find(pair[1]);
    if (u < 0 || v < 0) continue;
    roles[size_t(u)] = kU;
    roles[size_t(v)] = kV;
    break;
  }
  return roles;
}

Status readVertices(const std::string& path, const PlyElement& e, PlyBodyReader* reader, TriangleMesh* mesh) {
  const std::vector<int> roles = vertexRoles(e);
  bool present[kRoleCount] = {};
  for (size_t i = 0; i < roles.size(); ++i) {
    if (roles[i] == kSkip) continue;
    if (e.properties[i].is_list)
      return invalidData(path + ": element 'vertex' property '" + e.properties[i].name +
                         "' is a list, expected a number");
    present[roles[i]] = true;
  }
  if (!present[kX] || !present[kY] || !present[kZ])
    return invalidData(path + ": element 'vertex' lacks one of the properties x, y, z");
  const bool has_normals = present[kNx] && present[kNy] && present[kNz], has_texcoords = present[kU];
  mesh->positions.reserve(e.count * 3);
  if (has_normals) mesh->normals.reserve(e.count * 3);
  if (has_texcoords) mesh->texcoords.reserve(e.count * 2);
  for (uint64_t item = 0; item < e.count; ++item) {
    reader->setItem(e, item);
    double value[kRoleCount] = {};
    for (size_t i = 0; i < roles.size(); ++i) {
      if (roles[i] == kSkip)
        LFM_RETURN_IF_ERROR(reader->skip(e.properties[i]));
      else
        LFM_RETURN_IF_ERROR(reader->read(e.properties[i].type, e.properties[i].name, &value[roles[i]]));
    }
    mesh->positions.insert(mesh->positions.end(), {float(value[kX]), float(value[kY]), float(value[kZ])});
    if (has_normals)
      mesh->normals.insert(mesh->normals.end(), {float(value[kNx]), float(value[kNy]), float(value[kNz])});
    if (has_texcoords) mesh->texcoords.insert(mesh->texcoords.end(), {float(value[kU]), float(value[kV])});
  }
  return Status::ok();
}

struct PlyPolygons {
  std::vector<uint32_t> corners;
  std::vector<uint32_t> sizes;
};

Status readPolygon(const PlyProperty& p, uint64_t vertex_count, PlyBodyReader* reader, PlyPolygons* out) {
  uint64_t count = 0;
  LFM_RETURN_IF_ERROR(reader->readListCount(p, &count));
  for (uint64_t c = 0; c < count; ++c) {
    double index = 0;
    LFM_RETURN_IF_ERROR(reader->read(p.type, p.name, &index));
    if (!(index >= 0 && index < double(vertex_count)) || index != std::floor(index))
      return reader->error(p.name, "corner " + std::to_string(c) + " index " + numberText(index) +
                                       " out of range (file has " + std::to_string(vertex_count) + " vertices)");
    out->corners.push_back(uint32_t(index));
  }
  out->sizes.push_back(uint32_t(count));
  return Status::ok();
}

Status readFaces(const std::string& path, const PlyElement& e, uint64_t vertex_count, PlyBodyReader* reader,
                 PlyPolygons* polygons) {
  int list = -1;
  for (size_t i = 0; i < e.properties.size() && list < 0; ++i)
    if (e.properties[i].name == "vertex_indices" || e.properties[i].name == "vertex_index") list = int(i);
  if (list < 0 || !e.properties[size_t(list)].is_list)
    return invalidData(path + ": element 'face' has no list property vertex_indices (or vertex_index)");
  polygons->sizes.reserve(e.count);
  for (uint64_t item = 0; item < e.count; ++item) {
    reader->setItem(e, item);
    for (size_t i = 0; i < e.properties.size(); ++i) {
      if (int(i) == list)
        LFM_RETURN_IF_ERROR(readPolygon(e.properties[i], vertex_count, reader, polygons));
      else
        LFM_RETURN_IF_ERROR(reader->skip(e.properties[i]));
    }
  }
  return Status::ok();
}

Status skipElement(const PlyElement& e, PlyBodyReader* reader) {
  if (e.properties.empty()) return Status::ok();  // nothing stored, however large the count
  bool fixed_size = reader->isBinary();
  for (const PlyProperty& p : e.properties) fixed_size &= !p.is_list;
  if (fixed_size) {
    reader->skipBytes(e.count * minItemBytes(e, true));  // checkElementFits made sure it fits
    return Status::ok();
  }
  for (uint64_t item = 0; item < e.count; ++item) {
    reader->setItem(e, item);
    for (const PlyProperty& p : e.properties) LFM_RETURN_IF_ERROR(reader->skip(p));
  }
  return Status::ok();
}

void triangulatePolygons(const PlyPolygons& polygons, TriangleMesh* mesh, uint32_t* polygons_triangulated) {
  mesh->indices.reserve(polygons.corners.size());
  size_t first = 0;
  for (uint32_t size : polygons.sizes) {
    const std::span<const uint32_t> polygon(polygons.corners.data() + first, size);
    first += size;
    if (size == 3) {
      mesh->indices.insert(mesh->indices.end(), polygon.begin(), polygon.end());
    } else if (size > 3) {
      triangulatePolygon(mesh->positions, polygon, &mesh->indices);
      if (polygons_triangulated) ++*polygons_triangulated;
    }
  }
}

}  // namespace

Result<TriangleMesh> readPly(const std::string& path, uint32_t* polygons_triangulated) {
  LFM_ASSIGN_OR_RETURN(const std::string bytes, readWholeFile(path));
  LFM_ASSIGN_OR_RETURN(const PlyHeader header, parseHeader(path, bytes));
  const PlyElement* vertices = nullptr;
  const PlyElement* faces = nullptr;
  for (const PlyElement& e : header.elements) {
    if (e.name == "vertex" && !vertices) vertices = &e;
    if (e.name == "face" && !faces) faces = &e;
  }
  if (!vertices) return invalidData(path + ": PLY has no 'vertex' element");
  if (!faces) return invalidData(path + ": PLY has no 'face' element (a point cloud, not a mesh)");
  PlyBodyReader reader(path, bytes, header);
  TriangleMesh mesh;
  PlyPolygons polygons;
  for (const PlyElement& e : header.elements) {
    LFM_RETURN_IF_ERROR(checkElementFits(path, e, reader));
    if (&e == vertices)
      LFM_RETURN_IF_ERROR(readVertices(path, e, &reader, &mesh));
    else if (&e == faces)
      LFM_RETURN_IF_ERROR(readFaces(path, e, vertices->count, &reader, &polygons));
    else
      LFM_RETURN_IF_ERROR(skipElement(e, &reader));
  }
  triangulatePolygons(polygons, &mesh, polygons_triangulated);
  return mesh;
}

}  // namespace lfm

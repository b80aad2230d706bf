#include "offline/capture/mesh_loader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <chrono>
#include <cstring>
#include <iostream>

#include "mesh_test_files.h"
#include "offline/capture/mesh_obj.h"
#include "offline/capture/mesh_ply.h"

namespace lfm {
namespace {

using mesh_test::freshTempFolder;
using mesh_test::writeFile;

void expectMessageHas(const Status& status, const std::string& part) {
  EXPECT_NE(status.message().find(part), std::string::npos)
      << "message: " << status.message() << "\nexpected: " << part;
}

// ---------------------------------------------------------------------------------------------- OBJ

TEST(MeshObj, TriangulatesQuadsAndCountsThem) {
  const std::string path =
      writeFile(freshTempFolder() + "quad.obj",
                "# a unit square\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\ng square\ns off\nf 1 2 3 4\n");
  MeshLoadReport report;
  Result<TriangleMesh> mesh = loadMesh(path, &report);
  ASSERT_TRUE(mesh.isOk()) << mesh.status().message();
  EXPECT_EQ(mesh.value().indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
  EXPECT_EQ(report.polygons_triangulated, 1u);
  EXPECT_TRUE(report.normals_computed);
  EXPECT_EQ(mesh.value().normals[2], 1.0f);
}

TEST(MeshObj, ResolvesRelativeIndicesAgainstRecordsSoFar) {
  const std::string path =
      writeFile(freshTempFolder() + "relative.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 1 1 0\nf -3 -1 -2\n");
  Result<TriangleMesh> mesh = readObj(path);
  ASSERT_TRUE(mesh.isOk()) << mesh.status().message();
  EXPECT_EQ(mesh.value().indices, (std::vector<uint32_t>{0, 1, 2, 1, 3, 2}));
}

TEST(MeshObj, CornersWithDifferentAttributesBecomeSeparateVertices) {
  // Position 1 is used with (vt 1, vn 1), (no vt, vn 2) and again (vt 1, vn 1): two vertices.
  const std::string path = writeFile(freshTempFolder() + "mixed.obj",
                                     "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                                     "vt 0 0\nvt 1 0\nvt 0 1\n"
                                     "vn 0 0 1\nvn 0 1 0\n"
                                     "f 1/1/1 2/2/1 3/3/1\n"
                                     "f 1//2 4//2 2//2\n"
                                     "f 1/1/1 3/3/1 4/1\n");
  Result<TriangleMesh> raw = readObj(path);
  ASSERT_TRUE(raw.isOk()) << raw.status().message();
  const TriangleMesh& m = raw.value();
  EXPECT_EQ(m.vertexCount(), 7u);
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 3, 4, 5, 0, 2, 6}));
  EXPECT_EQ(m.texcoords.size(), 14u);
  EXPECT_EQ(m.normals[3 * 3 + 1], 1.0f);  // vertex 3 is position 1 with vn 2
  EXPECT_EQ(m.normals[6 * 3 + 2], 0.0f);  // "4/1" has no normal: zero, repaired by cleanup

  MeshLoadReport report;
  Result<TriangleMesh> cleaned = loadMesh(path, &report);
  ASSERT_TRUE(cleaned.isOk()) << cleaned.status().message();
  EXPECT_EQ(report.normals_repaired, 1u);
  EXPECT_EQ(report.vertices_welded, 0u);  // position 1's two vertices have perpendicular normals
}

TEST(MeshObj, UsemtlAssignsMaterialsReadFromMtllib) {
  const std::string folder = freshTempFolder();
  writeFile(folder + "paint.mtl", "newmtl red\nKd 0.75 0.25 0.125\nd 0.5\nPr 0.3\nPm 1\nnewmtl blue\nKd 0 0 1\n");
  const std::string path = writeFile(folder + "mat.obj",
                                     "mtllib paint.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                                     "f 1 2 3\nusemtl red\nf 2 4 3\nusemtl blue\nf 1 3 2\nusemtl red\nf 4 2 3\n");
  Result<TriangleMesh> mesh = readObj(path);
  ASSERT_TRUE(mesh.isOk()) << mesh.status().message();
  const TriangleMesh& m = mesh.value();
  ASSERT_EQ(m.materials.size(), 3u);
  EXPECT_EQ(m.material_of_triangle, (std::vector<uint32_t>{2, 0, 1, 0}));
  EXPECT_EQ(m.materials[0].name, "red");
  EXPECT_EQ(m.materials[0].base_color[1], 0.25f);
  EXPECT_EQ(m.materials[0].base_color[3], 0.5f);
  EXPECT_EQ(m.materials[0].roughness, 0.3f);
  EXPECT_EQ(m.materials[0].metallic, 1.0f);
  EXPECT_EQ(m.materials[1].base_color[2], 1.0f);
  EXPECT_EQ(m.materials[2].name, "default");
}

TEST(MeshObj, MissingMtllibIsIgnored) {
  const std::string path = writeFile(freshTempFolder() + "nomtl.obj",
                                     "mtllib absent.mtl\nusemtl wood\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  Result<TriangleMesh> mesh = readObj(path);
  ASSERT_TRUE(mesh.isOk()) << mesh.status().message();
  ASSERT_EQ(mesh.value().materials.size(), 1u);
  EXPECT_EQ(mesh.value().materials[0], MeshMaterial{.name = "wood"});
}

TEST(MeshObj, BadIndexNamesFileLineAndCount) {
  const std::string path = writeFile(freshTempFolder() + "mesh.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2 40\n");
  Result<TriangleMesh> mesh = loadMesh(path);
  ASSERT_FALSE(mesh.isOk());
  EXPECT_EQ(mesh.status().code(), StatusCode::InvalidData);
  expectMessageHas(mesh.status(), "mesh.obj:5: face index 40 out of range (file has 3 vertices)");
}

TEST(MeshObj, RelativeIndexBeforeFirstVertexNamesLine) {
  const std::string path = writeFile(freshTempFolder() + "rel.obj", "v 0 0 0\nv 1 0 0\nf -1 -2 -3\n");
  Result<TriangleMesh> mesh = readObj(path);
  ASSERT_FALSE(mesh.isOk());
  expectMessageHas(mesh.status(), "rel.obj:3: face relative vertex index -3");
}

TEST(MeshObj, MalformedNumberNamesLine) {
  const std::string path = writeFile(freshTempFolder() + "num.obj", "v 0 0 0\nv 1 x 0\n");
  Result<TriangleMesh> mesh = readObj(path);
  ASSERT_FALSE(mesh.isOk());
  expectMessageHas(mesh.status(), "num.obj:2: 'x' in v record is not a number");
}

// A coordinate beyond a float's range is not "not a number": the message says what is wrong.
TEST(MeshObj, NumberBeyondFloatRangeIsOutOfRangeNamingLineAndValue) {
  const std::string path = writeFile(freshTempFolder() + "big.obj", "v 0 0 0\nv 1 0 0\nv 0 1e+39 0\nf 1 2 3\n");
  Result<TriangleMesh> mesh = readObj(path);
  ASSERT_FALSE(mesh.isOk());
  EXPECT_EQ(mesh.status().code(), StatusCode::InvalidData);
  expectMessageHas(mesh.status(), "big.obj:3: '1e+39' in v record is out of range");
}

// One too small for a float is its nearest float, as strtof reads it.
TEST(MeshObj, NumberBelowFloatRangeReadsAsZero) {
  const std::string path = writeFile(freshTempFolder() + "tiny.obj", "v 0 0 1e-50\nv 1 0 -1e-400\nv 0 1 0\nf 1 2 3\n");
  Result<TriangleMesh> mesh = readObj(path);
  ASSERT_TRUE(mesh.isOk()) << mesh.status().toString();
  EXPECT_EQ(mesh.value().positions[2], 0.0f);  // z of the first vertex
  EXPECT_EQ(mesh.value().positions[5], 0.0f);
}

// ---------------------------------------------------------------------------------------------- PLY

// Writes PLY values in one of the three encodings so one test body covers all of them.
class PlyBody {
 public:
  enum Format { kAscii, kLittle, kBig };
  explicit PlyBody(Format format) : format_(format) {}

  template <typename T>
  PlyBody& put(T value) {
    if (format_ == kAscii) {
      if constexpr (sizeof(T) == 1)
        text_ += std::to_string(int(value)) + " ";
      else
        text_ += std::to_string(value) + " ";
      return *this;
    }
    char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    if ((format_ == kBig) == (std::endian::native == std::endian::little)) std::reverse(raw, raw + sizeof(T));
    text_.append(raw, sizeof(T));
    return *this;
  }
  PlyBody& endItem() {
    if (format_ == kAscii) text_.back() = '\n';
    return *this;
  }
  const std::string& bytes() const { return text_; }
  const char* formatName() const {
    return format_ == kAscii ? "ascii" : format_ == kLittle ? "binary_little_endian" : "binary_big_endian";
  }

 private:
  Format format_;
  std::string text_;
};

// A square pyramid (base quad + 4 sides) with normals, texcoords, properties and an element that
// the reader must skip, including lists before and after the index list.
std::string pyramidPly(PlyBody::Format format) {
  PlyBody body(format);
  const float p[5][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5f, 0.5f, 1}};
  for (int v = 0; v < 5; ++v) {
    body.put(p[v][0]).put(uint8_t(200)).put(p[v][1]).put(double(p[v][2]));
    body.put(0.0f).put(0.0f).put(v == 4 ? 1.0f : -1.0f).put(double(v) / 4).put(0.5f).endItem();
  }
  body.put(uint32_t(2)).put(-1.5f).put(2.5f).put(int16_t(-7)).endItem();  // "extra": a list then a short
  const int faces[5][4] = {{0, 3, 2, 1}, {0, 1, 4, -1}, {1, 2, 4, -1}, {2, 3, 4, -1}, {3, 0, 4, -1}};
  for (const auto& f : faces) {
    const uint8_t n = f[3] < 0 ? 3 : 4;
    body.put(uint8_t(1)).put(uint16_t(2)).put(int8_t(5)).put(int8_t(6)).put(n);
    for (int c = 0; c < n; ++c) body.put(int32_t(f[c]));
    body.put(uint8_t(0)).endItem();
  }
  return std::string("ply\nformat ") + body.formatName() +
         " 1.0\ncomment made by a test\nobj_info nothing\n"
         "element vertex 5\nproperty float x\nproperty uchar red\nproperty float y\nproperty double z\n"
         "property float nx\nproperty float ny\nproperty float nz\nproperty double s\nproperty float t\n"
         "element extra 1\nproperty list uint float values\nproperty short tag\n"
         "element face 5\nproperty uchar flags\nproperty list ushort char corner_ids\n"
         "property list uchar int vertex_indices\nproperty uchar more\nend_header\n" +
         body.bytes();
}

void expectPyramid(const TriangleMesh& m) {
  EXPECT_EQ(m.vertexCount(), 5u);
  EXPECT_EQ(m.positions[12], 0.5f);
  EXPECT_EQ(m.positions[14], 1.0f);
  EXPECT_EQ(m.normals[14], 1.0f);
  EXPECT_EQ(m.texcoords[4], 0.5f);
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 3, 2, 0, 2, 1, 0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4}));
}

TEST(MeshPly, ReadsAsciiSkippingUnknownPropertiesAndElements) {
  const std::string path = writeFile(freshTempFolder() + "pyramid.ply", pyramidPly(PlyBody::kAscii));
  uint32_t polygons = 0;
  Result<TriangleMesh> mesh = readPly(path, &polygons);
  ASSERT_TRUE(mesh.isOk()) << mesh.status().message();
  expectPyramid(mesh.value());
  EXPECT_EQ(polygons, 1u);
}

TEST(MeshPly, ReadsBinaryLittleAndBigEndianAlike) {
  const std::string folder = freshTempFolder();
  Result<TriangleMesh> little = readPly(writeFile(folder + "le.ply", pyramidPly(PlyBody::kLittle)));
  Result<TriangleMesh> big = readPly(writeFile(folder + "be.ply", pyramidPly(PlyBody::kBig)));
  ASSERT_TRUE(little.isOk()) << little.status().message();
  ASSERT_TRUE(big.isOk()) << big.status().message();
  expectPyramid(little.value());
  EXPECT_EQ(little.value(), big.value());
}

TEST(MeshPly, LoadsThroughLoadMeshWithUpperCaseExtension) {
  const std::string path = writeFile(freshTempFolder() + "PYRAMID.PLY", pyramidPly(PlyBody::kBig));
  MeshLoadReport report;
  Result<TriangleMesh> mesh = loadMesh(path, &report);
  ASSERT_TRUE(mesh.isOk()) << mesh.status().message();
  EXPECT_EQ(mesh.value().triangleCount(), 6u);
  EXPECT_EQ(report.polygons_triangulated, 1u);
  EXPECT_FALSE(report.normals_computed);
}

TEST(MeshPly, TruncatedBinaryNamesElementAndItem) {
  std::string bytes = pyramidPly(PlyBody::kLittle);
  bytes.resize(bytes.size() - 6);  // cuts into the last face's index list
  const std::string path = writeFile(freshTempFolder() + "cut.ply", bytes);
  Result<TriangleMesh> mesh = loadMesh(path);
  ASSERT_FALSE(mesh.isOk());
  expectMessageHas(mesh.status(), "cut.ply: element 'face' item 4 property 'vertex_indices' at byte");
  expectMessageHas(mesh.status(), "truncated?");
}

TEST(MeshPly, EveryTruncationIsAnErrorNotACrash) {
  const std::string folder = freshTempFolder();
  for (PlyBody::Format format : {PlyBody::kAscii, PlyBody::kLittle}) {
    const std::string whole = pyramidPly(format);
    const size_t body = whole.find("end_header\n") + 11;
    // Every cut of the binary body (each lands in a different field); a sample elsewhere, as
    // each try costs a file write.
    for (size_t size = 0; size < whole.size(); size += (format == PlyBody::kLittle && size >= body) ? 1 : 7) {
      Result<TriangleMesh> mesh = readPly(writeFile(folder + "cut.ply", whole.substr(0, size)));
      // Ascii may lose only the last digits of the last face and still parse; binary never.
      if (format == PlyBody::kLittle || size < body) {
        EXPECT_FALSE(mesh.isOk()) << "size " << size;
      }
      if (!mesh.isOk()) {
        EXPECT_NE(mesh.status().message().find("cut.ply"), std::string::npos) << mesh.status().message();
      }
    }
  }
}

TEST(MeshPly, CountLargerThanFileIsRejectedBeforeAllocating) {
  const std::string path = writeFile(freshTempFolder() + "huge.ply",
                                     "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\n"
                                     "property float x\nproperty float y\nproperty float z\n"
                                     "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                                     "0123456789ab");
  Result<TriangleMesh> mesh = readPly(path);
  ASSERT_FALSE(mesh.isOk());
  expectMessageHas(mesh.status(), "huge.ply: element 'vertex' count 4000000000 does not fit the 12 bytes left");
}

TEST(MeshPly, ListCountLargerThanFileIsRejected) {
  std::string header =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uint int vertex_indices\nend_header\n";
  header.append(36, '\0');
  const uint32_t count = 1u << 30;
  header.append(reinterpret_cast<const char*>(&count), 4);
  Result<TriangleMesh> mesh = readPly(writeFile(freshTempFolder() + "list.ply", header));
  ASSERT_FALSE(mesh.isOk());
  expectMessageHas(mesh.status(), "list.ply: element 'face' item 0 property 'vertex_indices'");
  expectMessageHas(mesh.status(), "list count 1073741824 does not fit");
}

TEST(MeshPly, FaceIndexOutOfRangeNamesLine) {
  const std::string path = writeFile(freshTempFolder() + "range.ply",
                                     "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                     "property float z\nelement face 1\nproperty list uchar int vertex_index\n"
                                     "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n");
  Result<TriangleMesh> mesh = readPly(path);
  ASSERT_FALSE(mesh.isOk());
  expectMessageHas(mesh.status(), "range.ply: element 'face' item 0 property 'vertex_index' at line 13");
  expectMessageHas(mesh.status(), "index 9 out of range (file has 3 vertices)");
}

TEST(MeshPly, AsciiNumberBeyondItsTypeIsOutOfRangeNamingLine) {
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty double z\n"
      "element face 1\nproperty list uchar int vertex_index\nend_header\n";
  const std::string faces = "3 0 1 2\n";
  const std::string folder = freshTempFolder();
  Result<TriangleMesh> single = readPly(writeFile(folder + "f.ply", header + "0 0 0\n1 0 0\n0 1e+39 0\n" + faces));
  ASSERT_FALSE(single.isOk());
  expectMessageHas(single.status(), "f.ply: element 'vertex' item 2 property 'y' at line 12: '1e+39' is out of range");
  Result<TriangleMesh> wide = readPly(writeFile(folder + "d.ply", header + "0 0 0\n1 0 1e999\n0 1 0\n" + faces));
  ASSERT_FALSE(wide.isOk());
  expectMessageHas(wide.status(), "property 'z' at line 11: '1e999' is out of range");
  // The largest float itself is in range.
  Result<TriangleMesh> edge = readPly(writeFile(folder + "e.ply", header + "0 0 0\n3.4028235e38 0 0\n0 1 0\n" + faces));
  EXPECT_TRUE(edge.isOk()) << edge.status().toString();
}

TEST(MeshPly, BadHeaderNamesLine) {
  const std::string path = writeFile(freshTempFolder() + "hdr.ply",
                                     "ply\nformat ascii 1.0\nelement vertex 3\nproperty quaternion x\nend_header\n");
  Result<TriangleMesh> mesh = readPly(path);
  ASSERT_FALSE(mesh.isOk());
  expectMessageHas(mesh.status(), "hdr.ply: header line 4: unknown property type 'quaternion'");
}

// ------------------------------------------------------------------------------------- dispatching

TEST(MeshLoader, MissingFileNamesPath) {
  const std::string path = freshTempFolder() + "absent.obj";
  Result<TriangleMesh> mesh = loadMesh(path);
  ASSERT_FALSE(mesh.isOk());
  EXPECT_EQ(mesh.status().code(), StatusCode::IoError);
  expectMessageHas(mesh.status(), "cannot open " + path);
}

TEST(MeshLoader, FolderIsNamedAsOne) {
  const std::string folder = freshTempFolder();
  for (const std::string name : {"mesh.obj", "mesh.glb", "mesh.ply", "mesh"}) {
    std::filesystem::create_directories(folder + name);
    Result<TriangleMesh> mesh = loadMesh(folder + name);
    ASSERT_FALSE(mesh.isOk()) << name;
    EXPECT_EQ(mesh.status().code(), StatusCode::IoError) << name;
    expectMessageHas(mesh.status(), folder + name + " is a folder, not a mesh file");
  }
}

TEST(MeshLoader, UnknownExtensionIsRejected) {
  const std::string path = writeFile(freshTempFolder() + "mesh.stl", "solid x\n");
  Result<TriangleMesh> mesh = loadMesh(path);
  ASSERT_FALSE(mesh.isOk());
  EXPECT_EQ(mesh.status().code(), StatusCode::InvalidArgument);
  expectMessageHas(mesh.status(), "mesh.stl: unknown mesh file extension '.stl'");
}

TEST(MeshLoader, NonFiniteVertexNamesFileAndVertex) {
  const std::string path = writeFile(freshTempFolder() + "nan.obj", "v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n");
  Result<TriangleMesh> mesh = loadMesh(path);
  ASSERT_FALSE(mesh.isOk());
  expectMessageHas(mesh.status(), "nan.obj: vertex 1 position is not finite");
}

TEST(MeshLoader, ReportsUnreferencedAndDegenerate) {
  const std::string path = writeFile(freshTempFolder() + "junk.obj",
                                     "v 0 0 0\nv 5 5 5\nv 1 0 0\nv 0 1 0\nv 2 0 0\nf 1 3 4\nf 1 3 5\nf 1 1 3\n");
  MeshLoadReport report;
  Result<TriangleMesh> mesh = loadMesh(path, &report);
  ASSERT_TRUE(mesh.isOk()) << mesh.status().message();
  EXPECT_EQ(mesh.value().triangleCount(), 1u);
  EXPECT_EQ(report.degenerate_triangles_dropped, 2u);
  EXPECT_EQ(report.unreferenced_vertices_dropped, 2u);  // (5,5,5) never used; (2,0,0) only by a sliver
}

// A grid of n×n quads as two triangles each, in OBJ text and binary PLY.
std::pair<std::string, std::string> gridFiles(int n) {
  std::string obj, ply_body;
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) {
      const float p[3] = {float(x), float(y), float((x * 7 + y * 3) % 5) * 0.1f};
      obj += "v " + std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]) + "\n";
      ply_body.append(reinterpret_cast<const char*>(p), sizeof p);
    }
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const int a = y * (n + 1) + x, b = a + 1, c = a + n + 1, d = c + 1;
      obj += "f " + std::to_string(a + 1) + " " + std::to_string(b + 1) + " " + std::to_string(d + 1) + "\nf " +
             std::to_string(a + 1) + " " + std::to_string(d + 1) + " " + std::to_string(c + 1) + "\n";
      const int32_t t[2][3] = {{a, b, d}, {a, d, c}};
      for (const auto& tri : t) {
        ply_body.push_back(char(3));
        ply_body.append(reinterpret_cast<const char*>(tri), sizeof tri);
      }
    }
  const std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string((n + 1) * (n + 1)) +
                          "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
                          std::to_string(2 * n * n) + "\nproperty list uchar int vertex_indices\nend_header\n";
  return {obj, ply + ply_body};
}

TEST(MeshLoader, LoadsHundredThousandTriangleObjAndPly) {
  const int n = 224;  // 100352 triangles
  const auto [obj, ply] = gridFiles(n);
  const std::string folder = freshTempFolder();
  for (const std::string& path : {writeFile(folder + "grid.obj", obj), writeFile(folder + "grid.ply", ply)}) {
    const auto start = std::chrono::steady_clock::now();
    Result<TriangleMesh> mesh = loadMesh(path);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ASSERT_TRUE(mesh.isOk()) << mesh.status().message();
    EXPECT_EQ(mesh.value().triangleCount(), uint32_t(2 * n * n));
    EXPECT_EQ(mesh.value().vertexCount(), uint32_t((n + 1) * (n + 1)));
    std::cout << "[ timing   ] loadMesh(" << path.substr(folder.size()) << "): " << seconds * 1000 << " ms\n";
  }
}

}  // namespace
}  // namespace lfm

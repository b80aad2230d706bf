#pragma once
// COLMAP models for tests, written the way COLMAP writes them: binary records byte by byte
// (cameras.bin, images.bin: little-endian, layout in docs/conventions.md), and capture frames as
// a text model (cameras.txt, images.txt, an empty points3D.txt) for `colmap model_converter`.

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "offline/capture/camera.h"

namespace lfm::testing_colmap {

struct BinaryCamera {
  uint32_t id = 1;
  int32_t model_id = 1;  // PINHOLE
  uint64_t width = 64, height = 48;
  std::vector<double> params{50, 50, 32, 24};
};

struct BinaryImage {
  uint32_t id = 1;
  std::array<double, 4> qvec{1, 0, 0, 0};
  std::array<double, 3> tvec{0, 0, 0};
  uint32_t camera_id = 1;
  std::string name = "r_0.png";
  uint64_t points2d = 0;  // written as that many (x, y, point3D_id) triples of zeros
};

template <typename T>
void appendRaw(std::string* out, T value) {
  const auto bytes = std::bit_cast<std::array<char, sizeof(T)>>(value);
  out->append(bytes.data(), bytes.size());
}

inline std::string camerasBin(const std::vector<BinaryCamera>& cameras) {
  std::string out;
  appendRaw(&out, uint64_t(cameras.size()));
  for (const BinaryCamera& c : cameras) {
    appendRaw(&out, c.id);
    appendRaw(&out, c.model_id);
    appendRaw(&out, c.width);
    appendRaw(&out, c.height);
    for (double p : c.params) appendRaw(&out, p);
  }
  return out;
}

inline std::string imagesBin(const std::vector<BinaryImage>& images) {
  std::string out;
  appendRaw(&out, uint64_t(images.size()));
  for (const BinaryImage& image : images) {
    appendRaw(&out, image.id);
    for (double q : image.qvec) appendRaw(&out, q);
    for (double t : image.tvec) appendRaw(&out, t);
    appendRaw(&out, image.camera_id);
    out += image.name;
    out += '\0';
    appendRaw(&out, image.points2d);
    out.append(size_t(image.points2d) * 24, '\0');
  }
  return out;
}

inline void writeBytes(const std::filesystem::path& path, const std::string& bytes) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
}

// Unit quaternion (w, x, y, z) of a rotation matrix (row-major), by Shepperd's method: the
// largest of w², x², y², z² is taken from the diagonal, so no division is by a small number.
inline std::array<double, 4> quaternionOf(const std::array<double, 9>& m) {
  const double trace = m[0] + m[4] + m[8];
  std::array<double, 4> q{};
  if (trace >= m[0] && trace >= m[4] && trace >= m[8]) {
    const double s = 2 * std::sqrt(1 + trace);
    q = {s / 4, (m[7] - m[5]) / s, (m[2] - m[6]) / s, (m[3] - m[1]) / s};
  } else if (m[0] >= m[4] && m[0] >= m[8]) {
    const double s = 2 * std::sqrt(1 + m[0] - m[4] - m[8]);
    q = {(m[7] - m[5]) / s, s / 4, (m[1] + m[3]) / s, (m[2] + m[6]) / s};
  } else if (m[4] >= m[8]) {
    const double s = 2 * std::sqrt(1 + m[4] - m[0] - m[8]);
    q = {(m[2] - m[6]) / s, (m[1] + m[3]) / s, s / 4, (m[5] + m[7]) / s};
  } else {
    const double s = 2 * std::sqrt(1 + m[8] - m[0] - m[4]);
    q = {(m[3] - m[1]) / s, (m[2] + m[6]) / s, (m[5] + m[7]) / s, s / 4};
  }
  return q;
}

inline std::string exact(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

// Frames as COLMAP records: one camera per frame (PINHOLE, or OPENCV when it has distortion),
// image i (IMAGE_ID = CAMERA_ID = i + 1) named names[i], relative to COLMAP's image folder.
struct ColmapRecords {
  std::vector<BinaryCamera> cameras;
  std::vector<BinaryImage> images;
};

inline ColmapRecords colmapRecordsOf(const std::vector<CaptureFrame>& frames, const std::vector<std::string>& names) {
  ColmapRecords records;
  for (size_t i = 0; i < frames.size(); ++i) {
    const Camera& camera = frames[i].camera;
    const CameraIntrinsics& k = camera.intrinsics;
    BinaryCamera c;
    c.id = uint32_t(i + 1);
    c.model_id = k.hasDistortion() ? 4 : 1;  // OPENCV : PINHOLE
    c.width = k.width;
    c.height = k.height;
    c.params = {k.fx, k.fy, k.cx, k.cy};
    if (k.hasDistortion()) c.params.insert(c.params.end(), {k.k1, k.k2, k.p1, k.p2});
    records.cameras.push_back(c);
    // camera_from_world: R = rotationᵀ, t = −R · position.
    std::array<double, 9> r{};
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) r[size_t(a * 3 + b)] = camera.rotation[size_t(b * 3 + a)];
    BinaryImage image;
    image.id = c.id;
    image.camera_id = c.id;
    image.qvec = quaternionOf(r);
    for (size_t a = 0; a < 3; ++a)
      image.tvec[a] =
          -(r[a * 3] * camera.position[0] + r[a * 3 + 1] * camera.position[1] + r[a * 3 + 2] * camera.position[2]);
    image.name = names[i];
    records.images.push_back(image);
  }
  return records;
}

inline void writeColmapBinary(const std::filesystem::path& folder, const ColmapRecords& records) {
  writeBytes(folder / "cameras.bin", camerasBin(records.cameras));
  writeBytes(folder / "images.bin", imagesBin(records.images));
}

// The records as a text model in folder, with an empty points3D.txt (colmap model_converter wants
// one). Numbers with 17 significant digits, so that they read back exactly.
inline void writeColmapText(const std::filesystem::path& folder, const ColmapRecords& records) {
  std::string cameras, images;
  for (const BinaryCamera& c : records.cameras) {
    cameras += std::to_string(c.id) + (c.model_id == 4 ? " OPENCV " : " PINHOLE ") + std::to_string(c.width) + " " +
               std::to_string(c.height);
    for (double p : c.params) cameras += " " + exact(p);
    cameras += "\n";
  }
  for (const BinaryImage& image : records.images) {
    images += std::to_string(image.id);
    for (double q : image.qvec) images += " " + exact(q);
    for (double t : image.tvec) images += " " + exact(t);
    images += " " + std::to_string(image.camera_id) + " " + image.name + "\n\n";
  }
  std::filesystem::create_directories(folder);
  std::ofstream(folder / "cameras.txt", std::ios::binary) << cameras;
  std::ofstream(folder / "images.txt", std::ios::binary) << images;
  std::ofstream(folder / "points3D.txt", std::ios::binary) << "";
}

inline void writeColmapText(const std::filesystem::path& folder, const std::vector<CaptureFrame>& frames,
                            const std::vector<std::string>& names) {
  writeColmapText(folder, colmapRecordsOf(frames, names));
}

}  // namespace lfm::testing_colmap

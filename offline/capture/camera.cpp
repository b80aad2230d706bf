#include "offline/capture/camera.h"

#include <cmath>
#include <cstdio>

namespace lfm {
namespace {

using Mat3 = std::array<double, 9>;

double determinant(const Mat3& m) {
  return m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) + m[2] * (m[3] * m[7] - m[4] * m[6]);
}

// Largest |(R·Rᵀ − I)_ij|: how far the rows are from orthonormal.
double orthonormalityError(const Mat3& m) {
  double worst = 0;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      double dot = m[i * 3] * m[j * 3] + m[i * 3 + 1] * m[j * 3 + 1] + m[i * 3 + 2] * m[j * 3 + 2];
      worst = std::fmax(worst, std::fabs(dot - (i == j ? 1.0 : 0.0)));
    }
  }
  return worst;
}

// (M⁻¹)ᵀ = cofactor(M) / det(M).
Mat3 inverseTranspose(const Mat3& m) {
  double inv_det = 1.0 / determinant(m);
  return {(m[4] * m[8] - m[5] * m[7]) * inv_det, (m[5] * m[6] - m[3] * m[8]) * inv_det,
          (m[3] * m[7] - m[4] * m[6]) * inv_det, (m[2] * m[7] - m[1] * m[8]) * inv_det,
          (m[0] * m[8] - m[2] * m[6]) * inv_det, (m[1] * m[6] - m[0] * m[7]) * inv_det,
          (m[1] * m[5] - m[2] * m[4]) * inv_det, (m[2] * m[3] - m[0] * m[5]) * inv_det,
          (m[0] * m[4] - m[1] * m[3]) * inv_det};
}

std::string formatNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

// Jacobian of distortNormalised at (x, y), row-major 2×2.
std::array<double, 4> distortionJacobian(const CameraIntrinsics& k, double x, double y) {
  double r2 = x * x + y * y;
  double radial = 1 + k.k1 * r2 + k.k2 * r2 * r2;
  double slope = k.k1 + 2 * k.k2 * r2;  // d(radial)/d(r²)
  double cross = 2 * x * y * slope + 2 * k.p1 * x + 2 * k.p2 * y;
  return {radial + 2 * x * x * slope + 2 * k.p1 * y + 6 * k.p2 * x, cross, cross,
          radial + 2 * y * y * slope + 6 * k.p1 * y + 2 * k.p2 * x};
}

// Normalised undistorted (x', y') whose distortion is (xd, yd), by Newton's method from (xd, yd).
// Real lenses distort by at most tens of percent, where Newton converges in a handful of steps.
void undistortNormalised(const CameraIntrinsics& k, double xd, double yd, double* x, double* y) {
  constexpr int kMaxIterations = 20;
  constexpr double kConverged = 1e-15;
  double ux = xd, uy = yd;
  for (int i = 0; i < kMaxIterations; ++i) {
    double fx, fy;
    distortNormalised(k, ux, uy, &fx, &fy);
    double ex = fx - xd, ey = fy - yd;
    if (std::fabs(ex) + std::fabs(ey) < kConverged) break;
    std::array<double, 4> j = distortionJacobian(k, ux, uy);
    double det = j[0] * j[3] - j[1] * j[2];
    if (!(std::fabs(det) > 1e-12)) break;  // fold of the distortion: no unique inverse here
    ux -= (j[3] * ex - j[1] * ey) / det;
    uy -= (j[0] * ey - j[2] * ex) / det;
  }
  *x = ux;
  *y = uy;
}

}  // namespace

Status checkRotation(const std::array<double, 9>& rotation, const std::string& where) {
  for (double value : rotation) {
    if (!std::isfinite(value)) return invalidData(where + ": rotation part has a non-finite entry");
  }
  double error = orthonormalityError(rotation);
  if (error > kRotationTolerance) {
    return invalidData(where + ": rotation part is not orthonormal (largest |R·Rt - I| entry " + formatNumber(error) +
                       ", expected <= " + formatNumber(kRotationTolerance) +
                       "); scale and shear are not allowed in a camera pose");
  }
  // Orthonormal rows already pin |det| to 1 within the tolerance; only the sign is left to check.
  double det = determinant(rotation);
  if (det < 0) {
    return invalidData(where + ": rotation part has determinant " + formatNumber(det) +
                       ", expected +1 (a reflection is not a camera pose; check the handedness of the axes)");
  }
  return Status::ok();
}

std::array<double, 9> nearestRotation(const std::array<double, 9>& rotation) {
  // Newton iteration for the orthogonal polar factor, R ← (R + R⁻ᵀ) / 2: quadratic convergence,
  // so a matrix within 1e-4 of orthonormal reaches double precision in three or four steps.
  Mat3 r = rotation;
  for (int iteration = 0; iteration < 8; ++iteration) {
    Mat3 inv_t = inverseTranspose(r);
    double change = 0;
    for (int i = 0; i < 9; ++i) {
      double next = 0.5 * (r[i] + inv_t[i]);
      change = std::fmax(change, std::fabs(next - r[i]));
      r[i] = next;
    }
    if (change < 1e-16) break;
  }
  return r;
}

Status checkIntrinsics(const CameraIntrinsics& k, const std::string& where) {
  if (k.width == 0 || k.height == 0) {
    return invalidData(where + ": image size " + std::to_string(k.width) + "x" + std::to_string(k.height) +
                       ", expected both > 0");
  }
  if (!std::isfinite(k.fx) || !std::isfinite(k.fy) || k.fx <= 0 || k.fy <= 0) {
    return invalidData(where + ": focal length fx " + formatNumber(k.fx) + ", fy " + formatNumber(k.fy) +
                       ", expected finite and > 0 pixels");
  }
  if (!std::isfinite(k.cx) || !std::isfinite(k.cy)) {
    return invalidData(where + ": principal point is not finite");
  }
  for (double value : {k.k1, k.k2, k.p1, k.p2}) {
    if (!std::isfinite(value)) return invalidData(where + ": distortion coefficient is not finite");
  }
  return Status::ok();
}

CameraIntrinsics resizedIntrinsics(const CameraIntrinsics& intrinsics, uint32_t width, uint32_t height) {
  const double sx = double(width) / intrinsics.width, sy = double(height) / intrinsics.height;
  CameraIntrinsics resized = intrinsics;  // k1, k2, p1, p2 act on normalised coordinates: unchanged
  resized.width = width;
  resized.height = height;
  resized.fx = intrinsics.fx * sx;
  resized.cx = intrinsics.cx * sx;  // corner convention: (0, 0) and (w, h) map onto the new corners
  resized.fy = intrinsics.fy * sy;
  resized.cy = intrinsics.cy * sy;
  return resized;
}

std::array<double, 3> cameraFromWorld(const Camera& camera, const std::array<double, 3>& world) {
  const Mat3& r = camera.rotation;
  double dx = world[0] - camera.position[0];
  double dy = world[1] - camera.position[1];
  double dz = world[2] - camera.position[2];
  // rotationᵀ · d: column i of rotation is camera axis i in world space.
  return {r[0] * dx + r[3] * dy + r[6] * dz, r[1] * dx + r[4] * dy + r[7] * dz, r[2] * dx + r[5] * dy + r[8] * dz};
}

void distortNormalised(const CameraIntrinsics& k, double x, double y, double* xd, double* yd) {
  double r2 = x * x + y * y;
  double radial = 1 + k.k1 * r2 + k.k2 * r2 * r2;
  *xd = x * radial + 2 * k.p1 * x * y + k.p2 * (r2 + 2 * x * x);
  *yd = y * radial + k.p1 * (r2 + 2 * y * y) + 2 * k.p2 * x * y;
}

bool projectToPixel(const Camera& camera, const std::array<double, 3>& world, double* u, double* v) {
  std::array<double, 3> p = cameraFromWorld(camera, world);
  if (!(p[2] > 0)) return false;
  const CameraIntrinsics& k = camera.intrinsics;
  double x = p[0] / p[2], y = p[1] / p[2];
  if (k.hasDistortion()) distortNormalised(k, x, y, &x, &y);
  *u = k.fx * x + k.cx;
  *v = k.fy * y + k.cy;
  return std::isfinite(*u) && std::isfinite(*v);
}

std::array<double, 3> pixelRayDirection(const Camera& camera, double u, double v) {
  const CameraIntrinsics& k = camera.intrinsics;
  double x = (u - k.cx) / k.fx, y = (v - k.cy) / k.fy;
  if (k.hasDistortion()) undistortNormalised(k, x, y, &x, &y);
  double inv_length = 1.0 / std::sqrt(x * x + y * y + 1);
  std::array<double, 3> d{x * inv_length, y * inv_length, inv_length};
  const Mat3& r = camera.rotation;
  return {r[0] * d[0] + r[1] * d[1] + r[2] * d[2], r[3] * d[0] + r[4] * d[1] + r[5] * d[2],
          r[6] * d[0] + r[7] * d[1] + r[8] * d[2]};
}

}  // namespace lfm

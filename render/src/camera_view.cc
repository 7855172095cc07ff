// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "camera_view.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace loopbench::render::detail {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

Mat4 Multiply(const Mat4& a, const Mat4& b) {
  Mat4 m{};
  for (std::size_t r = 0; r < 4; ++r) {
    for (std::size_t c = 0; c < 4; ++c) {
      double sum = 0.0;
      for (std::size_t k = 0; k < 4; ++k) sum += a[r * 4 + k] * b[k * 4 + c];
      m[r * 4 + c] = sum;
    }
  }
  return m;
}

double Dot(Point3 a, Point3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

}  // namespace

CameraView MakeCameraView(const EgoState& ego, const CameraSpec& camera) {
  const double yaw = ego.pose.heading - camera.yaw * kDegree;  // CARLA yaw turns clockwise
  const double pitch = camera.pitch * kDegree;
  const double roll = camera.roll * kDegree;
  const Vec2 at = ego.pose.ToWorld({camera.x, -camera.y});
  const Point3 forward{std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw),
                       std::sin(pitch)};
  const Point3 right0{std::sin(yaw), -std::cos(yaw), 0.0};
  const Point3 up0{right0.y * forward.z - right0.z * forward.y,
                   right0.z * forward.x - right0.x * forward.z,
                   right0.x * forward.y - right0.y * forward.x};
  const double cr = std::cos(roll), sr = std::sin(roll);
  const Point3 right{cr * right0.x + sr * up0.x, cr * right0.y + sr * up0.y,
                     cr * right0.z + sr * up0.z};
  const Point3 up{cr * up0.x - sr * right0.x, cr * up0.y - sr * right0.y,
                  cr * up0.z - sr * right0.z};
  CameraView view;
  view.eye = {at.x, at.y, camera.z};
  const Point3& e = view.eye;
  const Mat4 look{
      right.x,    right.y,    right.z,    -Dot(right, e),  up.x, up.y, up.z, -Dot(up, e),
      -forward.x, -forward.y, -forward.z, Dot(forward, e), 0.0,  0.0,  0.0,  1.0};
  const double focal = camera.width / (2.0 * std::tan(0.5 * camera.fov * kDegree));
  // Rows are flipped (-2f/H) so that GL's first row, the one glReadPixels returns first, is
  // the image's top row, as CARLA's buffers are.
  Mat4 projection{};
  projection[0] = 2.0 * focal / camera.width;
  projection[5] = -2.0 * focal / camera.height;
  projection[10] = -(kFarPlane + kNearPlane) / (kFarPlane - kNearPlane);
  projection[11] = -2.0 * kFarPlane * kNearPlane / (kFarPlane - kNearPlane);
  projection[14] = -1.0;
  view.view_projection = Multiply(projection, look);
  const Mat4& m = view.view_projection;
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t sign = 0; sign < 2; ++sign) {
      auto& plane = view.planes[2 * i + sign];
      for (std::size_t c = 0; c < 4; ++c) {
        plane[c] = sign == 0 ? m[12 + c] + m[4 * i + c] : m[12 + c] - m[4 * i + c];
      }
    }
  }
  return view;
}

bool InView(const CameraView& view, const Bounds& b, double max_distance) {
  if (b.empty()) return false;
  for (const auto& plane : view.planes) {
    const double x = plane[0] >= 0.0 ? b.max[0] : b.min[0];
    const double y = plane[1] >= 0.0 ? b.max[1] : b.min[1];
    const double z = plane[2] >= 0.0 ? b.max[2] : b.min[2];
    if (plane[0] * x + plane[1] * y + plane[2] * z + plane[3] < 0.0) return false;
  }
  const double dx = std::max({b.min[0] - view.eye.x, 0.0, view.eye.x - b.max[0]});
  const double dy = std::max({b.min[1] - view.eye.y, 0.0, view.eye.y - b.max[1]});
  return dx * dx + dy * dy <= max_distance * max_distance;
}

std::array<float, 16> ColumnMajor(const Mat4& m) {
  std::array<float, 16> out{};
  for (std::size_t r = 0; r < 4; ++r) {
    for (std::size_t c = 0; c < 4; ++c) out[c * 4 + r] = static_cast<float>(m[r * 4 + c]);
  }
  return out;
}

double DepthFromBuffer(float value) {
  const double ndc = 2.0 * value - 1.0;
  const double z =
      2.0 * kFarPlane * kNearPlane / (kFarPlane + kNearPlane - ndc * (kFarPlane - kNearPlane));
  return std::min(z, kFarPlane);
}

}  // namespace loopbench::render::detail

// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// One camera's view of the world (no GL): shared by the camera and visibility renderers, so that
// both rasterise the same pixels.
#pragma once

#include <array>

#include "loopbench/render/camera_renderer.h"

#include "scene_geometry.h"

namespace loopbench::render::detail {

constexpr double kNearPlane = 0.25;   ///< m; cameras sit on the roof, nothing nearer matters.
constexpr double kFarPlane = 1000.0;  ///< m; CARLA's depth camera saturates at 1000 m too.

using Mat4 = std::array<double, 16>;  ///< Row-major.

/// Where one camera is and what it sees, in the world frame.
struct CameraView {
  Point3 eye;
  /// Clip coordinates of a world point; rows flipped so that GL's first row is the image's top.
  Mat4 view_projection{};
  std::array<std::array<double, 4>, 6> planes{};  ///< a x + b y + c z + d >= 0 inside.
};

/// The view of `camera` (CARLA's vehicle frame: x forward, y right, yaw clockwise) on `ego`.
CameraView MakeCameraView(const EgoState& ego, const CameraSpec& camera);

/// True when the box meets the view's frustum within `max_distance` (horizontally) of the eye.
bool InView(const CameraView& view, const Bounds& box, double max_distance);

/// The view-projection matrix as glUniformMatrix4fv wants it (column-major floats).
std::array<float, 16> ColumnMajor(const Mat4& m);

/// Metres along the camera axis of a depth-buffer value in [0, 1] (at most kFarPlane).
double DepthFromBuffer(float value);

}  // namespace loopbench::render::detail

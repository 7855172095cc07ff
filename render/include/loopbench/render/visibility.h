// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// Visibility ground truth from an instance render: per camera and actor of interest, how many
// of the actor's pixels the camera sees and how many it would see with nothing in the way.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "loopbench/common/camera.h"
#include "loopbench/render/camera_renderer.h"
#include "loopbench/routes/road_network.h"

namespace loopbench::render {

/// One actor as one camera sees it.
struct ActorVisibility {
  ActorId id;
  /// Pixels of the actor in the full scene (town, props, every actor): what the camera sees.
  std::int64_t visible_pixels{0};
  /// Pixels of the actor drawn alone: its silhouette in the image, 0 when outside the view.
  std::int64_t total_pixels{0};
  /// visible / total; 0 when total is 0.
  double fraction{0.0};
};

/// The actors of interest as one camera sees them, in the order they were asked for.
struct CameraVisibility {
  std::string camera;
  std::vector<ActorVisibility> actors;
};

/// Renders instance images with the cameras' geometry (the same static town as CameraRenderer
/// for the same network and seed, the same actor meshes and the same projection): once with
/// everything, each actor of interest in its own id colour and all else in the background id,
/// and once per actor of interest inside the view with that actor alone. Has its own OSMesa
/// context. Deterministic. Not thread-safe; one per thread.
class VisibilityRenderer {
 public:
  /// Builds the static scene. @throws std::runtime_error when OSMesa cannot create a context.
  explicit VisibilityRenderer(const routes::RoadNetwork& network,
                              const CameraRendererOptions& options = {});
  ~VisibilityRenderer();
  VisibilityRenderer(const VisibilityRenderer&) = delete;
  VisibilityRenderer& operator=(const VisibilityRenderer&) = delete;

  /// Per camera of `rig` (checked as CheckRig does), the visibility of each actor in
  /// `snapshot.actors` whose id is in `targets` (ids not in the snapshot are left out). Only
  /// image size and field of view of a camera matter: an instance image costs about a tenth of
  /// a colour image at the same size, plus one small pass per target inside the view.
  std::vector<CameraVisibility> Measure(const SceneSnapshot& snapshot,
                                        const std::vector<CameraSpec>& rig,
                                        const std::vector<ActorId>& targets);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace loopbench::render

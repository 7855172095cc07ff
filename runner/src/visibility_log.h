// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// `loopbench run --visibility`: per tick, camera and scenario actor, the instance render's
// visible and total pixels and the 2D line of sight from the camera, as routes/<id>.visibility.csv.
#pragma once

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "loopbench/common/camera.h"
#include "loopbench/render/camera_renderer.h"
#include "loopbench/render/visibility.h"
#include "loopbench/routes/road_network.h"

namespace loopbench::runner {

/// Writes one episode's visibility ground truth. The rig is Bench2Drive's six cameras at
/// 400 x 225 (their poses and fields of view; the fractions do not need full resolution); the
/// actors of interest are the non-background actors (scenario and scripted actors), the
/// occluders are the town, its props and every actor. Not thread-safe.
class VisibilityLog {
 public:
  /// @throws std::runtime_error when the file cannot be written or OSMesa cannot start.
  VisibilityLog(const std::filesystem::path& file, const routes::RoadNetwork& network,
                std::uint64_t town_seed);
  /// Rows for the world in `snapshot` at `tick`; `names` gives the scenario's actor names.
  void Write(Tick tick, const render::SceneSnapshot& snapshot,
             const std::vector<std::pair<ActorId, std::string>>& names);

 private:
  std::ofstream out_;
  std::unique_ptr<render::VisibilityRenderer> renderer_;
  std::vector<CameraSpec> rig_;
};

}  // namespace loopbench::runner

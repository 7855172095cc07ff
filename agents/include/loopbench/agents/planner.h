// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "loopbench/agents/observation.h"
#include "loopbench/common/camera.h"
#include "loopbench/common/control.h"

namespace loopbench::agents {

/// A planner: observation in, CARLA-style control out, once per 20 Hz tick.
/// A planner may throw from Step; the runner ends that route as "Failed - Agent crashed".
class Planner {
 public:
  virtual ~Planner() = default;
  /// Called before the first Step of every route with the route's agent seed.
  virtual void Reset(std::uint64_t seed) = 0;
  virtual VehicleControl Step(const Observation& observation) = 0;
  /// True when the planner reads privileged information (object list, lights, dense route).
  virtual bool privileged() const = 0;
  /// The cameras the planner wants in Observation::cameras (default: none). Asked once per
  /// route, before Reset; IMU, GNSS and speedometer are always given.
  virtual SensorRequest sensors() const { return {}; }
  /// Memory the planner lends the harness for its cameras' BGRA pixels, so that the renderer
  /// reads back straight to where the planner reads them (an external process's shared memory)
  /// and no copy is made. Default: none, and the pixels come in CameraImage::bgra.
  /// Otherwise one span per camera of sensors(), in that order, each width*height*4 bytes.
  /// Asked after each Reset; the spans stay valid until the next Reset. When the harness uses
  /// them, the images in Observation::cameras have an empty `bgra` and camera i's pixels of
  /// the tick are in span i. The harness writes a tick's pixels only between two Steps, never
  /// during one, so one buffer per camera suffices; the planner must not write to them.
  virtual std::vector<std::span<std::byte>> ImageBuffers() { return {}; }
};

/// Names of the built-in planners, sorted.
std::vector<std::string> BuiltInPlannerNames();

/// The planner an `--agent` value names:
/// - a built-in name (`expert`, `lane-follow`, ...; BuiltInPlannerNames());
/// - a shared-library plugin: a path ending in `.so`, optionally `path.so:CONFIG` where CONFIG
///   is handed to the plugin's create() (see loopbench/agents/plugin_abi.h);
/// - an external process: `cmd:COMMAND`, run by /bin/sh, speaking docs/planner_protocol.md.
/// Plugins are loaded and processes started (and their handshake done) here, so a bad agent
/// stops a run before any route is simulated.
/// @throws InputError saying which part is wrong and what to do: unknown name, missing plugin
/// file, missing entry symbol, wrong ABI version, a command that does not start or does not
/// answer the handshake.
std::unique_ptr<Planner> MakePlanner(std::string_view name);

}  // namespace loopbench::agents

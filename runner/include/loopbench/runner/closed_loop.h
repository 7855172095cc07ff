// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "loopbench/agents/planner.h"
#include "loopbench/common/trace.h"
#include "loopbench/metrics/criteria.h"
#include "loopbench/runner/episode.h"

namespace loopbench::runner {

/// The planner threw from Reset: Bench2Drive's "Failed - Agent couldn't be set up".
class AgentSetupError : public std::runtime_error {
  using std::runtime_error::runtime_error;
};
/// The planner's sensor request is invalid: "Failed - Agent's sensors were invalid".
class AgentSensorError : public AgentSetupError {
  using AgentSetupError::AgentSetupError;
};
/// The planner threw from Step or returned an invalid control: "Failed - Agent crashed".
class AgentError : public std::runtime_error {
  using std::runtime_error::runtime_error;
};
/// The route's scenario cannot be set up on its map (a placement, lane or spawn that does not
/// resolve): the route is recorded as not run, with the reason.
class ScenarioRefusedError : public std::runtime_error {
  using std::runtime_error::runtime_error;
};
/// The simulator failed (SUMO refused to start or errored mid-step): "Failed - Simulation crashed".
class SimulationError : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Pictures of a route for people (`loopbench run --video`), written by the loop as it drives:
/// <dir>/<stem>.avi, one mosaic frame per tick (the six Bench2Drive cameras, the BEV, and speed,
/// command and infractions overlaid), and <dir>/<stem>_infraction_<tick>.png on each tick that
/// registers a new infraction. Off when `dir` is empty. Scores do not depend on it.
struct VideoOptions {
  std::filesystem::path dir;  ///< Folder of the files; empty: no video.
  std::string stem;           ///< File name stem (the route's results file stem).
  std::string planner;        ///< Planner name shown in the overlay.
  int camera_width{320};      ///< pixels per camera of the video's rig.
  int camera_height{180};     ///< pixels.
  int bev_size{360};          ///< pixels, square, 0.25 m per pixel.
  /// Visibility ground truth (`loopbench run --visibility`, docs/dos.md): per tick, camera and
  /// scenario actor, visible / total instance pixels and the 2D line of sight. Empty: off.
  std::filesystem::path visibility_file;
};

/// The closed loop of one episode: the world (and through it the process's one SUMO), the
/// scripted actors, the planner's navigation state, the recorded trace and the criteria.
/// RunEpisode drives it to the end; benchmarks drive it tick by tick. At most one exists per
/// process at a time, as for sim::World. Not thread-safe.
class ClosedLoop {
 public:
  /// Starts the world and resets the planner with the episode's agent seed.
  /// @throws SimulationError or AgentSetupError.
  ClosedLoop(const PreparedEpisode& episode, agents::Planner& planner,
             const metrics::CriteriaParams& criteria = {});
  /// As above, also writing the route's video and infraction stills. The OSMesa context the
  /// cameras need is created here, in the calling (worker) process, only when the planner asks
  /// for cameras or the video is on; failing to create it is a SimulationError that says so
  /// ("Failed - Simulation crashed": the harness, not the planner, could not give the sensors).
  /// @throws SimulationError, AgentSensorError or AgentSetupError.
  ClosedLoop(const PreparedEpisode& episode, agents::Planner& planner,
             const metrics::CriteriaParams& criteria, const VideoOptions& video);
  ~ClosedLoop();
  ClosedLoop(const ClosedLoop&) = delete;
  ClosedLoop& operator=(const ClosedLoop&) = delete;

  /// One 0.05 s tick, in Bench2Drive's order: observe, plan, apply the control and step the
  /// world, then record the tick and evaluate the criteria. Returns why the route ends now, or
  /// kNone. @throws AgentError or SimulationError; the trace keeps every completed tick.
  metrics::EndReason Tick();

  /// The observation the planner would get now (advances the route navigator, as Tick does).
  /// Cameras the planner asked for are rendered from the world as it is now; their pointers
  /// stay valid until the next Observe or Tick.
  agents::Observation Observe();

  const Trace& trace() const;
  const metrics::RouteEvaluator& evaluator() const;
  /// Every actor but the ego now, sorted by id.
  const std::vector<ActorView>& actors() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace loopbench::runner

// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <vector>

#include "loopbench/agents/sensors.h"
#include "loopbench/common/camera.h"
#include "loopbench/common/route.h"
#include "loopbench/common/time.h"
#include "loopbench/common/trace.h"
#include "loopbench/common/world_view.h"

namespace loopbench::agents {

/// What a planner sees on one tick. Pointers are non-owning and valid for the call only.
struct Observation {
  Tick tick{0};
  double time{0.0};  ///< s of simulated time.
  EgoState ego;

  /// Bench2Drive's RoutePlanner(4 m, 50 m) output: the next target point (world frame) and
  /// its navigation command.
  Vec2 target_point;
  RoadOption command{RoadOption::kLaneFollow};
  /// The global plan downsampled as Bench2Drive does (50 m, plus every road-option change).
  const std::vector<RoutePoint>* global_plan{nullptr};

  // Sensors (Bench2Drive's rig). IMU, GNSS and speedometer are always given (FillEgoSensors);
  // cameras only as the planner's sensors() asked, in the order it asked.
  ImuReading imu;
  GnssReading gnss;
  double speed{0.0};  ///< m/s, CARLA's speedometer: velocity along the heading.
  /// One per requested camera, same order as SensorRequest::cameras; empty when none were
  /// asked for or the harness renders no cameras.
  std::vector<const CameraImage*> cameras;

  // Privileged information: filled only for planners that declare privileged() (the results
  // record that they did, as leaderboards mark privileged methods).
  const DenseRoute* dense_route{nullptr};
  const std::vector<ActorView>* actors{nullptr};
  const std::vector<StopLine>* stop_lines{nullptr};
  const std::vector<SignalState>* signals{nullptr};  ///< One per stop line.
  /// Stop signs on the route: their trigger volumes (where a full stop is due).
  const std::vector<StopSign>* stop_signs{nullptr};
};

/// Fills imu, gnss and speed from observation.ego.
void FillEgoSensors(Observation& observation, const GeoReference& reference = {});

/// The target point in Bench2DriveZoo's ego frame: x right, y forward, metres.
Vec2 TargetPointInEgoFrame(const Observation& observation);

/// The navigation command as the Bench2DriveZoo baselines feed it to their networks:
/// `cmd = value; if cmd < 0: cmd = 4; cmd -= 1`, i.e. 0 LEFT, 1 RIGHT, 2 STRAIGHT,
/// 3 LANEFOLLOW, 4 CHANGELANELEFT, 5 CHANGELANERIGHT (the index of its one-hot of size 6).
int CommandIndex(RoadOption command);

}  // namespace loopbench::agents

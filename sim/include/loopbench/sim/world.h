// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "loopbench/common/control.h"
#include "loopbench/common/time.h"
#include "loopbench/common/world_view.h"
#include "loopbench/sim/ego_model.h"

namespace loopbench::sim {

/// Everything a World needs to start; fixed for its lifetime.
struct WorldParams {
  std::filesystem::path net_file;  ///< SUMO .net.xml; the world frame is its frame.
  std::uint64_t seed{0};           ///< Traffic seed (SUMO --seed and spawn choices).
  Pose2 ego_start;                 ///< Ego box centre at tick 0.
  double ego_start_speed{0.0};     ///< m/s.
  EgoModelParams ego;
  int background_vehicles{0};     ///< SUMO vehicles kept alive on the net.
  double background_radius{0.0};  ///< m; > 0 spawns background only within it of ego_start.
};

/// A scripted actor the scenario drives pose by pose (it is mirrored into SUMO each tick).
struct ScriptedActorSpec {
  ActorKind kind{ActorKind::kVehicle};
  Pose2 pose;
  double length{4.5};  ///< m.
  double width{1.9};   ///< m.
};

/// The simulated world of one episode: ego, SUMO background traffic, scripted actors, contacts.
/// Owns the process's one libsumo simulation: at most one World exists at a time (checked).
/// Not thread-safe.
class World {
 public:
  /// Starts SUMO on the net and spawns the background traffic.
  /// @throws std::runtime_error when SUMO refuses the net or a World already exists.
  explicit World(const WorldParams& params);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Adds an actor whose pose the caller sets each tick with SetActorPose.
  ActorId AddScriptedActor(const ScriptedActorSpec& spec);
  /// Sets a scripted actor's pose and velocity for the next Step.
  void SetActorPose(ActorId id, const Pose2& pose, Vec2 velocity);
  void RemoveActor(ActorId id);
  /// Adds a SUMO-driven vehicle (background = true) on the lane nearest `pose` (box centre),
  /// starting at `speed` m/s on a seeded random route from there. Unlike the background
  /// traffic it is not replaced when it arrives. Takes effect in the next Step.
  /// @throws std::runtime_error when no lane is near `pose`.
  ActorId AddTrafficVehicle(const Pose2& pose, double speed);

  /// One tick: applies `control` to the ego, mirrors ego and scripted actors into SUMO, steps
  /// SUMO by one tick, then collects the contacts that began.
  void Step(const VehicleControl& control);

  Tick tick() const;
  const EgoState& ego() const;
  /// Every actor but the ego, sorted by id.
  const std::vector<ActorView>& actors() const;
  /// Contacts of the ego that began during the last Step, sorted by actor id.
  const std::vector<ContactEvent>& new_contacts() const;
  /// State of a signal link now (SUMO's program), kOff when unknown.
  SignalState Signal(const std::string& signal_id, int link_index) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace loopbench::sim

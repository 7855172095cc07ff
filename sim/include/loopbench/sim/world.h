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
#include "loopbench/sim/actors.h"
#include "loopbench/sim/controllers.h"
#include "loopbench/sim/ego_model.h"

namespace loopbench::sim {

/// How the SUMO background traffic is kept.
enum class BackgroundMode {
  /// `background_vehicles` cars on seeded random routes anywhere on the net (or near the ego
  /// start), topped up as they arrive. The default.
  kRandom,
  /// Bench2Drive's BackgroundActivity near the ego (scenario-catalogue.md 1.4): 2 cars ahead
  /// and 2 behind in each lane of the ego's road (spawned 15 m apart; ahead they slow from
  /// r_min = 30 m + 1.7 s * v_ego to a stop at r_max = 45 m + 1.7 s * v_ego, behind they go up
  /// to 200 % to catch up), opposite-lane sources 80 m ahead (a car whenever the last is 40 m
  /// away, removed 80 m behind), junction-entry sources 40 m up each other entry when the ego
  /// comes within 30 m + 1.5 s * v_ego of a junction (80 % active, every 15 m, at most 6 cars).
  /// `background_vehicles` is ignored. Needs `ego_route` for the ego's road (without it, the
  /// edge the ego is on).
  kBench2Drive,
};

/// Everything a World needs to start; fixed for its lifetime.
struct WorldParams {
  std::filesystem::path net_file;  ///< SUMO .net.xml; the world frame is its frame.
  std::uint64_t seed{0};           ///< Traffic seed (SUMO --seed and spawn choices).
  Pose2 ego_start;                 ///< Ego box centre at tick 0.
  double ego_start_speed{0.0};     ///< m/s.
  EgoModelParams ego;
  int background_vehicles{0};     ///< SUMO vehicles kept alive on the net.
  double background_radius{0.0};  ///< m; > 0 spawns background only within it of ego_start.
  /// Optional: the ego's planned path (e.g. the dense route's positions). SUMO then knows the
  /// links the ego will take, and traffic on minor roads yields to it at junctions.
  std::vector<Vec2> ego_route;
  BackgroundMode background_mode{BackgroundMode::kRandom};
  /// Parking slots (centre, heading along the lane; e.g. routes::RoadNetwork::ParkingSlots).
  /// RouteScenario's parked cars: a static kParkedCar in each slot within 100 m of
  /// `ego_route` (every slot without one), spawned once the ego is within 450 m; a scripted
  /// actor added within 10 m of a slot takes its place. Empty: no parked cars.
  std::vector<Pose2> parking_slots;
  /// SUMO persons kept walking the sidewalks and crossings within about 120 m of the ego (on
  /// nets with sidewalks), seeded; read back as kPedestrian actors. 0: none.
  int background_pedestrians{0};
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
  /// The same with SUMO's fastest route to the lane nearest `destination` instead of a random
  /// one. @throws std::runtime_error when no lane is near either or no route joins them.
  ActorId AddTrafficVehicle(const Pose2& pose, double speed, Vec2 destination);

  /// Adds a scripted actor or prop (any ActorSubtype) whose pose the caller or a controller
  /// sets each tick. It is mirrored into SUMO so that traffic reacts to it; background vehicles
  /// it lands on are removed.
  /// @throws InputError (file: the net, place: the actor's name) when its centre is off the map
  /// (further than spec.max_distance_off_lane from every lane) or its footprint overlaps the ego
  /// or another scripted actor.
  ActorId AddActor(const ActorSpec& spec);
  /// Opens the door on `side` (the footprint widens by the spec's door_extent on that side) or
  /// shuts it (DoorSide::kNone). @throws std::invalid_argument when `id` is not scripted.
  void SetDoor(ActorId id, DoorSide side);
  /// Switches an actor's emergency lights. @throws std::invalid_argument when not scripted.
  void SetLights(ActorId id, bool on);
  /// The actor with this id after the last Step or change, or nullptr.
  const ActorView* FindActor(ActorId id) const;

  /// Adds a controller, started now with a seed drawn from the world's; stepped every tick in
  /// the order added. Returns it for queries (finished()); the world owns it.
  Controller& AddController(std::unique_ptr<Controller> controller);
  /// Stops (a flow removes its actors) and destroys a controller added before.
  void RemoveController(const Controller& controller);

  /// Holds every link of traffic light `signal_id` in its current state, with link
  /// `link_index` forced to `state` (kRed, kYellow or kGreen), until ReleaseSignal
  /// (scenario_runner's TrafficLightFreezer). @throws std::invalid_argument for an unknown
  /// light, link or kOff.
  void FreezeSignal(const std::string& signal_id, int link_index, SignalState state);
  /// Holds the whole light in its current state.
  void FreezeSignal(const std::string& signal_id);
  /// Gives a frozen light back to its SUMO program. No effect when not frozen.
  void ReleaseSignal(const std::string& signal_id);
  /// The traffic lights of the net, sorted.
  std::vector<std::string> SignalIds() const;

  // Bench2Drive's BackgroundActivity hooks (scenario-catalogue.md 1.4), on SUMO's traffic.
  /// SetMaxSpeed: caps every background vehicle at `speed` m/s; 0 lifts the cap.
  void SetBackgroundMaxSpeed(double speed);
  /// LeaveSpaceInFront: removes background vehicles ahead of the ego in its lane closer than
  /// `space` m (bumper to bumper).
  void LeaveSpaceInFront(double space);
  /// HandleJunctionScenario's extend_road_exit: the background road cars ahead of the ego keep
  /// `space` m further away (added to BackgroundActivity's r_min and r_max) until set back to 0.
  void ExtendRoadExit(double space);
  /// StopFrontVehicles / StartFrontVehicles (front = true) and the Back variants: holds the
  /// background vehicles ahead of (behind) the ego on its road, within 100 m, at speed 0.
  void StopVehicles(bool front, bool stop);
  /// RemoveRoadLane / ReAddRoadLane: removes the background vehicles on SUMO lane `lane_id`
  /// and keeps it free of them until reopened.
  void CloseLaneToBackground(const std::string& lane_id, bool closed);
  /// HandleJunctionScenario(clear_junction): removes background vehicles within `radius` m of
  /// `centre`.
  void ClearBackground(Vec2 centre, double radius);
  /// HandleJunctionScenario(stop_entries): holds (or releases) the background vehicles within
  /// `radius` m of `centre` that are not on the ego's road at speed 0.
  void FreezeEntries(Vec2 centre, double radius, bool frozen);
  /// SwitchRouteSources: stops (or restarts) topping the background traffic up (in the
  /// kBench2Drive mode: the road and junction-entry sources).
  void SetBackgroundSpawning(bool on);
  /// ChangeOppositeBehavior(active): switches the kBench2Drive mode's opposite-lane sources.
  void SetOppositeBackground(bool on);

  /// One tick: applies `control` to the ego, steps the controllers, mirrors ego and scripted
  /// actors into SUMO, steps SUMO by one tick, then collects the contacts that began.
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

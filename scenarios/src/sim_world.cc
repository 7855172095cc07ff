// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/scenarios/sim_world.h"

#include <map>
#include <set>

#include "loopbench/sim/actors.h"
#include "loopbench/sim/world.h"

namespace loopbench::scenarios {

namespace {

ActorSubtype SubtypeOf(const std::string& model) {
  static const std::map<std::string, ActorSubtype> kSubtypes = {
      {"car", ActorSubtype::kCar},
      {"parked_car", ActorSubtype::kCar},
      {"van", ActorSubtype::kVan},
      {"truck", ActorSubtype::kTruck},
      {"bus", ActorSubtype::kBus},
      {"police", ActorSubtype::kEmergency},
      {"ambulance", ActorSubtype::kEmergency},
      {"firetruck", ActorSubtype::kEmergency},
      {"bicycle", ActorSubtype::kBicycle},
      {"pedestrian", ActorSubtype::kPedestrian},
      {"cone", ActorSubtype::kCone},
      {"barrier", ActorSubtype::kBarrier},
      {"warning_sign", ActorSubtype::kWarningSign},
      {"warning_accident", ActorSubtype::kWarningSign},
      {"warning_construction", ActorSubtype::kWarningSign},
  };
  const auto it = kSubtypes.find(model);
  return it == kSubtypes.end() ? ActorSubtype::kOther : it->second;
}

/// Radius of a junction for HandleJunctionScenario, m.
constexpr double kJunctionRadius = 25.0;

class SimWorld : public ScenarioWorld {
 public:
  SimWorld(sim::World& world, const routes::RoadNetwork& network)
      : world_(world), network_(network) {}

  ActorId Spawn(const ActorSpawn& spawn) override {
    sim::ActorSpec spec = sim::ActorSpec::Of(SubtypeOf(spawn.model), spawn.pose, spawn.name);
    spec.kind = spawn.kind;  // a parked car stays a vehicle for the collision criteria
    spec.length = spawn.length;
    spec.width = spawn.width;
    spec.lights_on = spawn.lights_on;
    return world_.AddActor(spec);
  }
  void Move(ActorId id, const Pose2& pose, Vec2 velocity) override {
    world_.SetActorPose(id, pose, velocity);
  }
  void Remove(ActorId id) override { world_.RemoveActor(id); }
  const std::vector<ContactEvent>& NewContacts() const override { return world_.new_contacts(); }
  void OverrideSignal(const std::string& signal_id, int link_index, SignalState state) override {
    world_.FreezeSignal(signal_id, link_index,
                        state == SignalState::kOff ? SignalState::kRed : state);
    frozen_.insert(signal_id);
  }
  void ReleaseSignals() override {
    for (const auto& signal : frozen_) world_.ReleaseSignal(signal);
    frozen_.clear();
  }
  void SetDoor(ActorId id, bool left, bool open) override {
    world_.SetDoor(id, open ? (left ? DoorSide::kLeft : DoorSide::kRight) : DoorSide::kNone);
  }

  void Background(const BackgroundHook& hook) override {
    const auto number = [&](const char* key, double fallback) {
      const auto it = hook.numbers.find(key);
      return it == hook.numbers.end() ? fallback : it->second;
    };
    const auto flag = [&](const char* key) {
      const auto it = hook.words.find(key);
      return it != hook.words.end() && it->second == "true";
    };
    const std::string& name = hook.name;
    if (name == "set_max_speed") {
      world_.SetBackgroundMaxSpeed(number("speed", 0.0) / 3.6);  // km/h, as CARLA's hook
    } else if (name == "leave_space_in_front") {
      world_.LeaveSpaceInFront(number("distance", 0.0));
    } else if (name == "stop_front_vehicles" || name == "start_front_vehicles") {
      world_.StopVehicles(true, name.starts_with("stop"));
    } else if (name == "stop_back_vehicles" || name == "start_back_vehicles") {
      world_.StopVehicles(false, name.starts_with("stop"));
    } else if (name == "remove_road_lane") {
      const auto lane = EgoLane(hook.words.contains("lane") ? hook.words.at("lane") : "route");
      if (!lane.empty()) {
        world_.CloseLaneToBackground(lane, true);
        closed_.insert(lane);
      }
    } else if (name == "readd_road_lane") {
      Reopen();
    } else if (name == "handle_junction") {
      const Vec2 centre = hook.points.contains("junction") ? hook.points.at("junction")
                                                           : world_.ego().pose.position;
      if (flag("clear_junction")) world_.ClearBackground(centre, kJunctionRadius);
      // clear_ego_entry: the background cars ahead of the ego in its lane up to the junction
      // (left there, they wait in the ego's way for the flow that never yields).
      if (flag("clear_ego_entry")) {
        world_.LeaveSpaceInFront(Distance(world_.ego().pose.position, centre));
      }
      if (flag("stop_entries")) {
        world_.FreezeEntries(centre, 2 * kJunctionRadius, true);
        frozen_entries_.push_back(centre);
      }
      // extend_road_exit: the road cars ahead keep that much further away (sim's BA model).
      if (number("extend_road_exit", 0.0) > 0.0) {
        world_.ExtendRoadExit(number("extend_road_exit", 0.0));
      }
    } else if (name == "switch_route_sources") {
      world_.SetBackgroundSpawning(hook.words.contains("enabled") &&
                                   hook.words.at("enabled") == "true");
    } else if (name == "change_opposite_behavior") {
      // The kBench2Drive background's opposite-lane sources (distances not modelled).
      if (hook.words.contains("active")) {
        world_.SetOppositeBackground(hook.words.at("active") == "true");
      }
    } else if (name == "leave_crossing_space") {
      if (hook.points.contains("point")) world_.ClearBackground(hook.points.at("point"), 20.0);
    } else if (name == "reset") {
      world_.SetBackgroundMaxSpeed(0.0);
      world_.ExtendRoadExit(0.0);
      world_.StopVehicles(true, false);
      world_.StopVehicles(false, false);
      world_.SetBackgroundSpawning(true);
      world_.SetOppositeBackground(true);
      for (const Vec2& centre : frozen_entries_) {
        world_.FreezeEntries(centre, 2 * kJunctionRadius, false);
      }
      frozen_entries_.clear();
      Reopen();
    }
    // change_road_behavior: nothing in sim yet.
  }

 private:
  std::string EgoLane(const std::string& which) const {
    const auto nearest = network_.NearestLane(world_.ego().pose, routes::LaneType::kDriving);
    if (!nearest) return "";
    const routes::Lane& lane = network_.lanes()[static_cast<size_t>(nearest->lane)];
    if (which == "route") return lane.id;
    const int index = network_.FindLane(lane.edge_id + "_" +
                                        std::to_string(lane.index + (which == "left" ? 1 : -1)));
    return index < 0 ? "" : network_.lanes()[static_cast<size_t>(index)].id;
  }
  void Reopen() {
    for (const auto& lane : closed_) world_.CloseLaneToBackground(lane, false);
    closed_.clear();
  }

  sim::World& world_;
  const routes::RoadNetwork& network_;
  std::set<std::string> frozen_;
  std::set<std::string> closed_;
  std::vector<Vec2> frozen_entries_;
};

}  // namespace

std::unique_ptr<ScenarioWorld> MakeSimWorld(sim::World& world, const routes::RoadNetwork& network) {
  return std::make_unique<SimWorld>(world, network);
}

}  // namespace loopbench::scenarios

// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "scenario_schema.h"

namespace loopbench::scenarios {

namespace {
const std::set<std::string> kStates = {"red", "yellow", "green", "off", "normal"};
}  // namespace

const std::vector<BehaviourSpec>& BehaviourSpecs() {
  using K = Behaviour::Kind;
  using T = ArgType;
  static const std::vector<BehaviourSpec> kSpecs = {
      {"sequence", K::kSequence, {}},
      {"parallel", K::kParallel, {}},
      {"race", K::kRace, {}},
      {"wait", K::kWait, {}},
      {"appear", K::kAppear, {}},
      {"remove", K::kRemove, {}},
      {"stop", K::kStop, {}},
      {"keep_velocity",
       K::kKeepVelocity,
       {{"actor", T::kActors, true},
        {"speed", T::kNumber, true},
        {"distance", T::kNumber},
        {"duration", T::kNumber}}},
      {"drive",
       K::kDrive,
       {{"actor", T::kActors, true},
        {"speed", T::kNumber, true},
        {"distance", T::kNumber},
        {"duration", T::kNumber},
        {"target", T::kPoint},
        {"lateral", T::kNumber},
        {"accel", T::kNumber},
        {"brake_for_ego", T::kWord, false, {"true", "false"}},
        {"ignore_lights", T::kWord, false, {"true", "false"}}}},
      {"cut_in",
       K::kCutIn,
       {{"actor", T::kActors, true},
        {"direction", T::kWord, true, {"left", "right"}},
        {"speed", T::kNumber},
        {"speed_ego_percent", T::kNumber},
        {"same_lane_time", T::kNumber},
        {"change_time", T::kNumber},
        {"other_lane_time", T::kNumber},
        {"then_speed", T::kNumber},
        {"then_distance", T::kNumber},
        {"accel", T::kNumber}}},
      {"sync_arrival",
       K::kSyncArrival,
       {{"actor", T::kActors, true},
        {"actor_target", T::kPoint, true},
        {"ego_target", T::kPoint, true},
        {"end_distance", T::kNumber}}},
      {"chase_ego",
       K::kChaseEgo,
       {{"actor", T::kActors, true},
        {"speed_over_ego", T::kNumber, true},
        {"detection", T::kNumber}}},
      {"actor_flow",
       K::kActorFlow,
       {{"source", T::kPoint, true},
        {"sink", T::kPoint, true},
        {"speed", T::kNumber, true},
        {"gap", T::kGap, true},
        {"prefill", T::kWord, false, {"true", "false"}},
        {"kind", T::kWord, false, {"vehicle", "bicycle"}},
        {"brakes", T::kWord, false, {"true", "false"}},
        {"lateral", T::kNumber},
        {"max_actors", T::kNumber}}},
      {"open_door",
       K::kOpenDoor,
       {{"actor", T::kActors, true}, {"side", T::kWord, false, {"left", "right"}}}},
      {"traffic_lights",
       K::kTrafficLights,
       {{"junction", T::kNumber},
        {"ego", T::kWord, true, kStates},
        {"others", T::kWord, true, kStates},
        {"source", T::kPoint},
        {"source_state", T::kWord, false, kStates},
        {"duration", T::kNumber}}},
      {"background", K::kBackground, {}},
      {"control_noise",
       K::kControlNoise,
       {{"points", T::kPoints, true},
        {"radius", T::kNumber},
        {"throttle_mean", T::kNumber},
        {"throttle_std", T::kNumber},
        {"steer_mean", T::kNumber},
        {"steer_std", T::kNumber}}},
      {"criterion", K::kCriterion, {{"wrong_direction", T::kWord, true, {"on", "off"}}}},
  };
  return kSpecs;
}

const BehaviourSpec* FindBehaviour(const std::string& name) {
  for (const auto& spec : BehaviourSpecs()) {
    if (name == spec.name) return &spec;
  }
  return nullptr;
}

const std::vector<HookSpec>& HookSpecs() {
  using T = ArgType;
  const std::set<std::string> flag = {"true", "false"};
  static const std::vector<HookSpec> kHooks = {
      {"leave_space_in_front", {{"distance", T::kNumber, true}}},
      {"change_road_behavior",
       {{"num_front", T::kNumber},
        {"num_back", T::kNumber},
        {"spawn_distance", T::kNumber},
        {"extra_space", T::kNumber}}},
      {"set_max_speed", {{"speed", T::kNumber, true}}},
      {"remove_road_lane", {{"lane", T::kWord, true, {"route", "right", "left"}}}},
      {"readd_road_lane", {{"offset", T::kNumber, true}}},
      {"change_opposite_behavior",
       {{"active", T::kWord, false, flag},
        {"source_distance", T::kNumber},
        {"spawn_distance", T::kNumber}}},
      {"handle_junction",
       {{"clear_junction", T::kWord, false, flag},
        {"clear_ego_entry", T::kWord, false, flag},
        {"remove_entries", T::kWord, false, flag},
        {"remove_exits", T::kWord, false, flag},
        {"stop_entries", T::kWord, false, flag},
        {"extend_road_exit", T::kNumber}}},
      {"switch_route_sources", {{"enabled", T::kWord, true, flag}}},
      {"stop_front_vehicles", {}},
      {"start_front_vehicles", {}},
      {"stop_back_vehicles", {}},
      {"start_back_vehicles", {}},
      {"leave_crossing_space", {{"point", T::kPoint, true}}},
  };
  return kHooks;
}

const HookSpec* FindHook(const std::string& name) {
  for (const auto& spec : HookSpecs()) {
    if (name == spec.name) return &spec;
  }
  return nullptr;
}

const std::map<std::string, std::set<std::string>>& KindModels() {
  static const std::map<std::string, std::set<std::string>> kModels = {
      {"vehicle", {"car", "van", "truck", "bus", "parked_car"}},
      {"emergency", {"police", "ambulance", "firetruck"}},
      {"bicycle", {"bicycle"}},
      {"pedestrian", {"pedestrian"}},
      {"static",
       {"cone", "warning_sign", "warning_accident", "warning_construction", "debris",
        "advertisement", "container", "vending_machine", "barrier", "parked_car"}},
      // A marker is a scenario point with a footprint that the world never sees (CARLA's
      // dirt debris decal has no physics).
      {"marker", {"debris", "warning_accident", "warning_construction"}},
  };
  return kModels;
}

std::string DefaultModel(const std::string& kind) {
  if (kind == "vehicle") return "car";
  if (kind == "emergency") return "ambulance";
  if (kind == "bicycle") return "bicycle";
  if (kind == "pedestrian") return "pedestrian";
  if (kind == "static") return "cone";
  return "debris";
}

Footprint DefaultFootprint(const std::string& model) {
  static const std::map<std::string, Footprint> kFootprints = {
      {"car", {4.5, 1.9}},
      {"parked_car", {4.5, 1.9}},
      {"van", {5.2, 2.1}},
      {"truck", {8.0, 2.5}},
      {"bus", {11.0, 2.6}},
      {"police", {5.0, 2.0}},
      {"ambulance", {6.4, 2.4}},
      {"firetruck", {8.6, 2.6}},
      {"bicycle", {1.8, 0.7}},
      {"pedestrian", {0.5, 0.5}},
      {"cone", {0.4, 0.4}},
      {"warning_sign", {0.8, 2.4}},
      {"warning_accident", {0.6, 1.2}},
      {"warning_construction", {0.6, 1.2}},
      {"debris", {2.0, 2.0}},
      {"advertisement", {0.6, 2.0}},
      {"container", {2.4, 6.0}},
      {"vending_machine", {0.9, 1.1}},
      {"barrier", {0.5, 2.0}},
  };
  const auto it = kFootprints.find(model);
  return it == kFootprints.end() ? Footprint{4.5, 1.9} : it->second;
}

}  // namespace loopbench::scenarios

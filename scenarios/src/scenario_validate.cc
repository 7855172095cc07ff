// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// `loopbench validate`: parse, then check the scenario against its town and route.
#include <map>
#include <set>

#include "loopbench/common/error.h"
#include "loopbench/routes/route_planner.h"
#include "loopbench/routes/towns.h"
#include "loopbench/scenarios/scenario_episode.h"
#include "loopbench/scenarios/scenario_file.h"

namespace loopbench::scenarios {

struct ScenarioValidator::Cache {
  std::map<std::filesystem::path, std::shared_ptr<const routes::RoadNetwork>> networks;
};

ScenarioValidator::ScenarioValidator() : cache_(std::make_unique<Cache>()) {}
ScenarioValidator::~ScenarioValidator() = default;

std::vector<Diagnostic> ScenarioValidator::Validate(const std::filesystem::path& file,
                                                    std::uint64_t seed) {
  std::vector<Diagnostic> diagnostics;
  const Scenario scenario = ParseScenarioFile(file, &diagnostics);
  if (!diagnostics.empty()) return diagnostics;
  return Check(scenario, seed);
}

std::vector<Diagnostic> ScenarioValidator::Check(const Scenario& scenario, std::uint64_t seed) {
  std::vector<Diagnostic> diagnostics;
  const auto mark = [&](const std::string& key) {
    const auto it = scenario.key_marks.find(key);
    return it == scenario.key_marks.end() ? SourceMark{scenario.file, 0, 0} : it->second;
  };
  if (scenario.town.empty() || scenario.keypoints.size() < 2) {
    // A type template: nothing to place on a map.
    return diagnostics;
  }
  std::filesystem::path net;
  try {
    const std::filesystem::path relative =
        std::filesystem::path(scenario.file).parent_path() / scenario.town;
    net = routes::ResolveTown(std::filesystem::is_regular_file(relative) ? relative.string()
                                                                         : scenario.town);
  } catch (const InputError& error) {
    diagnostics.push_back(
        {mark("town"), "unknown town '" + scenario.town + "': " + error.reason()});
    return diagnostics;
  }
  auto& network = cache_->networks[net];
  try {
    if (!network)
      network = std::make_shared<const routes::RoadNetwork>(routes::RoadNetwork::Load(net));
  } catch (const InputError& error) {
    diagnostics.push_back({mark("town"), "town '" + scenario.town + "': " + error.reason()});
    return diagnostics;
  }
  DenseRoute route;
  try {
    route = routes::PlanRoute(*network, scenario.keypoints, scenario.file);
  } catch (const InputError& error) {
    diagnostics.push_back({mark("keypoints"), "route: " + error.place() + ": " + error.reason()});
    return diagnostics;
  }
  diagnostics =
      ScenarioEpisode::Check(std::make_shared<const Scenario>(scenario), *network, route, seed);
  for (Diagnostic& diagnostic : diagnostics) {
    // A problem found in a type template names the route file that placed it.
    if (diagnostic.where.file != scenario.file) diagnostic.message += " (in " + scenario.file + ")";
  }
  return diagnostics;
}

std::vector<Diagnostic> ValidateScenarioFile(const std::filesystem::path& file,
                                             std::uint64_t seed) {
  ScenarioValidator validator;
  return validator.Validate(file, seed);
}

namespace {

/// The XML tags each type reads (catalogue 2 and protocol 5.1). Anything else is ignored by
/// Bench2Drive's code and so here too.
const std::map<std::string, std::set<std::string>>& TypeTags() {
  static const std::map<std::string, std::set<std::string>> kTags = [] {
    std::map<std::string, std::set<std::string>> tags;
    const std::set<std::string> obstacle = {"distance", "direction", "speed"};
    const std::set<std::string> two_ways = {"distance", "frequency"};
    const std::set<std::string> flow = {"start_actor_flow", "end_actor_flow", "flow_speed",
                                        "source_dist_interval"};
    const std::set<std::string> turn = {"flow_speed", "source_dist_interval"};
    for (const char* t : {"Accident", "ConstructionObstacle", "ParkedObstacle"}) tags[t] = obstacle;
    for (const char* t : {"AccidentTwoWays", "ConstructionObstacleTwoWays", "ParkedObstacleTwoWays",
                          "VehicleOpensDoorTwoWays"}) {
      tags[t] = two_ways;
    }
    tags["VehicleOpensDoorTwoWays"].insert("direction");
    tags["HazardAtSideLane"] = {"distance", "speed", "bicycle_speed", "bicycle_drive_distance"};
    tags["HazardAtSideLaneTwoWays"] = {"distance", "frequency", "bicycle_speed",
                                       "bicycle_drive_distance"};
    tags["InvadingTurn"] = {"distance", "offset"};
    tags["ParkingCutIn"] = {"direction"};
    tags["StaticCutIn"] = {"distance", "direction"};
    tags["HighwayCutIn"] = {"other_actor_location"};
    tags["YieldToEmergencyVehicle"] = {"distance"};
    tags["DynamicObjectCrossing"] = {"distance", "direction", "blocker_model", "crossing_angle"};
    tags["ParkingCrossingPedestrian"] = {"distance", "direction", "crossing_angle"};
    tags["CrossingBicycleFlow"] = {"start_actor_flow", "flow_speed", "source_dist_interval"};
    tags["OppositeVehicleRunningRedLight"] = {"direction"};
    tags["OppositeVehicleTakingPriority"] = {"direction"};
    for (const char* t :
         {"SignalizedJunctionLeftTurn", "NonSignalizedJunctionLeftTurn",
          "SignalizedJunctionRightTurn", "NonSignalizedJunctionRightTurn",
          "SignalizedJunctionLeftTurnEnterFlow", "NonSignalizedJunctionLeftTurnEnterFlow"}) {
      tags[t] = turn;
    }
    for (const char* t : {"EnterActorFlow", "InterurbanActorFlow", "InterurbanAdvancedActorFlow",
                          "HighwayExit", "MergerIntoSlowTraffic", "MergerIntoSlowTrafficV2"}) {
      tags[t] = flow;
    }
    tags["ParkingExit"] = {"direction", "front_vehicle_distance", "behind_vehicle_distance",
                           "flow_distance"};
    return tags;
  }();
  return kTags;
}

}  // namespace

ParameterOverrides MapBench2DriveParameters(const std::string& type,
                                            const std::vector<XmlParameter>& children,
                                            Vec2 net_offset, std::vector<std::string>* ignored) {
  ParameterOverrides overrides;
  const auto& tags = TypeTags();
  const auto allowed = tags.find(type);
  for (const XmlParameter& child : children) {
    if (child.tag == "trigger_point") continue;
    if (allowed == tags.end() || !allowed->second.contains(child.tag)) {
      if (ignored) ignored->push_back(child.tag);
      continue;
    }
    const auto& a = child.attributes;
    if (a.contains("value")) {
      overrides[child.tag] = a.at("value");
    } else if (a.contains("from") && a.contains("to")) {
      // An interval is drawn anew for every spawn (flow gaps), so it stays two parameters.
      overrides[child.tag + "_min"] = a.at("from");
      overrides[child.tag + "_max"] = a.at("to");
    } else if (a.contains("x") && a.contains("y")) {
      // CARLA to net frame (DESIGN.md): x + offset, -y + offset.
      const double x = std::stod(a.at("x")) + net_offset.x;
      const double y = -std::stod(a.at("y")) + net_offset.y;
      overrides[child.tag + "_x"] = std::to_string(x);
      overrides[child.tag + "_y"] = std::to_string(y);
    } else if (ignored) {
      ignored->push_back(child.tag);
    }
  }
  return overrides;
}

}  // namespace loopbench::scenarios

// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// Bench2Drive's tools/ability_benchmark.py (v0.0.4) and the Efficiency half of
// tools/efficiency_smoothness_benchmark.py.
#include "loopbench/metrics/abilities.h"

#include <cctype>
#include <cmath>
#include <fstream>
#include <set>
#include <string_view>

#include <nlohmann/json.hpp>

#include "loopbench/common/error.h"

namespace loopbench::metrics {

namespace {

struct AbilityTypes {
  Ability ability;
  std::vector<std::string_view> types;
};

// ability_benchmark.py's lists (v0.0.3+ names).
const std::vector<AbilityTypes>& Mapping() {
  static const std::vector<AbilityTypes> kMapping = {
      {Ability::kOvertaking,
       {"Accident", "AccidentTwoWays", "ConstructionObstacle", "ConstructionObstacleTwoWays",
        "HazardAtSideLaneTwoWays", "HazardAtSideLane", "ParkedObstacleTwoWays", "ParkedObstacle",
        "VehicleOpensDoorTwoWays"}},
      {Ability::kMerging,
       {"CrossingBicycleFlow", "EnterActorFlow", "HighwayExit", "InterurbanActorFlow",
        "HighwayCutIn", "InterurbanAdvancedActorFlow", "MergerIntoSlowTrafficV2",
        "MergerIntoSlowTraffic", "NonSignalizedJunctionLeftTurn", "NonSignalizedJunctionRightTurn",
        "NonSignalizedJunctionLeftTurnEnterFlow", "ParkingExit", "SequentialLaneChange",
        "SignalizedJunctionLeftTurn", "SignalizedJunctionRightTurn",
        "SignalizedJunctionLeftTurnEnterFlow"}},
      {Ability::kEmergencyBrake,
       {"BlockedIntersection", "DynamicObjectCrossing", "HardBreakRoute",
        "OppositeVehicleTakingPriority", "OppositeVehicleRunningRedLight", "ParkingCutIn",
        "PedestrianCrossing", "ParkingCrossingPedestrian", "StaticCutIn", "VehicleTurningRoute",
        "VehicleTurningRoutePedestrian", "ControlLoss"}},
      {Ability::kGiveWay, {"InvadingTurn", "YieldToEmergencyVehicle"}},
      {Ability::kTrafficSigns,
       {"BlockedIntersection", "OppositeVehicleTakingPriority", "OppositeVehicleRunningRedLight",
        "PedestrianCrossing", "VehicleTurningRoute", "VehicleTurningRoutePedestrian",
        "EnterActorFlow", "CrossingBicycleFlow", "NonSignalizedJunctionLeftTurn",
        "NonSignalizedJunctionRightTurn", "NonSignalizedJunctionLeftTurnEnterFlow",
        "SignalizedJunctionLeftTurn", "SignalizedJunctionRightTurn",
        "SignalizedJunctionLeftTurnEnterFlow", "T_Junction", "VanillaNonSignalizedTurn",
        "VanillaSignalizedTurnEncounterGreenLight", "VanillaSignalizedTurnEncounterRedLight",
        "VanillaNonSignalizedTurnEncounterStopsign"}},
  };
  return kMapping;
}

bool HasEntries(const RouteRecord& record, const char* key) {
  const auto found = record.infractions.find(key);
  return found != record.infractions.end() && !found->second.empty();
}

using Json = nlohmann::ordered_json;

void WriteJson(const std::filesystem::path& file, const Json& json) {
  const std::filesystem::path temporary = file.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << json.dump(4) << "\n";
    out.flush();
    if (!out) throw InputError(temporary.string(), "", "cannot write");
  }
  std::filesystem::rename(temporary, file);
}

Json Optional(std::optional<double> value) { return value ? Json(*value) : Json(nullptr); }

}  // namespace

const char* AbilityKey(Ability ability) {
  switch (ability) {
    case Ability::kOvertaking:
      return "Overtaking";
    case Ability::kMerging:
      return "Merging";
    case Ability::kEmergencyBrake:
      return "Emergency_Brake";
    case Ability::kGiveWay:
      return "Give_Way";
    case Ability::kTrafficSigns:
      return "Traffic_Signs";
  }
  return "";
}

const char* AbilityTitle(Ability ability) {
  switch (ability) {
    case Ability::kOvertaking:
      return "Overtaking";
    case Ability::kMerging:
      return "Merging";
    case Ability::kEmergencyBrake:
      return "Emergency Brake";
    case Ability::kGiveWay:
      return "Give Way";
    case Ability::kTrafficSigns:
      return "Traffic Signs";
  }
  return "";
}

std::string ScenarioTypeOf(const std::string& scenario_name) {
  const std::size_t underscore = scenario_name.rfind('_');
  if (underscore == std::string::npos || underscore + 1 == scenario_name.size()) {
    return scenario_name;
  }
  for (std::size_t i = underscore + 1; i < scenario_name.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(scenario_name[i]))) return scenario_name;
  }
  return scenario_name.substr(0, underscore);
}

std::vector<Ability> AbilitiesOf(const std::string& scenario_type) {
  std::vector<Ability> abilities;
  for (const AbilityTypes& entry : Mapping()) {
    for (const std::string_view type : entry.types) {
      if (type == scenario_type) {
        abilities.push_back(entry.ability);
        break;
      }
    }
  }
  return abilities;
}

AbilityScores ComputeAbilities(const std::vector<RouteRecord>& records,
                               const std::map<std::string, JunctionInfo>* junctions,
                               const std::vector<std::pair<std::string, std::string>>& expected) {
  AbilityScores scores;
  bool traffic_signs_unknown = false;
  std::set<std::string> present;
  for (const RouteRecord& record : records) {
    present.insert(record.route_id);
    const bool success = IsSuccess(record);
    for (const Ability ability : AbilitiesOf(ScenarioTypeOf(record.scenario_type))) {
      AbilityScore& score = scores.abilities[static_cast<std::size_t>(ability)];
      ++score.routes;
      if (success) {
        ++score.successes;
        continue;
      }
      if (ability != Ability::kTrafficSigns) continue;
      // v0.0.4: a failed Traffic_Signs route passes once the ego got 8 m into the first
      // junction without running a red light or a stop.
      const auto info = junctions == nullptr ? nullptr : [&]() -> const JunctionInfo* {
        const auto found = junctions->find(record.route_id);
        return found == junctions->end() ? nullptr : &found->second;
      }();
      if (info == nullptr) {
        traffic_signs_unknown = true;
        continue;
      }
      if (info->first_junction > 0 && info->route_points > 0 &&
          record.score_route / 100.0 >
              static_cast<double>(info->first_junction + 8) / info->route_points &&
          !HasEntries(record, "stop_infraction") && !HasEntries(record, "red_light")) {
        ++score.successes;
      }
    }
  }
  for (const auto& [type, id] : expected) {
    if (!present.contains(id)) scores.crashed.emplace_back(type, id);
  }
  bool all_known = true;
  double sum = 0.0;
  for (const Ability ability : kAllAbilities) {
    AbilityScore& score = scores.abilities[static_cast<std::size_t>(ability)];
    const bool unknown = ability == Ability::kTrafficSigns && traffic_signs_unknown;
    if (score.routes > 0 && !unknown) {
      score.value = static_cast<double>(score.successes) / score.routes;
      sum += *score.value;
    } else {
      all_known = false;
    }
  }
  if (all_known) scores.mean = sum / 5.0;
  if (traffic_signs_unknown) {
    scores.note =
        "Traffic_Signs needs each failed route's first junction (the CARLA map for "
        "Bench2Drive's own files, the per-route trace for loopbench's)";
  }
  return scores;
}

std::vector<double> MinSpeedPercentages(const RouteRecord& record) {
  std::vector<double> values;
  const auto found = record.infractions.find("min_speed_infractions");
  if (found == record.infractions.end()) return values;
  const auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (const std::string& message : found->second) {
    // re.findall(r'\b\d+\.?\d*%', message)
    for (std::size_t i = 0; i < message.size(); ++i) {
      if (!std::isdigit(static_cast<unsigned char>(message[i]))) continue;
      if (i > 0 && word(message[i - 1])) continue;  // \b before the first digit
      std::size_t j = i;
      while (j < message.size() && std::isdigit(static_cast<unsigned char>(message[j]))) ++j;
      std::size_t end = j;
      if (end < message.size() && message[end] == '.') {
        ++end;
        while (end < message.size() && std::isdigit(static_cast<unsigned char>(message[end]))) {
          ++end;
        }
      }
      // Backtracking: the regex may also match with fewer fraction digits, but '%' must follow
      // directly, so only the greedy end (or the integer part alone) can match.
      std::size_t match_end = std::string::npos;
      if (end < message.size() && message[end] == '%') {
        match_end = end;
      } else if (j < message.size() && message[j] == '%') {
        match_end = j;
      }
      if (match_end == std::string::npos) {
        i = j;
        continue;
      }
      const double value = std::stod(message.substr(i, match_end - i));
      if (value <= 1000.0) values.push_back(value);
      i = match_end;
    }
  }
  return values;
}

std::optional<double> Efficiency(const std::vector<RouteRecord>& records) {
  double sum = 0.0;
  int routes = 0;
  for (const RouteRecord& record : records) {
    const std::vector<double> values = MinSpeedPercentages(record);
    if (values.empty()) continue;
    double route_sum = 0.0;
    for (const double value : values) route_sum += value;
    sum += route_sum / static_cast<double>(values.size());
    ++routes;
  }
  if (routes == 0) return std::nullopt;
  return sum / routes;
}

void WriteAbilityJson(const std::filesystem::path& file, const AbilityScores& scores) {
  Json json = Json::object();
  for (const Ability ability : kAllAbilities)
    json[AbilityKey(ability)] = Optional(scores.at(ability).value);
  json["mean"] = Optional(scores.mean);
  Json crashed = Json::array();
  for (const auto& [type, id] : scores.crashed) crashed.push_back(Json::array({type, id}));
  json["crashed"] = crashed;
  if (!scores.note.empty()) json["note"] = scores.note;
  WriteJson(file, json);
}

void WriteEfficiencyComfortJson(const std::filesystem::path& file, std::optional<double> efficiency,
                                std::optional<double> comfort, const std::string& comfort_mode,
                                const std::string& note) {
  Json json = Json::object();
  json["efficiency"] = Optional(efficiency);
  json["comfort"] = Optional(comfort);
  json["comfort_mode"] = comfort_mode;
  if (!note.empty()) json["note"] = note;
  WriteJson(file, json);
}

}  // namespace loopbench::metrics

// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "loopbench/metrics/route_record.h"

namespace loopbench::metrics {

/// Bench2Drive's five abilities (tools/ability_benchmark.py), in its output order.
enum class Ability { kOvertaking, kMerging, kEmergencyBrake, kGiveWay, kTrafficSigns };
inline constexpr Ability kAllAbilities[] = {Ability::kOvertaking, Ability::kMerging,
                                            Ability::kEmergencyBrake, Ability::kGiveWay,
                                            Ability::kTrafficSigns};

/// Bench2Drive's key: "Overtaking", "Merging", "Emergency_Brake", "Give_Way", "Traffic_Signs".
const char* AbilityKey(Ability ability);
/// The paper's column name: "Merging", "Overtaking", "Emergency Brake", ...
const char* AbilityTitle(Ability ability);

/// A scenario name without its instance suffix: "SignalizedJunctionRightTurn_1" ->
/// "SignalizedJunctionRightTurn".
std::string ScenarioTypeOf(const std::string& scenario_name);

/// The abilities a scenario type counts for (empty for a type in none, e.g. DOS types).
std::vector<Ability> AbilitiesOf(const std::string& scenario_type);

/// Where a route's first junction is, for the Traffic_Signs partial credit.
struct JunctionInfo {
  int first_junction{0};  ///< 1-based index of the first dense-route point in a junction; 0: none.
  int route_points{0};    ///< Dense-route points (1 m).
};

/// One ability's result.
struct AbilityScore {
  int routes{0};     ///< Routes of this ability with a record.
  int successes{0};  ///< Including Traffic_Signs partial credit.
  /// successes / routes (0-1); nullopt when no route has it, or for Traffic_Signs when a failed
  /// route's first junction is unknown (Bench2Drive's own files: the CARLA map is needed).
  std::optional<double> value;
};

struct AbilityScores {
  std::array<AbilityScore, 5> abilities;  ///< kAllAbilities order.
  std::optional<double> mean;             ///< Mean of the five; nullopt when one is unknown.
  /// (type, route id) of expected routes without a record (excluded from the denominators).
  std::vector<std::pair<std::string, std::string>> crashed;
  std::string note;  ///< Why a value is unknown, empty when none is.

  const AbilityScore& at(Ability ability) const {
    return abilities[static_cast<std::size_t>(ability)];
  }
};

/// Bench2Drive v0.0.4's ability scores. `junctions` (route id -> junction info) enables the
/// Traffic_Signs partial credit: a failed Traffic_Signs route passes when score_route/100 >
/// (first_junction + 8) / route_points and it has no red-light or stop infraction. `expected`
/// lists (type, route id) of the suite's routes, for the crashed list.
AbilityScores ComputeAbilities(
    const std::vector<RouteRecord>& records, const std::map<std::string, JunctionInfo>* junctions,
    const std::vector<std::pair<std::string, std::string>>& expected = {});

/// The min-speed percentages of one record as the script parses them (\b\d+\.?\d*%), values
/// above 1000 dropped.
std::vector<double> MinSpeedPercentages(const RouteRecord& record);

/// Efficiency (%): the mean over records that have min-speed values of their mean value;
/// nullopt when no record has any.
std::optional<double> Efficiency(const std::vector<RouteRecord>& records);

/// Writes <result>_ability.json as ability_benchmark.py does (unknown values as null, plus
/// "note" when one is unknown).
void WriteAbilityJson(const std::filesystem::path& file, const AbilityScores& scores);

/// Writes the efficiency and comfort file: {"efficiency", "comfort", "comfort_mode", ...}.
void WriteEfficiencyComfortJson(const std::filesystem::path& file, std::optional<double> efficiency,
                                std::optional<double> comfort, const std::string& comfort_mode,
                                const std::string& note);

}  // namespace loopbench::metrics

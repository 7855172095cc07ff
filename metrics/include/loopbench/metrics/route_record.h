// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <map>
#include <string>
#include <vector>

namespace loopbench::metrics {

/// Bench2Drive's infraction keys, in the order its statistics manager writes them.
inline constexpr const char* kInfractionKeys[] = {
    "collisions_layout",  "collisions_pedestrian",
    "collisions_vehicle", "outside_route_lanes",
    "red_light",          "route_dev",
    "route_timeout",      "stop_infraction",
    "vehicle_blocked",    "yield_emergency_vehicle_infractions",
    "scenario_timeouts",  "min_speed_infractions"};

/// The status of a route whose scenario could not be set up on its map: it was not run. Not a
/// Bench2Drive status (Bench2Drive has no scenario language to refuse); it scores 0.
inline constexpr const char* kStatusScenarioRefused = "Failed - Scenario refused";

/// One route's result, as Bench2Drive's checkpoint record holds it.
struct RouteRecord {
  std::string route_id;  ///< e.g. "RouteScenario_1711_rep0".
  /// Position in the run's checkpoint (route order x repetitions). A merged file drops it:
  /// ReadRecords then ranks the records by route number and repetition, the order of every
  /// Bench2Drive route file.
  int index{0};
  std::string status;          ///< "Completed", "Perfect", "Failed - Agent got blocked", ...
  double score_route{0.0};     ///< Route completion, 0-100.
  double score_penalty{1.0};   ///< Product of penalties, 0-1.
  double score_composed{0.0};  ///< max(score_route * score_penalty, 0), 0-100.
  /// Infraction key -> one message per event (every key of kInfractionKeys present).
  std::map<std::string, std::vector<std::string>> infractions;
  double duration_game{0.0};    ///< s of simulated time.
  double duration_system{0.0};  ///< s of wall time (excluded from deterministic files).
  double route_length{0.0};     ///< m.
  std::string town;
  std::string scenario_type;
  std::string weather_id;
  std::string save_name;
};

/// A suite's aggregate, as Bench2Drive's merge_route_json.py computes it.
struct SuiteSummary {
  double driving_score{0.0};  ///< Mean score_composed over `route_count` (missing count 0).
  double success_rate{0.0};   ///< Fraction of successes over `route_count`.
  double mean_route_completion{0.0};
  double mean_infraction_score{0.0};
  int route_count{0};  ///< The suite's route count (the denominator).
  int evaluated{0};    ///< Records present.
};

/// True when the record counts as a success in Bench2Drive's SR.
bool IsSuccess(const RouteRecord& record);

/// The records in the order Bench2Drive's merge_route_json.py adds them up: its checkpoints'
/// record order, which is ascending `index` (stable for equal indices).
std::vector<const RouteRecord*> MergeOrder(const std::vector<RouteRecord>& records);

/// DS and SR over `route_count` routes (missing records count 0), summed in MergeOrder.
SuiteSummary Summarise(const std::vector<RouteRecord>& records, int route_count);

}  // namespace loopbench::metrics

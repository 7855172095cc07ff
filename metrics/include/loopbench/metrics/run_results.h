// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "loopbench/metrics/abilities.h"
#include "loopbench/metrics/comfort.h"
#include "loopbench/metrics/route_record.h"

namespace loopbench::metrics {

/// Bench2Drive's hard-coded DS/SR denominator (merge_route_json.py), used for its own files.
inline constexpr int kBench2DriveRouteCount = 220;

/// One run's results, from a loopbench results folder or a Bench2Drive merged/checkpoint JSON.
struct RunResults {
  std::string name;  ///< The manifest's agent for a folder, the file's stem otherwise.
  std::filesystem::path source;
  bool loopbench_folder{false};
  std::vector<RouteRecord> records;
  int route_count{0};  ///< The DS/SR denominator.
  /// From the per-route traces (loopbench folders only): junctions and comfort per route id.
  std::map<std::string, JunctionInfo> junctions;
  std::map<std::string, RouteComfort> comfort;
};

/// Reads a run. A folder needs merged.json or checkpoint.json; routes/<id>.trace files, when
/// present, give the Traffic_Signs junctions and Comfort. @throws InputError (file, record,
/// field) for bad input.
RunResults LoadRun(const std::filesystem::path& run, ComfortMode mode);

/// Every Bench2Drive figure of a run.
struct Bench2DriveSummary {
  SuiteSummary suite;
  std::optional<double> efficiency;  ///< %.
  std::optional<double> comfort;     ///< %, nullopt unless every record has a trace.
  ComfortMode comfort_mode{ComfortMode::kBench2Drive};
  AbilityScores abilities;
  std::vector<std::string> notes;  ///< Why a figure is missing.
};

Bench2DriveSummary SummariseBench2Drive(const RunResults& run, ComfortMode mode);

/// The files WriteSummaryFiles wrote and what they hold.
struct SummaryFiles {
  Bench2DriveSummary summary;
  std::filesystem::path ability;             ///< <stem>_ability.json
  std::filesystem::path efficiency_comfort;  ///< <stem>_efficiency_comfort.json
};

/// Writes a results folder's summary files next to its merged.json (checkpoint.json when there
/// is none; <stem> is that file's stem): <stem>_ability.json, named and shaped as Bench2Drive's
/// tools/ability_benchmark.py writes it, and <stem>_efficiency_comfort.json (loopbench's own:
/// Bench2Drive's efficiency script only prints) with the comfort mode. Same run, same bytes.
SummaryFiles WriteSummaryFiles(const RunResults& run, ComfortMode mode);

/// DOS's figures for one type (records whose scenario_name starts with "DOS_0k").
struct DosTypeScore {
  int routes{0};
  double route_completion{0.0};  ///< Mean RC, 0-100.
  double infraction_score{0.0};  ///< Mean penalty, 0-1.
  double driving_score{0.0};     ///< Mean score_composed, 0-100.
};

struct DosSummary {
  std::array<std::optional<DosTypeScore>, 4> types;  ///< DOS_01 .. DOS_04.
  std::optional<double> average_driving_score;       ///< Mean DS over the types present.
};

DosSummary SummariseDos(const RunResults& run);

/// For runs with different route sets: one line per run that lacks routes others have.
std::vector<std::string> RouteSetDifferences(const std::vector<RunResults>& runs);

}  // namespace loopbench::metrics

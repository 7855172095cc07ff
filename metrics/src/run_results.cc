// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/metrics/run_results.h"

#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "loopbench/common/error.h"
#include "loopbench/metrics/results_io.h"
#include "loopbench/metrics/trace_io.h"

namespace loopbench::metrics {

namespace {
namespace fs = std::filesystem;
using Json = nlohmann::json;

std::optional<Json> ReadJsonIfPresent(const fs::path& file) {
  if (!fs::exists(file)) return std::nullopt;
  std::ifstream in(file, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  try {
    return Json::parse(buffer.str());
  } catch (const Json::parse_error& error) {
    throw InputError(file.string(), "byte " + std::to_string(error.byte), "is not valid JSON");
  }
}
}  // namespace

RunResults LoadRun(const fs::path& run, ComfortMode mode) {
  RunResults results;
  results.source = run;
  if (!fs::exists(run)) throw InputError(run.string(), "", "no such results folder or file");
  if (!fs::is_directory(run)) {
    results.name = run.stem().string();
    results.records = ReadRecords(run);
    results.route_count =
        std::max(kBench2DriveRouteCount, static_cast<int>(results.records.size()));
    return results;
  }
  results.loopbench_folder = true;
  results.name = run.filename().string();
  if (results.name.empty()) results.name = run.parent_path().filename().string();
  const fs::path merged = run / "merged.json";
  const fs::path checkpoint = run / "checkpoint.json";
  if (fs::exists(merged)) {
    results.records = ReadRecords(merged);
    if (fs::exists(checkpoint)) {
      // The checkpoint keeps each record's index, the order merge_route_json.py sums in.
      std::map<std::string, int> indices;
      for (const RouteRecord& record : ReadRecords(checkpoint)) {
        indices[record.route_id] = record.index;
      }
      for (RouteRecord& record : results.records) {
        if (const auto found = indices.find(record.route_id); found != indices.end()) {
          record.index = found->second;
        }
      }
    }
  } else if (fs::exists(checkpoint)) {
    results.records = ReadRecords(checkpoint);
  } else {
    throw InputError(run.string(), "", "holds neither merged.json nor checkpoint.json");
  }
  results.route_count = static_cast<int>(results.records.size());
  if (const auto manifest = ReadJsonIfPresent(run / "manifest.json")) {
    if (manifest->contains("agent") && (*manifest)["agent"].is_string()) {
      results.name = (*manifest)["agent"].get<std::string>();
    }
    if (manifest->contains("routes") && (*manifest)["routes"].is_number_integer()) {
      results.route_count = (*manifest)["routes"].get<int>();
    }
  }
  const std::map<std::string, fs::path> traces = FindTraces(run / "routes");
  for (const RouteRecord& record : results.records) {
    const auto trace_file = traces.find(record.route_id);
    if (trace_file == traces.end()) continue;
    const Trace trace = ReadTrace(trace_file->second);
    results.junctions[record.route_id] = {FirstJunctionIndex(trace.header.route),
                                          static_cast<int>(trace.header.route.points.size())};
    results.comfort[record.route_id] = EvaluateComfort(trace.ticks, mode);
  }
  return results;
}

Bench2DriveSummary SummariseBench2Drive(const RunResults& run, ComfortMode mode) {
  Bench2DriveSummary summary;
  summary.comfort_mode = mode;
  summary.suite = Summarise(run.records, run.route_count);
  summary.efficiency = Efficiency(run.records);
  if (!summary.efficiency) summary.notes.push_back("no min-speed entries, so no Efficiency");
  const bool have_traces = run.loopbench_folder && run.junctions.size() == run.records.size();
  summary.abilities = ComputeAbilities(run.records, have_traces ? &run.junctions : nullptr);
  if (!summary.abilities.note.empty()) summary.notes.push_back(summary.abilities.note);
  if (!run.records.empty() && run.comfort.size() == run.records.size()) {
    // efficiency_smoothness_benchmark.py sums in merged.json's record order.
    double sum = 0.0;
    for (const RouteRecord& record : run.records) sum += run.comfort.at(record.route_id).score;
    summary.comfort = sum / static_cast<double>(run.comfort.size()) * 100.0;
  } else {
    summary.notes.push_back(run.loopbench_folder
                                ? "Comfort needs a trace for every route (routes/<id>.trace)"
                                : "Comfort needs the per-tick metric_info.json files, which a "
                                  "Bench2Drive results file does not hold");
  }
  return summary;
}

SummaryFiles WriteSummaryFiles(const RunResults& run, ComfortMode mode) {
  SummaryFiles files;
  files.summary = SummariseBench2Drive(run, mode);
  const fs::path folder = run.loopbench_folder ? run.source : run.source.parent_path();
  const fs::path results = !run.loopbench_folder                ? run.source
                           : fs::exists(folder / "merged.json") ? folder / "merged.json"
                                                                : folder / "checkpoint.json";
  const std::string stem = (results.parent_path() / results.stem()).string();
  files.ability = stem + "_ability.json";
  files.efficiency_comfort = stem + "_efficiency_comfort.json";
  WriteAbilityJson(files.ability, files.summary.abilities);
  std::string note;
  for (const std::string& line : files.summary.notes) note += (note.empty() ? "" : "; ") + line;
  WriteEfficiencyComfortJson(files.efficiency_comfort, files.summary.efficiency,
                             files.summary.comfort, std::string(ToString(mode)), note);
  return files;
}

DosSummary SummariseDos(const RunResults& run) {
  DosSummary summary;
  double ds_sum = 0.0;
  int types = 0;
  for (std::size_t k = 0; k < 4; ++k) {
    const std::string prefix = "DOS_0" + std::to_string(k + 1);
    DosTypeScore score;
    for (const RouteRecord& record : run.records) {
      if (record.scenario_type.rfind(prefix, 0) != 0) continue;
      ++score.routes;
      score.route_completion += record.score_route;
      score.infraction_score += record.score_penalty;
      score.driving_score += record.score_composed;
    }
    if (score.routes == 0) continue;
    score.route_completion /= score.routes;
    score.infraction_score /= score.routes;
    score.driving_score /= score.routes;
    summary.types[k] = score;
    ds_sum += score.driving_score;
    ++types;
  }
  if (types > 0) summary.average_driving_score = ds_sum / types;
  return summary;
}

std::vector<std::string> RouteSetDifferences(const std::vector<RunResults>& runs) {
  std::set<std::string> all;
  std::vector<std::set<std::string>> sets;
  for (const RunResults& run : runs) {
    std::set<std::string> ids;
    for (const RouteRecord& record : run.records) ids.insert(record.route_id);
    all.insert(ids.begin(), ids.end());
    sets.push_back(std::move(ids));
  }
  std::vector<std::string> lines;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    std::vector<std::string> missing;
    for (const std::string& id : all) {
      if (!sets[i].contains(id)) missing.push_back(id);
    }
    if (missing.empty()) continue;
    std::string line = runs[i].name + " (" + runs[i].source.string() + ") lacks " +
                       std::to_string(missing.size()) + " route(s) other runs have: ";
    constexpr std::size_t kShown = 10;
    for (std::size_t m = 0; m < missing.size() && m < kShown; ++m) {
      line += (m == 0 ? "" : ", ") + missing[m];
    }
    if (missing.size() > kShown) line += ", ...";
    lines.push_back(line);
  }
  return lines;
}

}  // namespace loopbench::metrics

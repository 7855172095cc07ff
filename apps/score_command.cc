// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// `loopbench score`: recomputes every record of a results folder from its per-tick traces and
// checks it against the stored one; writes the ability and efficiency/comfort files.
#include <filesystem>
#include <iostream>
#include <map>

#include "loopbench/common/error.h"
#include "loopbench/metrics/abilities.h"
#include "loopbench/metrics/results_io.h"
#include "loopbench/metrics/run_results.h"
#include "loopbench/metrics/tables.h"
#include "loopbench/metrics/trace_io.h"

#include "command.h"

namespace loopbench::apps {
namespace {

namespace fs = std::filesystem;

/// The fields of `stored` the criteria determine that `recomputed` gives differently.
std::vector<std::string> Differences(const metrics::RouteRecord& stored,
                                     const metrics::RouteRecord& recomputed) {
  std::vector<std::string> fields;
  const auto number = [&fields](const char* name, double a, double b) {
    if (a != b) {
      fields.push_back(std::string(name) + " " + std::to_string(a) + " vs " + std::to_string(b));
    }
  };
  if (stored.status != recomputed.status) {
    fields.push_back("status '" + stored.status + "' vs '" + recomputed.status + "'");
  }
  number("scores.score_route", stored.score_route, recomputed.score_route);
  number("scores.score_penalty", stored.score_penalty, recomputed.score_penalty);
  number("scores.score_composed", stored.score_composed, recomputed.score_composed);
  number("meta.duration_game", stored.duration_game, recomputed.duration_game);
  number("meta.route_length", stored.route_length, recomputed.route_length);
  for (const char* key : metrics::kInfractionKeys) {
    const auto a = stored.infractions.find(key);
    const auto b = recomputed.infractions.find(key);
    const std::vector<std::string> none;
    if ((a == stored.infractions.end() ? none : a->second) !=
        (b == recomputed.infractions.end() ? none : b->second)) {
      fields.push_back(std::string("infractions.") + key);
    }
  }
  return fields;
}

int Score(const Arguments& args) {
  fs::path folder;
  metrics::ComfortMode mode = metrics::ComfortMode::kBench2Drive;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--comfort-mode") {
      mode = metrics::ComfortModeByName(FlagValue(args, &i));
    } else if (!args[i].empty() && args[i][0] == '-') {
      throw InputError("command line", args[i], "unknown option of 'score' (see loopbench --help)");
    } else if (folder.empty()) {
      folder = args[i];
    } else {
      throw InputError("command line", args[i], "'score' takes one results folder");
    }
  }
  if (folder.empty()) throw InputError("command line", "score", "needs a results folder");
  if (!fs::is_directory(folder)) {
    throw InputError(folder.string(), "", "is not a loopbench results folder");
  }
  const metrics::RunResults run = metrics::LoadRun(folder, mode);
  const std::map<std::string, fs::path> traces = metrics::FindTraces(folder / "routes");
  int mismatches = 0;
  for (const metrics::RouteRecord& record : run.records) {
    const auto trace_file = traces.find(record.route_id);
    if (trace_file == traces.end()) {
      throw InputError((folder / "routes").string(), "record " + record.route_id,
                       "has no trace file (*.trace): the route cannot be recomputed");
    }
    metrics::TraceFileInfo info;
    const Trace trace = metrics::ReadTrace(trace_file->second, &info);
    const std::vector<std::string> differences =
        Differences(record, metrics::RescoreTrace(trace, info));
    if (differences.empty()) continue;
    ++mismatches;
    std::cout << record.route_id << ": recomputed record differs:";
    for (const std::string& field : differences) std::cout << "\n    " << field;
    std::cout << "\n";
  }

  const metrics::SummaryFiles files = metrics::WriteSummaryFiles(run, mode);
  std::cout << metrics::FormatTable(metrics::Bench2DriveTable({run.name}, {files.summary}),
                                    metrics::TableFormat::kMarkdown);
  std::cout << "\n"
            << run.records.size() - static_cast<std::size_t>(mismatches) << "/"
            << run.records.size() << " records recomputed from their traces match.\nWrote "
            << files.ability.string() << " and " << files.efficiency_comfort.string() << "\n";
  return mismatches == 0 ? kExitOk : kExitFailure;
}

}  // namespace

LOOPBENCH_COMMAND(score, "score",
                  "score RESULTS [--comfort-mode bench2drive|physical]\n"
                  "    Recomputes every route record of a results folder from its per-tick\n"
                  "    traces (routes/<id>.trace) and checks it against the stored record (exit 1\n"
                  "    when one differs); writes merged_ability.json and\n"
                  "    merged_efficiency_comfort.json and prints the Bench2Drive table.",
                  Score);

}  // namespace loopbench::apps

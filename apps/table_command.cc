// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// `loopbench table`: the paper's Bench2Drive and DOS tables over one or more runs.
#include <iostream>

#include "loopbench/common/error.h"
#include "loopbench/metrics/run_results.h"
#include "loopbench/metrics/tables.h"

#include "command.h"

namespace loopbench::apps {
namespace {

int Table(const Arguments& args) {
  metrics::TableFormat format = metrics::TableFormat::kMarkdown;
  metrics::ComfortMode mode = metrics::ComfortMode::kBench2Drive;
  std::vector<std::string> paths;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--format") {
      format = metrics::TableFormatByName(FlagValue(args, &i));
    } else if (args[i] == "--comfort-mode") {
      mode = metrics::ComfortModeByName(FlagValue(args, &i));
    } else if (!args[i].empty() && args[i][0] == '-') {
      throw InputError("command line", args[i], "unknown option of 'table' (see loopbench --help)");
    } else {
      paths.push_back(args[i]);
    }
  }
  if (paths.empty()) throw InputError("command line", "table", "needs at least one RUN");

  std::vector<metrics::RunResults> runs;
  for (const std::string& path : paths) runs.push_back(metrics::LoadRun(path, mode));
  std::vector<std::string> names;
  std::vector<metrics::Bench2DriveSummary> b2d;
  std::vector<metrics::DosSummary> dos;
  bool any_dos = false;
  bool any_other = false;
  for (const metrics::RunResults& run : runs) {
    names.push_back(run.name);
    b2d.push_back(metrics::SummariseBench2Drive(run, mode));
    dos.push_back(metrics::SummariseDos(run));
    for (const metrics::RouteRecord& record : run.records) {
      (record.scenario_type.rfind("DOS_", 0) == 0 ? any_dos : any_other) = true;
    }
  }
  const std::vector<std::string> differences = metrics::RouteSetDifferences(runs);
  std::vector<metrics::Table> tables;
  if (any_other || !any_dos) tables.push_back(metrics::Bench2DriveTable(names, b2d));
  if (any_dos) tables.push_back(metrics::DosTable(names, dos));
  for (metrics::Table& table : tables) {
    for (const std::string& line : differences) table.notes.push_back("route sets differ: " + line);
  }
  if (format == metrics::TableFormat::kHtml) {
    std::cout << metrics::FormatHtmlPage(tables, "loopbench results");
  } else {
    for (std::size_t t = 0; t < tables.size(); ++t) {
      if (t > 0) std::cout << "\n";
      std::cout << metrics::FormatTable(tables[t], format);
    }
  }
  for (const std::string& line : differences)
    std::cerr << "loopbench: route sets differ: " << line << "\n";
  return kExitOk;
}

}  // namespace

LOOPBENCH_COMMAND(table, "table",
                  "table [--format md|tex|csv|html] [--comfort-mode bench2drive|physical] RUN...\n"
                  "    Prints the Bench2Drive table (DS, SR, Efficiency, Comfort, the five\n"
                  "    abilities and their mean) and, for DOS runs, the DOS table (RC, IS, DS\n"
                  "    per type, average DS). A RUN is a loopbench results folder or a\n"
                  "    Bench2Drive merged or checkpoint JSON.",
                  Table);

}  // namespace loopbench::apps

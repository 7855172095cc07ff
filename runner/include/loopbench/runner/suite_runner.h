// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "loopbench/metrics/route_record.h"

namespace loopbench::runner {

struct RunOptions {
  std::string suite{"town01_default"};  ///< Built-in suite name or suite file.
  std::string agent{"expert"};          ///< Built-in planner name.
  std::filesystem::path out_dir{"results/latest"};
  bool overwrite{false};  ///< Replace an existing run in out_dir.
  bool bev{false};        ///< Write routes/<id>_bev.png: the route, the ego's
                          ///< trail and the last tick, seen from above.
};

struct RunSummary {
  std::vector<metrics::RouteRecord> records;  ///< In suite order.
  metrics::SuiteSummary summary;
  std::string table_markdown;
};

/// Runs a suite with one planner and writes the results folder: routes/<id>.json per route
/// (Bench2Drive record schema), checkpoint.json (updated atomically after every route),
/// merged.json, leaderboard.md, timings.json. `progress` receives one line per route.
/// @throws InputError for bad suites, towns, routes, agents or output folders, before any
/// route is simulated.
RunSummary RunSuite(const RunOptions& options,
                    const std::function<void(const std::string&)>& progress = {});

}  // namespace loopbench::runner

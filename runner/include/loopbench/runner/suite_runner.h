// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "loopbench/agents/planner.h"
#include "loopbench/metrics/route_record.h"

namespace loopbench::runner {

/// Where a run stands, after each route.
struct RunProgress {
  int done{0};              ///< Routes with a record (including those kept by --resume).
  int total{0};             ///< Routes of this run (this shard).
  int failed{0};            ///< Records whose status starts with "Failed".
  double driving_score{0};  ///< Mean DS over the routes done so far.
  double elapsed_s{0};      ///< Wall time since the first route started.
  double eta_s{-1};         ///< Estimated wall time left; negative until a route has run.
  std::string line;         ///< The route just finished, as one plain line.
  std::string reason;       ///< Why it failed early (crash, timeout), or empty.
};

struct RunOptions {
  std::string suite{"town01_default"};  ///< Built-in suite name or suite file.
  std::string agent{"expert"};          ///< Built-in planner name.
  std::filesystem::path out_dir{"results/latest"};
  bool overwrite{false};  ///< Replace an existing run in out_dir.
  bool bev{false};        ///< Write routes/<id>_bev.png: the route, the ego's
                          ///< trail and the last tick, seen from above.
  /// Write routes/<id>.avi (six cameras at 320x180 and the BEV, with speed, command and
  /// infractions overlaid, one frame per tick) and routes/<id>_infraction_<tick>.png at each
  /// new infraction. Rendered in the workers; the scores do not change.
  bool video{false};
  /// Write routes/<id>.visibility.csv: per tick, camera and scenario actor, visible / total
  /// instance pixels and 2D line of sight (docs/dos.md). The scores do not change.
  bool visibility{false};
  int workers{0};      ///< Worker processes; 0: one per core.
  bool resume{false};  ///< Finish the run in out_dir: keep its records, run the rest.
  bool force{false};   ///< Resume even when out_dir's run used another suite or agent.
  int repetitions{1};  ///< Runs of each route, with different seeds (route ids _rep<k>).
  int shard_index{1};  ///< This process runs shard shard_index (1-based) of shard_count.
  int shard_count{1};
  double route_timeout_s{1800.0};  ///< Wall-clock limit per route ("Failed - TickRuntime").
  /// Called after each route with where the run stands (for a progress bar).
  std::function<void(const RunProgress&)> on_progress;
  /// Makes the planner for a route (by its RouteScenario id) inside the worker, instead of the
  /// built-in `agent`; for tests and embedding. `agent` still names it in the manifest.
  std::function<std::unique_ptr<agents::Planner>(const std::string& route_id)> make_planner;
};

struct RunSummary {
  std::vector<metrics::RouteRecord> records;  ///< In suite order.
  metrics::SuiteSummary summary;
  std::string table_markdown;
};

/// Runs a suite with one planner and writes the results folder: routes/<id>.json per route
/// (Bench2Drive record schema), checkpoint.json (updated atomically after every route),
/// merged.json, leaderboard.md, manifest.json, timings.json (and repetitions.json when
/// repeated). Each route runs in its own worker process, at most `workers` at once; a worker
/// that dies costs only its route ("Failed - Simulation crashed", with the signal or exit code).
/// Every file but timings.json is byte-identical whatever the worker count, order of
/// completion or resumes. `progress` receives one line per route (and failure reasons).
/// @throws InputError for bad suites, towns, routes, agents, output folders or a resume against
/// another run, before any route is simulated; and for a full disk, keeping what was written.
RunSummary RunSuite(const RunOptions& options,
                    const std::function<void(const std::string&)>& progress = {});

struct MergeOptions {
  std::vector<std::filesystem::path> shard_dirs;  ///< Results folders of `run --shard k/N`.
  std::filesystem::path out_dir;
  bool overwrite{false};  ///< Replace an existing run in out_dir.
  bool force{false};      ///< Merge even with shards or routes missing (they count 0).
};

/// Joins the results folders of a sharded run into the files one unsharded run writes.
/// @throws InputError when the shards come from different runs, overlap or are incomplete.
RunSummary MergeShards(const MergeOptions& options);

}  // namespace loopbench::runner

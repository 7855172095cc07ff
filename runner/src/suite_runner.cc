// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/runner/suite_runner.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "loopbench/agents/planner.h"
#include "loopbench/common/error.h"
#include "loopbench/metrics/results_io.h"
#include "loopbench/metrics/tables.h"
#include "loopbench/render/bev.h"
#include "loopbench/runner/episode.h"
#include "loopbench/scenarios/suite.h"

namespace loopbench::runner {

namespace {

/// Writes `text` to `file` through a temporary file and a rename, so a reader (or a kill)
/// never sees half a file.
void WriteFileAtomically(const std::filesystem::path& file, const std::string& text) {
  const std::filesystem::path temporary = file.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw InputError(temporary.string(), "", "cannot write (disk full or no permission)");
  }
  std::filesystem::rename(temporary, file);
}

/// Refuses to mix two runs in one folder unless asked to overwrite.
void PrepareOutputFolder(const RunOptions& options) {
  const auto& dir = options.out_dir;
  if (std::filesystem::exists(dir / "checkpoint.json") && !options.overwrite) {
    throw InputError(dir.string(), "checkpoint.json",
                     "the folder already holds a run; choose another --out or pass --overwrite");
  }
  std::error_code error;
  std::filesystem::create_directories(dir / "routes", error);
  if (error)
    throw InputError(dir.string(), "", "cannot create the results folder: " + error.message());
}

/// A top view of the whole route at the end of the episode.
void WriteBevPicture(const PreparedEpisode& episode, const EpisodeOutcome& outcome,
                     const std::filesystem::path& file) {
  const auto& points = episode.header.route.points;
  Vec2 low = points.front().pose.position;
  Vec2 high = low;
  for (const RoutePoint& point : points) {
    low = {std::min(low.x, point.pose.position.x), std::min(low.y, point.pose.position.y)};
    high = {std::max(high.x, point.pose.position.x), std::max(high.y, point.pose.position.y)};
  }
  constexpr double kMarginMetres = 30.0;
  render::BevParams params;
  params.metres_per_pixel = 0.25;
  const auto pixels = [&](double metres) {
    return static_cast<int>(
        std::min(2000.0, (metres + 2.0 * kMarginMetres) / params.metres_per_pixel));
  };
  params.width = pixels(high.x - low.x);
  params.height = pixels(high.y - low.y);
  params.metres_per_pixel = std::max({0.25, (high.x - low.x + 2.0 * kMarginMetres) / params.width,
                                      (high.y - low.y + 2.0 * kMarginMetres) / params.height});
  render::BevFrame frame;
  frame.centre = (low + high) * 0.5;
  frame.route = &episode.header.route;
  frame.actors = outcome.final_actors;
  frame.stop_lines = episode.header.stop_lines;
  if (!outcome.trace.ticks.empty()) {
    frame.ego = outcome.trace.ticks.back().ego;
    frame.signals = outcome.trace.ticks.back().signals;
  } else {
    frame.ego.pose = points.front().pose;
  }
  for (const TickRecord& tick : outcome.trace.ticks)
    frame.ego_trail.push_back(tick.ego.pose.position);
  const render::BevRenderer renderer(*episode.network, params);
  render::WritePng(file, renderer.Render(frame), renderer.width(), renderer.height());
}

std::string FormatProgress(size_t done, size_t total, const metrics::RouteRecord& record) {
  char line[256];
  std::snprintf(line, sizeof line, "[%zu/%zu] %-32s RC %6.2f  IS %5.3f  DS %6.2f  %s", done, total,
                record.route_id.c_str(), record.score_route, record.score_penalty,
                record.score_composed, record.status.c_str());
  return line;
}

}  // namespace

RunSummary RunSuite(const RunOptions& options,
                    const std::function<void(const std::string&)>& progress) {
  // Everything that can be wrong with the input is found before the first tick.
  const scenarios::Suite suite = scenarios::LoadSuite(scenarios::ResolveSuite(options.suite));
  std::unique_ptr<agents::Planner> planner = agents::MakePlanner(options.agent);
  const std::vector<PreparedEpisode> episodes = PrepareSuite(suite);
  PrepareOutputFolder(options);

  RunSummary run;
  std::ostringstream timings;
  timings << "{\n  \"routes\": [";
  const int route_count = static_cast<int>(episodes.size());
  for (const PreparedEpisode& episode : episodes) {
    EpisodeOutcome outcome = RunEpisode(episode, *planner);
    timings << (run.records.empty() ? "\n" : ",\n") << "    {\"route_id\": \""
            << outcome.record.route_id
            << "\", \"duration_system\": " << outcome.record.duration_system << "}";
    // Wall time is not deterministic: it lives in timings.json only.
    outcome.record.duration_system = 0.0;
    if (!outcome.failure_reason.empty() && progress) {
      progress("  " + outcome.record.route_id + ": " + outcome.failure_reason);
    }
    WriteFileAtomically(options.out_dir / "routes" / (episode.spec.route_id + ".json"),
                        metrics::RecordToJson(outcome.record) + "\n");
    if (options.bev) {
      WriteBevPicture(episode, outcome,
                      options.out_dir / "routes" / (episode.spec.route_id + "_bev.png"));
    }
    run.records.push_back(outcome.record);
    metrics::WriteCheckpoint(options.out_dir / "checkpoint.json", run.records, route_count);
    if (progress) progress(FormatProgress(run.records.size(), episodes.size(), outcome.record));
  }
  timings << "\n  ]\n}\n";

  metrics::WriteMerged(options.out_dir / "merged.json", run.records, route_count);
  run.summary = metrics::Summarise(run.records, route_count);
  run.table_markdown =
      metrics::FormatLeaderboardMarkdown({{options.agent + " on " + suite.name, run.summary}});
  WriteFileAtomically(options.out_dir / "leaderboard.md", run.table_markdown);
  WriteFileAtomically(options.out_dir / "timings.json", timings.str());
  std::ostringstream manifest;
  manifest << "{\n  \"loopbench_version\": \"" << LOOPBENCH_VERSION << "\",\n  \"suite\": \""
           << suite.name << "\",\n  \"suite_file\": \"" << suite.file.string()
           << "\",\n  \"agent\": \"" << options.agent
           << "\",\n  \"privileged\": " << (planner->privileged() ? "true" : "false")
           << ",\n  \"suite_seed\": " << suite.seed << ",\n  \"routes\": " << route_count
           << "\n}\n";
  WriteFileAtomically(options.out_dir / "manifest.json", manifest.str());
  return run;
}

}  // namespace loopbench::runner

// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/runner/suite_runner.h"

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <span>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "loopbench/agents/planner.h"
#include "loopbench/common/error.h"
#include "loopbench/common/random.h"
#include "loopbench/metrics/results_io.h"
#include "loopbench/metrics/tables.h"
#include "loopbench/metrics/trace_io.h"
#include "loopbench/render/bev.h"
#include "loopbench/runner/closed_loop.h"
#include "loopbench/runner/episode.h"
#include "loopbench/scenarios/suite.h"

#include "run_files.h"
#include "worker_pool.h"

namespace loopbench::runner {

namespace {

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

/// Every per-route output is written here and only here: in the worker that ran the route, or,
/// for a route whose worker died or hung, in the run process with an empty trace (no picture
/// then: the run process keeps away from OpenCV, which may start threads, because it forks).
void WriteRouteFiles(const RunOptions& options, const PreparedEpisode& episode,
                     const RunEntry& entry, const EpisodeOutcome& outcome) {
  const std::filesystem::path stem = options.out_dir / "routes" / entry.file_stem;
  WriteFileAtomically(stem.string() + ".json", metrics::RecordToJson(outcome.record) + "\n");
  metrics::WriteRouteFiles(stem.parent_path(), entry.file_stem, outcome.trace, outcome.record,
                           entry.seed, metrics::ProfileByName(episode.spec.criteria_profile));
  if (options.bev && !outcome.trace.ticks.empty()) {
    WriteBevPicture(episode, outcome, stem.string() + "_bev.png");
  }
}

/// Marks the worker's phase around every call into the planner, so that a worker killed by a
/// signal (a plugin's segfault) or a hung step is blamed on the planner. Forwards everything.
class PhaseMarkedPlanner final : public agents::Planner {
 public:
  explicit PhaseMarkedPlanner(std::unique_ptr<agents::Planner> inner) : inner_(std::move(inner)) {}
  void Reset(std::uint64_t seed) override {
    const Mark mark(WorkerPhase::kPlannerSetUp, -1);
    inner_->Reset(seed);
  }
  VehicleControl Step(const agents::Observation& observation) override {
    const Mark mark(WorkerPhase::kPlannerStep, observation.tick);
    return inner_->Step(observation);
  }
  bool privileged() const override { return inner_->privileged(); }
  SensorRequest sensors() const override {
    const Mark mark(WorkerPhase::kPlannerSetUp, -1);
    return inner_->sensors();
  }
  std::vector<std::span<std::byte>> ImageBuffers() override { return inner_->ImageBuffers(); }

 private:
  struct Mark {
    Mark(WorkerPhase phase, long long tick) { MarkWorkerPhase(phase, tick); }
    ~Mark() { MarkWorkerPhase(WorkerPhase::kHarness); }
    Mark(const Mark&) = delete;
    Mark& operator=(const Mark&) = delete;
  };
  std::unique_ptr<agents::Planner> inner_;
};

/// LOOPBENCH_AGENT_STEP_TIMEOUT (s, default 60), the step limit process planners use too.
double StepTimeoutSeconds() {
  const char* text = std::getenv("LOOPBENCH_AGENT_STEP_TIMEOUT");
  if (text == nullptr || *text == '\0') return 60.0;
  char* end = nullptr;
  const double seconds = std::strtod(text, &end);
  if (end == text || *end != '\0' || !(seconds > 0.0)) {
    throw InputError("LOOPBENCH_AGENT_STEP_TIMEOUT", text, "must be positive seconds");
  }
  return seconds;
}

/// The status and reason of a route whose worker did not write its result.
std::pair<std::string, std::string> UnfinishedStatus(const WorkerEnd& end) {
  switch (end.kind) {
    case WorkerEnd::Kind::kTimedOut:
      return {"Failed - TickRuntime", end.message};
    case WorkerEnd::Kind::kStepTimedOut:
      return {"Failed - Agent crashed", end.message};
    case WorkerEnd::Kind::kFinished:
      return {"Failed - Simulation crashed", "the worker wrote no result"};
    case WorkerEnd::Kind::kCrashed:
    case WorkerEnd::Kind::kOutputError:
      break;
  }
  if (end.phase == WorkerPhase::kPlannerStep) {
    return {"Failed - Agent crashed", "the planner crashed in its step at tick " +
                                          std::to_string(end.tick) + ": " + end.message};
  }
  if (end.phase == WorkerPhase::kPlannerSetUp) {
    return {"Failed - Agent couldn't be set up",
            "the planner crashed while being set up: " + end.message};
  }
  return {"Failed - Simulation crashed", end.message};
}

/// Statuses a resume runs again, as Bench2Drive's route indexer does: the harness or the
/// planner failed, which a second attempt may not.
bool RetriedOnResume(const std::string& status) {
  return status == "Failed - Simulation crashed" || status == "Failed - Agent crashed" ||
         status == "Failed - TickRuntime";
}

/// The suite file and every town's net: resuming or merging against a changed one is refused.
std::string SuiteHash(const std::filesystem::path& suite_file, const scenarios::Suite& suite) {
  const auto read = [](const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  };
  std::uint64_t hash = MixSeed(0, read(suite_file));
  std::set<std::filesystem::path> towns;
  for (const auto& episode : suite.episodes) {
    if (towns.insert(episode.town).second) hash = MixSeed(hash, read(episode.town));
  }
  char text[20];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

void CheckOptions(const RunOptions& options) {
  const auto fail = [](const char* flag, const std::string& reason) {
    throw InputError("command line", flag, reason);
  };
  if (options.workers < 0) fail("--workers", "must be 0 (one per core) or more");
  if (options.repetitions < 1) fail("--repetitions", "must be 1 or more");
  if (options.shard_count < 1 || options.shard_index < 1 ||
      options.shard_index > options.shard_count) {
    fail("--shard", "must be k/N with 1 <= k <= N");
  }
  if (!(options.route_timeout_s > 0.0)) fail("--route-timeout", "must be positive seconds");
  if (options.resume && options.overwrite) fail("--resume", "cannot go with --overwrite");
}

RunIdentity MakeIdentity(const RunOptions& options, const std::filesystem::path& suite_file,
                         const scenarios::Suite& suite, bool privileged) {
  RunIdentity identity = BaseIdentity();
  identity.suite_name = suite.name;
  identity.suite_file = std::filesystem::absolute(suite_file).lexically_normal().string();
  identity.suite_hash = SuiteHash(suite_file, suite);
  identity.agent = options.agent;
  identity.privileged = privileged;
  identity.suite_seed = suite.seed;
  identity.repetitions = options.repetitions;
  identity.shard_index = options.shard_index;
  identity.shard_count = options.shard_count;
  identity.route_timeout_s = options.route_timeout_s;
  // Route-major, index = route × K + repetition, as Bench2Drive's RouteIndexer numbers them.
  for (const auto& spec : suite.episodes) {
    for (int k = 0; k < options.repetitions; ++k) {
      RunEntry entry;
      entry.index = spec.index * options.repetitions + k;
      entry.repetition = k;
      entry.route_id = "RouteScenario_" + spec.route_id + "_rep" + std::to_string(k);
      entry.file_stem =
          options.repetitions == 1 ? spec.route_id : spec.route_id + "_rep" + std::to_string(k);
      // Repetition 0 keeps the route's own seed, so a run without repetitions is unchanged.
      entry.seed = k == 0 ? spec.seed : MixSeed(spec.seed, static_cast<std::uint64_t>(k));
      identity.entries.push_back(entry);
    }
  }
  return identity;
}

/// For --resume: the records of the run in the folder that count, by entry position.
std::map<std::size_t, metrics::RouteRecord> RecordsToKeep(const RunOptions& options,
                                                          const RunIdentity& identity) {
  const auto& dir = options.out_dir;
  if (!std::filesystem::exists(dir / "manifest.json")) {
    throw InputError(dir.string(), "manifest.json",
                     "there is no run here to resume; run without --resume");
  }
  const RunIdentity previous = ReadManifest(dir / "manifest.json");
  std::string mismatch = IdentityMismatch(identity, previous);
  if (mismatch.empty() && previous.shard_index != identity.shard_index) mismatch = "another shard";
  if (!mismatch.empty() && !options.force) {
    throw InputError((dir / "manifest.json").string(), "",
                     "the run in this folder used " + mismatch +
                         "; pass --force to resume it anyway, or choose another --out");
  }
  std::map<std::string, std::size_t> position;
  for (const std::size_t i :
       ShardSlice(identity.entries.size(), identity.shard_index, identity.shard_count)) {
    position[identity.entries[i].route_id] = i;
  }
  std::map<std::size_t, metrics::RouteRecord> kept;
  if (std::filesystem::exists(dir / "checkpoint.json")) {
    for (auto& record : metrics::ReadRecords(dir / "checkpoint.json")) {
      const auto found = position.find(record.route_id);
      if (found == position.end() || RetriedOnResume(record.status)) continue;
      kept.emplace(found->second, std::move(record));
    }
  }
  std::error_code error;
  std::filesystem::create_directories(dir / "routes", error);
  if (error) throw InputError(dir.string(), "", "cannot create routes/: " + error.message());
  return kept;
}

std::vector<metrics::RouteRecord> InOrder(const std::map<std::size_t, metrics::RouteRecord>& map) {
  std::vector<metrics::RouteRecord> records;
  records.reserve(map.size());
  for (const auto& [position, record] : map) records.push_back(record);
  return records;
}

}  // namespace

RunSummary RunSuite(const RunOptions& options,
                    const std::function<void(const std::string&)>& progress) {
  using Clock = std::chrono::steady_clock;
  CheckOptions(options);
  // Everything that can be wrong with the input is found before the first tick.
  const std::filesystem::path suite_file = scenarios::ResolveSuite(options.suite);
  const scenarios::Suite suite = scenarios::LoadSuite(suite_file);
  const bool privileged = agents::MakePlanner(options.agent)->privileged();
  const std::vector<PreparedEpisode> episodes = PrepareSuite(suite);
  const RunIdentity identity = MakeIdentity(options, suite_file, suite, privileged);
  const std::vector<std::size_t> slice =
      ShardSlice(identity.entries.size(), options.shard_index, options.shard_count);

  std::map<std::size_t, metrics::RouteRecord> records;
  if (options.resume) {
    records = RecordsToKeep(options, identity);
  } else {
    PrepareFreshFolder(options.out_dir, options.overwrite);
  }
  std::map<std::string, double> seconds = ReadTimings(options.out_dir / "timings.json");
  WriteFileAtomically(options.out_dir / "manifest.json", ManifestJson(identity));
  const std::filesystem::path work_dir = options.out_dir / ".work";
  std::error_code error;
  std::filesystem::remove_all(work_dir, error);
  std::filesystem::create_directories(work_dir, error);
  if (error) throw InputError(work_dir.string(), "", "cannot create: " + error.message());

  std::vector<std::size_t> pending;
  for (const std::size_t i : slice) {
    if (!records.count(i)) pending.push_back(i);
  }
  const int cores = std::max(1, identity.machine_cores);
  const int workers = std::max(
      1, std::min(options.workers > 0 ? options.workers : cores, static_cast<int>(pending.size())));
  const std::string shard =
      std::to_string(options.shard_index) + "/" + std::to_string(options.shard_count);
  const auto started = Clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration<double>(Clock::now() - started).count();
  };
  const auto episode_of = [&](std::size_t i) -> const PreparedEpisode& {
    return episodes[i / static_cast<std::size_t>(options.repetitions)];
  };

  // Runs in the worker: the route, its files, and its record for the run process.
  const auto job = [&](std::size_t i) -> WorkerReply {
    const RunEntry& entry = identity.entries[i];
    PreparedEpisode episode = episode_of(i);
    episode.spec.seed = entry.seed;
    const std::unique_ptr<agents::Planner> planner = std::make_unique<PhaseMarkedPlanner>(
        options.make_planner ? options.make_planner(entry.route_id)
                             : agents::MakePlanner(options.agent));
    VideoOptions video;
    if (options.video) {
      video.dir = options.out_dir / "routes";
      video.stem = entry.file_stem;
      video.planner = options.agent;
    }
    if (options.visibility) {
      video.visibility_file = options.out_dir / "routes" / (entry.file_stem + ".visibility.csv");
    }
    EpisodeOutcome outcome =
        RunEpisode(episode, *planner, metrics::ProfileByName(episode.spec.criteria_profile), video);
    outcome.record.route_id = entry.route_id;
    outcome.record.index = entry.index;
    const double wall = outcome.record.duration_system;
    // Wall time is not deterministic: it lives in timings.json only.
    outcome.record.duration_system = 0.0;
    WriteRouteFiles(options, episode, entry, outcome);
    metrics::WriteCheckpoint(work_dir / (entry.file_stem + ".json"), {outcome.record}, 1);
    char text[40];
    std::snprintf(text, sizeof text, "%.6f\n", wall);
    return {0, text + outcome.failure_reason};
  };

  int ran = 0;
  // Runs in the run process as each worker ends, in completion order.
  const auto done = [&](std::size_t i, const WorkerEnd& end) {
    const RunEntry& entry = identity.entries[i];
    const std::filesystem::path result = work_dir / (entry.file_stem + ".json");
    metrics::RouteRecord record;
    std::string reason;
    if (end.kind == WorkerEnd::Kind::kOutputError) {
      throw InputError(options.out_dir.string(), "routes/" + entry.file_stem,
                       end.message +
                           "; the routes finished so far are kept in checkpoint.json: free "
                           "space and rerun with --resume");
    }
    if (end.kind == WorkerEnd::Kind::kFinished && std::filesystem::exists(result)) {
      record = metrics::ReadRecords(result).at(0);
      std::filesystem::remove(result, error);
      const std::size_t newline = end.message.find('\n');
      seconds[entry.route_id] = std::strtod(end.message.c_str(), nullptr);
      if (newline != std::string::npos) reason = end.message.substr(newline + 1);
    } else {
      const bool timed_out = end.kind == WorkerEnd::Kind::kTimedOut;
      PreparedEpisode episode = episode_of(i);
      const auto [status, why] = UnfinishedStatus(end);
      EpisodeOutcome outcome =
          UnrunOutcome(episode, status, why, metrics::ProfileByName(episode.spec.criteria_profile));
      outcome.record.route_id = entry.route_id;
      outcome.record.index = entry.index;
      WriteRouteFiles(options, episode, entry, outcome);
      record = outcome.record;
      reason = outcome.failure_reason;
      seconds[entry.route_id] = timed_out ? options.route_timeout_s : 0.0;
    }
    records[i] = record;
    ++ran;
    const std::vector<metrics::RouteRecord> in_order = InOrder(records);
    WriteProgressCheckpoint(options.out_dir, in_order, identity);
    WriteTimings(options.out_dir / "timings.json", workers, shard, elapsed(), in_order, seconds);

    RunProgress state;
    state.done = static_cast<int>(records.size());
    state.total = static_cast<int>(slice.size());
    double ds_sum = 0.0;
    for (const auto& [position, kept] : records) {
      ds_sum += kept.score_composed;
      if (kept.status.rfind("Failed", 0) == 0) ++state.failed;
    }
    state.driving_score = ds_sum / state.done;
    state.elapsed_s = elapsed();
    state.eta_s = state.elapsed_s / ran * (state.total - state.done);
    state.line = FormatProgress(records.size(), slice.size(), record);
    state.reason = reason;
    if (progress) {
      if (!reason.empty()) progress("  " + record.route_id + ": " + reason);
      progress(state.line);
    }
    if (options.on_progress) options.on_progress(state);
  };

  // One second over the process planners' own limit, so that they report their timeout
  // themselves (with the route so far) and this only catches in-process planners.
  RunInWorkers(pending, workers, options.route_timeout_s, job, done, StepTimeoutSeconds() + 1.0);
  std::filesystem::remove_all(work_dir, error);

  const std::vector<metrics::RouteRecord> in_order = InOrder(records);
  RunSummary run = WriteFinalFiles(options.out_dir, identity, in_order);
  WriteTimings(options.out_dir / "timings.json", workers, shard, elapsed(), in_order, seconds);
  return run;
}

}  // namespace loopbench::runner

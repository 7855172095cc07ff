// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// `loopbench merge`: the shards of one run, joined into the files the unsharded run writes.
#include <map>
#include <set>

#include "loopbench/common/error.h"
#include "loopbench/metrics/results_io.h"
#include "loopbench/runner/suite_runner.h"

#include "run_files.h"

namespace loopbench::runner {

RunSummary MergeShards(const MergeOptions& options) {
  if (options.shard_dirs.empty()) throw InputError("command line", "merge", "needs shard folders");
  std::vector<RunIdentity> shards;
  for (const auto& dir : options.shard_dirs) {
    if (!std::filesystem::exists(dir / "manifest.json")) {
      throw InputError(dir.string(), "manifest.json", "is missing: not a loopbench results folder");
    }
    shards.push_back(ReadManifest(dir / "manifest.json"));
  }
  const RunIdentity& first = shards.front();
  std::map<int, std::filesystem::path> seen;
  for (std::size_t s = 0; s < shards.size(); ++s) {
    const std::string mismatch = IdentityMismatch(first, shards[s]);
    if (!mismatch.empty()) {
      throw InputError(
          options.shard_dirs[s].string(), "manifest.json",
          "comes from another run than " + options.shard_dirs[0].string() + ": " + mismatch);
    }
    const auto [at, inserted] = seen.emplace(shards[s].shard_index, options.shard_dirs[s]);
    if (!inserted) {
      throw InputError(options.shard_dirs[s].string(), "manifest.json",
                       "is shard " + std::to_string(shards[s].shard_index) + " again (also in " +
                           at->second.string() + ")");
    }
  }
  std::string missing;
  for (int k = 1; k <= first.shard_count; ++k) {
    if (!seen.count(k)) missing += (missing.empty() ? "" : ", ") + std::to_string(k);
  }
  if (!missing.empty() && !options.force) {
    throw InputError("command line", "merge",
                     "shard(s) " + missing + " of " + std::to_string(first.shard_count) +
                         " missing; pass --force to merge without them (their routes count 0)");
  }

  std::map<std::string, std::size_t> position;
  for (std::size_t i = 0; i < first.entries.size(); ++i) position[first.entries[i].route_id] = i;
  std::map<std::size_t, metrics::RouteRecord> records;
  std::map<std::string, double> seconds;
  for (std::size_t s = 0; s < shards.size(); ++s) {
    const auto& dir = options.shard_dirs[s];
    const auto shard_records = metrics::ReadRecords(dir / "checkpoint.json");
    const std::size_t expected =
        ShardSlice(first.entries.size(), shards[s].shard_index, first.shard_count).size();
    if (shard_records.size() != expected && !options.force) {
      throw InputError((dir / "checkpoint.json").string(), "",
                       "holds " + std::to_string(shard_records.size()) + " of its " +
                           std::to_string(expected) +
                           " routes: finish the shard with --resume, or pass --force");
    }
    for (const auto& record : shard_records) {
      const auto found = position.find(record.route_id);
      if (found == position.end()) {
        throw InputError((dir / "checkpoint.json").string(), record.route_id,
                         "is not a route of the run");
      }
      if (!records.emplace(found->second, record).second) {
        throw InputError((dir / "checkpoint.json").string(), record.route_id,
                         "is also in another shard");
      }
    }
    for (const auto& [id, value] : ReadTimings(dir / "timings.json")) seconds[id] = value;
  }

  PrepareFreshFolder(options.out_dir, options.overwrite);
  for (const auto& dir : options.shard_dirs) {
    if (!std::filesystem::exists(dir / "routes")) continue;
    for (const auto& file : std::filesystem::directory_iterator(dir / "routes")) {
      std::error_code error;
      std::filesystem::copy_file(file.path(), options.out_dir / "routes" / file.path().filename(),
                                 std::filesystem::copy_options::overwrite_existing, error);
      if (error) {
        throw InputError(file.path().string(), "",
                         "cannot copy into the merged folder: " + error.message());
      }
    }
  }

  RunIdentity merged = first;
  merged.shard_index = 1;
  merged.shard_count = 1;
  const RunIdentity here = BaseIdentity();
  merged.machine_system = here.machine_system;
  merged.machine_cores = here.machine_cores;
  std::vector<metrics::RouteRecord> in_order;
  for (const auto& [i, record] : records) in_order.push_back(record);
  RunSummary run = WriteFinalFiles(options.out_dir, merged, in_order);
  WriteTimings(options.out_dir / "timings.json", 0, "merged from " + std::to_string(shards.size()),
               0.0, in_order, seconds);
  return run;
}

}  // namespace loopbench::runner

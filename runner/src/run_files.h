// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// The run-level files of a results folder: manifest.json, timings.json and the final files
// (checkpoint, merged, leaderboard, repetitions), shared by `run` and `merge`.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "loopbench/metrics/route_record.h"
#include "loopbench/runner/suite_runner.h"

namespace loopbench::runner {

/// One work item of a whole run (all shards): a route of the suite and a repetition.
struct RunEntry {
  int index{0};           ///< route position × repetitions + repetition, as Bench2Drive's.
  std::string route_id;   ///< RouteScenario_<id>_rep<k>.
  std::string file_stem;  ///< routes/<stem>.json: <id>, or <id>_rep<k> with repetitions.
  int repetition{0};
  std::uint64_t seed{0};  ///< The episode seed (traffic and agent seeds derive from it).
};

/// What the manifest records: everything that decides the results, and the machine.
struct RunIdentity {
  std::string version;
  std::string git_commit;
  std::string suite_name;
  std::string suite_file;
  std::string suite_hash;  ///< Of the suite file and its towns' nets.
  std::string agent;
  bool privileged{false};
  std::uint64_t suite_seed{0};
  int repetitions{1};
  int shard_index{1};  ///< 1-based.
  int shard_count{1};
  double route_timeout_s{0.0};
  std::string machine_system;  ///< uname: system, release, machine.
  int machine_cores{0};
  std::vector<RunEntry> entries;  ///< Every work item of the whole run, in suite order.
};

/// The version, commit (from the build) and this machine.
RunIdentity BaseIdentity();

std::string ManifestJson(const RunIdentity& identity);

/// Reads a manifest this runner wrote. @throws InputError naming the file and the key.
RunIdentity ReadManifest(const std::filesystem::path& file);

/// Why two runs cannot be joined (resumed or merged): the first differing setting, or empty.
/// Shard index, machine and suite file path are not compared.
std::string IdentityMismatch(const RunIdentity& expected, const RunIdentity& found);

/// The entries shard k of N runs: contiguous chunks, the first ones one longer, as
/// Bench2Drive's split_xml.py cuts its route file.
std::vector<std::size_t> ShardSlice(std::size_t count, int shard_index, int shard_count);

/// Writes `text` through a temporary file and a rename, so that a reader (or a kill) never sees
/// half a file. @throws InputError when the disk is full or the folder not writable.
void WriteFileAtomically(const std::filesystem::path& file, const std::string& text);

/// Wall seconds per route id, read from a timings.json; empty when there is none.
std::map<std::string, double> ReadTimings(const std::filesystem::path& file);

/// Writes timings.json: how the run was executed and the wall seconds per route.
void WriteTimings(const std::filesystem::path& file, int workers, const std::string& shard,
                  double wall_seconds, const std::vector<metrics::RouteRecord>& records,
                  const std::map<std::string, double>& seconds);

/// The checkpoint after a route: the records present, in suite order (possibly with gaps while
/// workers run out of order; progress[0] is then the number of records).
void WriteProgressCheckpoint(const std::filesystem::path& dir,
                             const std::vector<metrics::RouteRecord>& records,
                             const RunIdentity& identity);

/// The final files of a (shard of a) run: checkpoint.json, merged.json, leaderboard.md,
/// repetitions.json when repeated, manifest.json. Records in suite order.
RunSummary WriteFinalFiles(const std::filesystem::path& dir, const RunIdentity& identity,
                           const std::vector<metrics::RouteRecord>& records);

/// The run's own files (not routes/), for --overwrite.
inline constexpr const char* kRunFiles[] = {
    "checkpoint.json", "merged.json",   "merged_ability.json", "merged_efficiency_comfort.json",
    "leaderboard.md",  "manifest.json", "repetitions.json",    "timings.json"};

/// Refuses a folder holding a run unless `overwrite`, which removes that run's files first.
/// @throws InputError.
void PrepareFreshFolder(const std::filesystem::path& dir, bool overwrite);

}  // namespace loopbench::runner

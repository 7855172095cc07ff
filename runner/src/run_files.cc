// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "run_files.h"

#include <sys/utsname.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "loopbench/common/error.h"
#include "loopbench/metrics/results_io.h"
#include "loopbench/metrics/run_results.h"
#include "loopbench/metrics/tables.h"

#ifndef LOOPBENCH_GIT_COMMIT
#define LOOPBENCH_GIT_COMMIT "unknown"
#endif

namespace loopbench::runner {

namespace {

std::string Quote(const std::string& text) {
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      quoted += '\\';
      quoted += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\u%04x", c);
      quoted += escape;
    } else {
      quoted += c;
    }
  }
  return quoted + "\"";
}

std::string FormatNumber(double value) {
  char text[32];
  if (value == std::floor(value) && std::fabs(value) < 1e15) {
    std::snprintf(text, sizeof text, "%.0f", value);
    return text;
  }
  std::snprintf(text, sizeof text, "%.17g", value);
  // The shortest text that reads back as the same double.
  for (int digits = 1; digits <= 17; ++digits) {
    char shorter[32];
    std::snprintf(shorter, sizeof shorter, "%.*g", digits, value);
    if (std::strtod(shorter, nullptr) == value) return shorter;
  }
  return text;
}

std::string ReadText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "", "cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Reads the manifest and timings files this runner writes: flat `"key": value` pairs, one per
/// line (nested objects and lists keep the same layout). Not a general JSON reader.
class FlatReader {
 public:
  FlatReader(std::string file, std::string text) : file_(std::move(file)), text_(std::move(text)) {}

  /// The raw value after `"key": ` at or after `from`, up to the next `,` `}` or newline
  /// outside a string; `*end` is set past it.
  std::string Raw(const std::string& key, std::size_t from = 0, std::size_t* end = nullptr) const {
    const std::string needle = "\"" + key + "\": ";
    const std::size_t at = text_.find(needle, from);
    if (at == std::string::npos) throw InputError(file_, key, "is missing");
    std::size_t i = at + needle.size();
    std::string value;
    bool in_string = false;
    for (; i < text_.size(); ++i) {
      const char c = text_[i];
      if (in_string && c == '\\' && i + 1 < text_.size()) {
        value += text_[++i];
        continue;
      }
      if (c == '"') {
        in_string = !in_string;
        continue;
      }
      if (!in_string && (c == ',' || c == '}' || c == '\n')) break;
      value += c;
    }
    if (end != nullptr) *end = i;
    return value;
  }
  double Number(const std::string& key, std::size_t from = 0, std::size_t* end = nullptr) const {
    const std::string raw = Raw(key, from, end);
    char* stop = nullptr;
    const double value = std::strtod(raw.c_str(), &stop);
    if (raw.empty() || *stop != '\0') throw InputError(file_, key, "is not a number: " + raw);
    return value;
  }
  std::uint64_t Unsigned(const std::string& key, std::size_t from = 0,
                         std::size_t* end = nullptr) const {
    const std::string raw = Raw(key, from, end);
    char* stop = nullptr;
    const unsigned long long value = std::strtoull(raw.c_str(), &stop, 10);
    if (raw.empty() || *stop != '\0') throw InputError(file_, key, "is not an integer: " + raw);
    return value;
  }
  int Int(const std::string& key, std::size_t from = 0, std::size_t* end = nullptr) const {
    return static_cast<int>(Number(key, from, end));
  }
  const std::string& text() const { return text_; }

 private:
  std::string file_;
  std::string text_;
};

int RouteCount(const RunIdentity& identity) {
  return static_cast<int>(
      ShardSlice(identity.entries.size(), identity.shard_index, identity.shard_count).size());
}

std::string RepetitionsJson(const RunIdentity& identity,
                            const std::vector<metrics::RouteRecord>& records,
                            std::string* table_note) {
  const int k = identity.repetitions;
  std::map<std::string, const metrics::RouteRecord*> by_id;
  for (const auto& record : records) by_id[record.route_id] = &record;
  // Per repetition: the suite DS over its routes (missing count 0, as in Bench2Drive).
  std::vector<double> ds_sum(static_cast<std::size_t>(k), 0.0);
  std::vector<int> ds_count(static_cast<std::size_t>(k), 0);
  std::ostringstream routes;
  std::string current;
  std::vector<double> values;
  const auto flush_route = [&](const std::string& route) {
    if (route.empty()) return;
    double mean = 0.0;
    for (double v : values) mean += v;
    mean /= static_cast<double>(values.size());
    double var = 0.0;
    for (double v : values) var += (v - mean) * (v - mean);
    const double spread =
        values.size() > 1 ? std::sqrt(var / static_cast<double>(values.size() - 1)) : 0.0;
    routes << (routes.tellp() > 0 ? ",\n" : "") << "    {\"route\": " << Quote(route)
           << ", \"ds_mean\": " << FormatNumber(mean) << ", \"ds_std\": " << FormatNumber(spread)
           << "}";
    values.clear();
  };
  for (const RunEntry& entry : identity.entries) {
    const std::string route = entry.file_stem.substr(0, entry.file_stem.rfind("_rep"));
    if (route != current) {
      flush_route(current);
      current = route;
    }
    const auto found = by_id.find(entry.route_id);
    const double ds = found == by_id.end() ? 0.0 : found->second->score_composed;
    values.push_back(ds);
    ds_sum[static_cast<std::size_t>(entry.repetition)] += ds;
    ++ds_count[static_cast<std::size_t>(entry.repetition)];
  }
  flush_route(current);
  std::vector<double> per_rep;
  double mean = 0.0;
  for (int r = 0; r < k; ++r) {
    const auto i = static_cast<std::size_t>(r);
    per_rep.push_back(ds_count[i] > 0 ? ds_sum[i] / ds_count[i] : 0.0);
    mean += per_rep.back();
  }
  mean /= k;
  double var = 0.0;
  for (double v : per_rep) var += (v - mean) * (v - mean);
  const double spread = k > 1 ? std::sqrt(var / (k - 1)) : 0.0;

  std::ostringstream json;
  json << "{\n  \"repetitions\": " << k << ",\n  \"driving_score_per_repetition\": [";
  for (std::size_t i = 0; i < per_rep.size(); ++i)
    json << (i ? ", " : "") << FormatNumber(per_rep[i]);
  json << "],\n  \"driving_score_mean\": " << FormatNumber(mean)
       << ",\n  \"driving_score_std\": " << FormatNumber(spread) << ",\n  \"routes\": [\n"
       << routes.str() << "\n  ]\n}\n";
  char note[160];
  std::snprintf(note, sizeof note,
                "\nDS over %d repetitions: mean %.2f, sample std %.2f (repetitions.json)\n", k,
                mean, spread);
  *table_note = note;
  return json.str();
}

}  // namespace

RunIdentity BaseIdentity() {
  RunIdentity identity;
  identity.version = LOOPBENCH_VERSION;
  identity.git_commit = LOOPBENCH_GIT_COMMIT;
  utsname name{};
  if (uname(&name) == 0) {
    identity.machine_system = std::string(name.sysname) + " " + name.release + " " + name.machine;
  }
  identity.machine_cores = static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN));
  return identity;
}

std::string ManifestJson(const RunIdentity& identity) {
  std::ostringstream json;
  json << "{\n  \"loopbench_version\": " << Quote(identity.version)
       << ",\n  \"git_commit\": " << Quote(identity.git_commit)
       << ",\n  \"suite\": " << Quote(identity.suite_name)
       << ",\n  \"suite_file\": " << Quote(identity.suite_file)
       << ",\n  \"suite_hash\": " << Quote(identity.suite_hash)
       << ",\n  \"agent\": " << Quote(identity.agent)
       << ",\n  \"privileged\": " << (identity.privileged ? "true" : "false")
       << ",\n  \"suite_seed\": " << identity.suite_seed
       << ",\n  \"repetitions\": " << identity.repetitions << ",\n  \"shard\": \""
       << identity.shard_index << "/" << identity.shard_count << "\""
       << ",\n  \"route_timeout_s\": " << FormatNumber(identity.route_timeout_s)
       << ",\n  \"machine\": {\"system\": " << Quote(identity.machine_system)
       << ", \"cores\": " << identity.machine_cores << "}"
       << ",\n  \"routes\": " << identity.entries.size() << ",\n  \"episodes\": [";
  for (std::size_t i = 0; i < identity.entries.size(); ++i) {
    const RunEntry& entry = identity.entries[i];
    json << (i ? ",\n" : "\n") << "    {\"index\": " << entry.index
         << ", \"route_id\": " << Quote(entry.route_id) << ", \"file\": " << Quote(entry.file_stem)
         << ", \"repetition\": " << entry.repetition << ", \"seed\": " << entry.seed << "}";
  }
  json << "\n  ]\n}\n";
  return json.str();
}

RunIdentity ReadManifest(const std::filesystem::path& file) {
  const FlatReader reader(file.string(), ReadText(file));
  RunIdentity identity;
  identity.version = reader.Raw("loopbench_version");
  identity.git_commit = reader.Raw("git_commit");
  identity.suite_name = reader.Raw("suite");
  identity.suite_file = reader.Raw("suite_file");
  identity.suite_hash = reader.Raw("suite_hash");
  identity.agent = reader.Raw("agent");
  identity.privileged = reader.Raw("privileged") == "true";
  identity.suite_seed = reader.Unsigned("suite_seed");
  identity.repetitions = reader.Int("repetitions");
  const std::string shard = reader.Raw("shard");
  if (std::sscanf(shard.c_str(), "%d/%d", &identity.shard_index, &identity.shard_count) != 2) {
    throw InputError(file.string(), "shard", "is not k/N: " + shard);
  }
  identity.route_timeout_s = reader.Number("route_timeout_s");
  identity.machine_system = reader.Raw("system");
  identity.machine_cores = reader.Int("cores");
  const int count = reader.Int("routes");
  std::size_t at = reader.text().find("\"episodes\": [");
  if (at == std::string::npos) throw InputError(file.string(), "episodes", "is missing");
  for (int i = 0; i < count; ++i) {
    RunEntry entry;
    entry.index = reader.Int("index", at, &at);
    entry.route_id = reader.Raw("route_id", at, &at);
    entry.file_stem = reader.Raw("file", at, &at);
    entry.repetition = reader.Int("repetition", at, &at);
    entry.seed = reader.Unsigned("seed", at, &at);
    identity.entries.push_back(entry);
  }
  return identity;
}

std::string IdentityMismatch(const RunIdentity& expected, const RunIdentity& found) {
  const auto differ = [](const char* what, const std::string& a, const std::string& b) {
    return a == b ? std::string() : std::string(what) + " '" + b + "' (not '" + a + "')";
  };
  for (const std::string& reason : {differ("suite", expected.suite_name, found.suite_name),
                                    differ("suite hash", expected.suite_hash, found.suite_hash),
                                    differ("agent", expected.agent, found.agent),
                                    differ("repetitions", std::to_string(expected.repetitions),
                                           std::to_string(found.repetitions)),
                                    differ("shard count", std::to_string(expected.shard_count),
                                           std::to_string(found.shard_count)),
                                    differ("loopbench version", expected.version, found.version),
                                    differ("git commit", expected.git_commit, found.git_commit)}) {
    if (!reason.empty()) return reason;
  }
  if (expected.entries.size() != found.entries.size()) return "a different number of routes";
  for (std::size_t i = 0; i < expected.entries.size(); ++i) {
    if (expected.entries[i].route_id != found.entries[i].route_id ||
        expected.entries[i].seed != found.entries[i].seed) {
      return "route " + found.entries[i].route_id + " differs (id or seed)";
    }
  }
  return {};
}

std::vector<std::size_t> ShardSlice(std::size_t count, int shard_index, int shard_count) {
  LOOPBENCH_DEMAND(shard_count >= 1 && shard_index >= 1 && shard_index <= shard_count);
  const auto n = static_cast<std::size_t>(shard_count);
  const auto k = static_cast<std::size_t>(shard_index - 1);
  const std::size_t base = count / n;
  const std::size_t extra = count % n;
  const std::size_t begin = k * base + std::min(k, extra);
  const std::size_t size = base + (k < extra ? 1 : 0);
  std::vector<std::size_t> slice;
  for (std::size_t i = begin; i < begin + size; ++i) slice.push_back(i);
  return slice;
}

void WriteFileAtomically(const std::filesystem::path& file, const std::string& text) {
  const std::filesystem::path temporary = file.string() + ".tmp";
  bool written = false;
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    written = static_cast<bool>(out);
  }
  std::error_code error;
  if (!written) {
    std::filesystem::remove(temporary, error);
    throw InputError(file.string(), "", "cannot write (disk full or no permission)");
  }
  std::filesystem::rename(temporary, file, error);
  if (error) {
    std::filesystem::remove(temporary, error);
    throw InputError(file.string(), "", "cannot replace the file: " + error.message());
  }
}

std::map<std::string, double> ReadTimings(const std::filesystem::path& file) {
  std::map<std::string, double> seconds;
  if (!std::filesystem::exists(file)) return seconds;
  const FlatReader reader(file.string(), ReadText(file));
  std::size_t at = reader.text().find("\"routes\": [");
  while (at != std::string::npos && reader.text().find("\"route_id\": ", at) != std::string::npos) {
    const std::string id = reader.Raw("route_id", at, &at);
    seconds[id] = reader.Number("duration_system", at, &at);
  }
  return seconds;
}

void WriteTimings(const std::filesystem::path& file, int workers, const std::string& shard,
                  double wall_seconds, const std::vector<metrics::RouteRecord>& records,
                  const std::map<std::string, double>& seconds) {
  std::ostringstream json;
  json << "{\n  \"workers\": " << workers << ",\n  \"shard\": " << Quote(shard)
       << ",\n  \"wall_seconds\": " << FormatNumber(wall_seconds) << ",\n  \"routes\": [";
  bool first = true;
  for (const auto& record : records) {
    const auto found = seconds.find(record.route_id);
    if (found == seconds.end()) continue;
    json << (first ? "\n" : ",\n") << "    {\"route_id\": " << Quote(record.route_id)
         << ", \"duration_system\": " << FormatNumber(found->second) << "}";
    first = false;
  }
  json << "\n  ]\n}\n";
  WriteFileAtomically(file, json.str());
}

void WriteProgressCheckpoint(const std::filesystem::path& dir,
                             const std::vector<metrics::RouteRecord>& records,
                             const RunIdentity& identity) {
  metrics::WriteCheckpoint(dir / "checkpoint.json", records, RouteCount(identity));
}

RunSummary WriteFinalFiles(const std::filesystem::path& dir, const RunIdentity& identity,
                           const std::vector<metrics::RouteRecord>& records) {
  const int route_count = RouteCount(identity);
  RunSummary run;
  run.records = records;
  metrics::WriteCheckpoint(dir / "checkpoint.json", records, route_count);
  metrics::WriteMerged(dir / "merged.json", records, route_count);
  run.summary = metrics::Summarise(records, route_count);
  std::string title = identity.agent + " on " + identity.suite_name;
  if (identity.shard_count > 1) {
    title += " (shard " + std::to_string(identity.shard_index) + "/" +
             std::to_string(identity.shard_count) + ")";
  }
  run.table_markdown = metrics::FormatLeaderboardMarkdown({{title, run.summary}});
  if (identity.repetitions > 1 && identity.shard_count == 1) {
    std::string note;
    WriteFileAtomically(dir / "repetitions.json", RepetitionsJson(identity, records, &note));
    run.table_markdown += note;
  }
  WriteFileAtomically(dir / "leaderboard.md", run.table_markdown);
  WriteFileAtomically(dir / "manifest.json", ManifestJson(identity));
  // merged_ability.json and merged_efficiency_comfort.json, as `loopbench score` writes them
  // (Bench2Drive's published figures use its comfort quirks).
  metrics::WriteSummaryFiles(metrics::LoadRun(dir, metrics::ComfortMode::kBench2Drive),
                             metrics::ComfortMode::kBench2Drive);
  return run;
}

void PrepareFreshFolder(const std::filesystem::path& dir, bool overwrite) {
  const bool holds_run = std::filesystem::exists(dir / "checkpoint.json") ||
                         std::filesystem::exists(dir / "manifest.json");
  if (holds_run && !overwrite) {
    throw InputError(dir.string(), "checkpoint.json",
                     "the folder already holds a run; choose another --out, pass --resume to "
                     "finish it or --overwrite to replace it");
  }
  std::error_code error;
  if (holds_run) {
    // Only this runner's own files: a stale route file would be read by Bench2Drive's merge.
    for (const char* name : kRunFiles) std::filesystem::remove(dir / name, error);
    std::filesystem::remove_all(dir / "routes", error);
  }
  std::filesystem::create_directories(dir / "routes", error);
  if (error)
    throw InputError(dir.string(), "", "cannot create the results folder: " + error.message());
}

}  // namespace loopbench::runner

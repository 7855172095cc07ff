// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

#include "loopbench/common/trace.h"
#include "loopbench/metrics/criteria.h"
#include "loopbench/metrics/route_record.h"

namespace loopbench::metrics {

/// What a trace file holds besides the trace: enough to recompute the route's record.
struct TraceFileInfo {
  std::string record_id;  ///< The route record's route_id (e.g. "RouteScenario_3_rep0").
  std::string profile{"bench2drive"};  ///< CriteriaParams profile the route was scored with.
  std::string status_override;  ///< A harness status (e.g. "Failed - Agent crashed"), or empty.
  std::uint64_t seed{0};        ///< The episode seed.
  /// The format version the file was written in (ReadTrace, ReadTraceInfo).
  std::uint32_t format_version{0};
};

/// Version of the binary trace format WriteTrace writes. Version 2 added each tick's running
/// yield tests (TickRecord::emergency_vehicles_active); ReadTrace reads 1 (none) and 2.
inline constexpr std::uint32_t kTraceFormatVersion = 2;
/// The oldest version ReadTrace still reads.
inline constexpr std::uint32_t kOldestTraceFormatVersion = 1;

/// Writes `trace` as loopbench's binary trace file: the 8 bytes "LBTRACE\n", the format version
/// (uint32), then every field little-endian, doubles bit-exact, so a re-score reproduces the
/// record exactly. Atomic (temporary file, then rename).
void WriteTrace(const std::filesystem::path& file, const Trace& trace, const TraceFileInfo& info);

/// Reads a file WriteTrace wrote. @throws InputError naming the file, the byte offset (and
/// tick) and the reason for a wrong magic, another version, truncation or bad values.
Trace ReadTrace(const std::filesystem::path& file, TraceFileInfo* info = nullptr);

/// Only the TraceFileInfo at the start of a trace file (cheap). @throws InputError as ReadTrace.
TraceFileInfo ReadTraceInfo(const std::filesystem::path& file);

/// Every trace file (*.trace) in `routes_dir`, by the record id it belongs to.
/// @throws InputError when two traces claim the same record.
std::map<std::string, std::filesystem::path> FindTraces(const std::filesystem::path& routes_dir);

/// The status a record's trace cannot reproduce (a crash or set-up failure), else "".
std::string HarnessStatus(const RouteRecord& record);

/// Re-scores a trace file: the record the criteria give, with the stored harness status.
RouteRecord RescoreTrace(const Trace& trace, const TraceFileInfo& info);

/// Writes a route's loopbench files into `routes_dir`: <file_stem>.trace (WriteTrace) and
/// <file_stem>.loopbench.json (every infraction with its tick and position, comfort per window in
/// both modes, the first junction, the seed and the criteria profile). The runner calls it once per
/// route, after the record.
void WriteRouteFiles(const std::filesystem::path& routes_dir, const std::string& file_stem,
                     const Trace& trace, const RouteRecord& record, std::uint64_t seed,
                     const CriteriaParams& params = {});

/// 1-based index of the first dense-route point in a junction (0 when none).
int FirstJunctionIndex(const DenseRoute& route);

}  // namespace loopbench::metrics

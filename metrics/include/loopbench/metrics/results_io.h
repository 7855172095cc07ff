// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "loopbench/metrics/route_record.h"

namespace loopbench::metrics {

/// A record as Bench2Drive's checkpoint JSON holds it (one element of _checkpoint.records).
std::string RecordToJson(const RouteRecord& record);

/// Writes Bench2Drive's checkpoint schema ({"_checkpoint": {"global_record", "progress",
/// "records"}, "entry_status", "eligible", ...}) atomically (temporary file, then rename).
void WriteCheckpoint(const std::filesystem::path& file, const std::vector<RouteRecord>& records,
                     int route_count);

/// Writes Bench2Drive's merged.json ({"_checkpoint": {"records"}, "driving score",
/// "success rate", "eval num"}) atomically.
void WriteMerged(const std::filesystem::path& file, const std::vector<RouteRecord>& records,
                 int route_count);

/// Reads the records of a checkpoint or merged file, loopbench's or Bench2Drive's own.
/// @throws InputError naming the file, the record and the field.
std::vector<RouteRecord> ReadRecords(const std::filesystem::path& file);

}  // namespace loopbench::metrics

// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/metrics/tables.h"

#include <cstdio>

namespace loopbench::metrics {

namespace {
std::string TwoDecimals(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.2f", value);
  return buffer;
}

std::string EscapeCell(const std::string& text) {
  std::string escaped;
  for (const char c : text) {
    if (c == '|') escaped += '\\';
    escaped += (c == '\n' || c == '\r') ? ' ' : c;
  }
  return escaped;
}
}  // namespace

std::string FormatLeaderboardMarkdown(const std::vector<LeaderboardRow>& rows) {
  std::string table = "| Run | Routes | RC | IS | DS | SR(%) |\n|---|---:|---:|---:|---:|---:|\n";
  for (const LeaderboardRow& row : rows) {
    const SuiteSummary& s = row.summary;
    table += "| " + EscapeCell(row.name) + " | " + std::to_string(s.evaluated) + "/" +
             std::to_string(s.route_count) + " | " + TwoDecimals(s.mean_route_completion) + " | " +
             TwoDecimals(s.mean_infraction_score) + " | " + TwoDecimals(s.driving_score) + " | " +
             TwoDecimals(s.success_rate * 100.0) + " |\n";
  }
  return table;
}

}  // namespace loopbench::metrics

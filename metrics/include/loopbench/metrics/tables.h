// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>
#include <vector>

#include "loopbench/metrics/route_record.h"

namespace loopbench::metrics {

/// One row of a leaderboard: a run's name and its summary.
struct LeaderboardRow {
  std::string name;
  SuiteSummary summary;
};

/// The RC / IS / DS / SR table in Markdown, two decimals, SR in percent.
std::string FormatLeaderboardMarkdown(const std::vector<LeaderboardRow>& rows);

}  // namespace loopbench::metrics

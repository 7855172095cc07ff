// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "loopbench/metrics/route_record.h"
#include "loopbench/metrics/run_results.h"

namespace loopbench::metrics {

/// One row of a leaderboard: a run's name and its summary.
struct LeaderboardRow {
  std::string name;
  SuiteSummary summary;
};

/// The RC / IS / DS / SR table in Markdown, two decimals, SR in percent.
std::string FormatLeaderboardMarkdown(const std::vector<LeaderboardRow>& rows);

/// Output formats of `loopbench table`.
enum class TableFormat { kMarkdown, kLatex, kCsv, kHtml };
/// "md", "tex", "csv" or "html". @throws InputError for another name.
TableFormat TableFormatByName(const std::string& name);

/// A paper table: one row per run, one column per figure (higher is better in every column).
struct Table {
  std::string title;
  std::vector<std::string> columns;
  std::vector<std::string> rows;
  std::vector<std::vector<std::optional<double>>> values;  ///< [row][column]; nullopt: n/a.
  std::vector<std::string> notes;  ///< Printed under the table (why a value is n/a, ...).
};

/// Bench2Drive's table: DS, SR(%), Efficiency, Comfort, the five abilities (%) and their mean.
Table Bench2DriveTable(const std::vector<std::string>& names,
                       const std::vector<Bench2DriveSummary>& summaries);

/// DOS's table: RC, IS, DS per DOS type and the average DS.
Table DosTable(const std::vector<std::string>& names, const std::vector<DosSummary>& summaries);

/// Markdown, LaTeX (booktabs, the best value per column in bold) or CSV; two decimals, "n/a"
/// (Markdown, LaTeX) or an empty cell (CSV) for a missing value.
std::string FormatTable(const Table& table, TableFormat format);

/// A self-contained HTML page (no external assets): every table, then a bar chart per column
/// as inline SVG.
std::string FormatHtmlPage(const std::vector<Table>& tables, const std::string& title);

}  // namespace loopbench::metrics

// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/metrics/tables.h"

#include <algorithm>
#include <cstdio>

#include "loopbench/common/error.h"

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

TableFormat TableFormatByName(const std::string& name) {
  if (name == "md" || name == "markdown") return TableFormat::kMarkdown;
  if (name == "tex" || name == "latex") return TableFormat::kLatex;
  if (name == "csv") return TableFormat::kCsv;
  if (name == "html") return TableFormat::kHtml;
  throw InputError("command line", name, "unknown table format (known: md, tex, csv, html)");
}

namespace {

std::optional<double> Percent(std::optional<double> fraction) {
  if (!fraction) return std::nullopt;
  return *fraction * 100.0;
}

std::string Cell(const std::optional<double>& value, const char* missing) {
  return value ? TwoDecimals(*value) : std::string(missing);
}

/// Per column, the best (largest) value as printed, so ties in two decimals all count.
std::vector<std::string> BestPerColumn(const Table& table) {
  std::vector<std::string> best(table.columns.size());
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    std::optional<double> top;
    for (const auto& row : table.values) {
      if (row[c] && (!top || *row[c] > *top)) top = row[c];
    }
    if (top) best[c] = TwoDecimals(*top);
  }
  return best;
}

std::string LatexEscape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
      case '%':
      case '$':
      case '#':
      case '_':
      case '{':
      case '}':
        out += '\\';
        out += c;
        break;
      case '~':
        out += "\\textasciitilde{}";
        break;
      case '^':
        out += "\\textasciicircum{}";
        break;
      case '\\':
        out += "\\textbackslash{}";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string CsvCell(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string HtmlEscape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace

Table Bench2DriveTable(const std::vector<std::string>& names,
                       const std::vector<Bench2DriveSummary>& summaries) {
  Table table;
  table.title = "Bench2Drive";
  table.columns = {"DS", "SR(%)", "Efficiency", "Comfort"};
  for (const Ability ability : kAllAbilities) {
    table.columns.push_back(std::string(AbilityTitle(ability)) + "(%)");
  }
  table.columns.push_back("Mean(%)");
  for (std::size_t r = 0; r < summaries.size(); ++r) {
    const Bench2DriveSummary& s = summaries[r];
    table.rows.push_back(names[r]);
    std::vector<std::optional<double>> row = {s.suite.driving_score, s.suite.success_rate * 100.0,
                                              s.efficiency, s.comfort};
    for (const Ability ability : kAllAbilities)
      row.push_back(Percent(s.abilities.at(ability).value));
    row.push_back(Percent(s.abilities.mean));
    table.values.push_back(row);
    for (const std::string& note : s.notes) table.notes.push_back(names[r] + ": " + note);
    table.notes.push_back(names[r] + ": Comfort mode " + std::string(ToString(s.comfort_mode)) +
                          ", " + std::to_string(s.suite.evaluated) + "/" +
                          std::to_string(s.suite.route_count) + " routes");
  }
  return table;
}

Table DosTable(const std::vector<std::string>& names, const std::vector<DosSummary>& summaries) {
  Table table;
  table.title = "DOS";
  for (int k = 1; k <= 4; ++k) {
    const std::string type = "DOS_0" + std::to_string(k);
    table.columns.push_back(type + " RC");
    table.columns.push_back(type + " IS");
    table.columns.push_back(type + " DS");
  }
  table.columns.push_back("Average DS");
  for (std::size_t r = 0; r < summaries.size(); ++r) {
    table.rows.push_back(names[r]);
    std::vector<std::optional<double>> row;
    for (const auto& type : summaries[r].types) {
      if (type) {
        row.insert(row.end(),
                   {type->route_completion, type->infraction_score, type->driving_score});
      } else {
        row.insert(row.end(), {std::nullopt, std::nullopt, std::nullopt});
      }
    }
    row.push_back(summaries[r].average_driving_score);
    table.values.push_back(row);
  }
  return table;
}

std::string FormatTable(const Table& table, TableFormat format) {
  std::string out;
  const std::vector<std::string> best = BestPerColumn(table);
  switch (format) {
    case TableFormat::kMarkdown: {
      out += "| Method |";
      for (const std::string& column : table.columns) out += " " + EscapeCell(column) + " |";
      out += "\n|---|";
      for (std::size_t c = 0; c < table.columns.size(); ++c) out += "---:|";
      out += "\n";
      for (std::size_t r = 0; r < table.rows.size(); ++r) {
        out += "| " + EscapeCell(table.rows[r]) + " |";
        for (const auto& value : table.values[r]) {
          // Piecewise: GCC 12 at -O3 warns falsely (-Wrestrict) on "..." + std::string.
          out += ' ';
          out += Cell(value, "n/a");
          out += " |";
        }
        out += "\n";
      }
      for (const std::string& note : table.notes) out += "\n- " + EscapeCell(note);
      if (!table.notes.empty()) out += "\n";
      break;
    }
    case TableFormat::kLatex: {
      out += "% " + table.title + " table; requires \\usepackage{booktabs}\n";
      out += "\\begin{tabular}{l" + std::string(table.columns.size(), 'r') + "}\n\\toprule\n";
      out += "Method";
      for (const std::string& column : table.columns) out += " & " + LatexEscape(column);
      out += " \\\\\n\\midrule\n";
      for (std::size_t r = 0; r < table.rows.size(); ++r) {
        out += LatexEscape(table.rows[r]);
        for (std::size_t c = 0; c < table.columns.size(); ++c) {
          const std::string cell = Cell(table.values[r][c], "n/a");
          const bool bold = table.values[r][c] && cell == best[c] && table.rows.size() > 1;
          out += " & " + (bold ? "\\textbf{" + cell + "}" : cell);
        }
        out += " \\\\\n";
      }
      out += "\\bottomrule\n\\end{tabular}\n";
      for (const std::string& note : table.notes) out += "% " + note + "\n";
      break;
    }
    case TableFormat::kCsv: {
      out += "method";
      for (const std::string& column : table.columns) out += "," + CsvCell(column);
      out += "\n";
      for (std::size_t r = 0; r < table.rows.size(); ++r) {
        out += CsvCell(table.rows[r]);
        for (const auto& value : table.values[r]) {
          out += ',';
          out += Cell(value, "");
        }
        out += "\n";
      }
      break;
    }
    case TableFormat::kHtml:
      out = FormatHtmlPage({table}, table.title);
      break;
  }
  return out;
}

std::string FormatHtmlPage(const std::vector<Table>& tables, const std::string& title) {
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
      HtmlEscape(title) +
      "</title>\n<style>\nbody{font-family:sans-serif;margin:2em}\n"
      "table{border-collapse:collapse;margin-bottom:1em}\n"
      "td,th{border-bottom:1px solid #ccc;padding:4px 10px;text-align:right}\n"
      "td:first-child,th:first-child{text-align:left}\n.best{font-weight:bold}\n"
      ".chart{display:inline-block;margin:0 1.5em 1.5em 0;vertical-align:top}\n"
      ".note{color:#555;font-size:90%}\n</style>\n</head>\n<body>\n<h1>" +
      HtmlEscape(title) + "</h1>\n";
  for (const Table& table : tables) {
    const std::vector<std::string> best = BestPerColumn(table);
    out += "<h2>" + HtmlEscape(table.title) + "</h2>\n<table>\n<tr><th>Method</th>";
    for (const std::string& column : table.columns) out += "<th>" + HtmlEscape(column) + "</th>";
    out += "</tr>\n";
    for (std::size_t r = 0; r < table.rows.size(); ++r) {
      out += "<tr><td>" + HtmlEscape(table.rows[r]) + "</td>";
      for (std::size_t c = 0; c < table.columns.size(); ++c) {
        const std::string cell = Cell(table.values[r][c], "n/a");
        const bool bold = table.values[r][c] && cell == best[c] && table.rows.size() > 1;
        out += bold ? "<td class=\"best\">" + cell + "</td>" : "<td>" + cell + "</td>";
      }
      out += "</tr>\n";
    }
    out += "</table>\n";
    for (const std::string& note : table.notes) {
      out += "<p class=\"note\">" + HtmlEscape(note) + "</p>\n";
    }
    // One horizontal bar chart per column, scaled to the column's largest value.
    constexpr int kBarHeight = 18;
    constexpr int kLabelWidth = 160;
    constexpr int kBarWidth = 240;
    for (std::size_t c = 0; c < table.columns.size(); ++c) {
      double top = 0.0;
      for (const auto& row : table.values) {
        if (row[c]) top = std::max(top, *row[c]);
      }
      const int height = static_cast<int>(table.rows.size()) * (kBarHeight + 4) + 24;
      out += "<div class=\"chart\"><svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
             std::to_string(kLabelWidth + kBarWidth + 60) + "\" height=\"" +
             std::to_string(height) + "\" role=\"img\" aria-label=\"" +
             HtmlEscape(table.title + " " + table.columns[c]) +
             "\">\n<text x=\"0\" y=\"14\" "
             "font-weight=\"bold\">" +
             HtmlEscape(table.columns[c]) + "</text>\n";
      for (std::size_t r = 0; r < table.rows.size(); ++r) {
        const int y = 22 + static_cast<int>(r) * (kBarHeight + 4);
        const auto& value = table.values[r][c];
        const double fraction = value && top > 0.0 ? std::max(0.0, *value) / top : 0.0;
        const int width = static_cast<int>(fraction * kBarWidth + 0.5);
        out += "<text x=\"0\" y=\"" + std::to_string(y + 13) + "\">" + HtmlEscape(table.rows[r]) +
               "</text><rect x=\"" + std::to_string(kLabelWidth) + "\" y=\"" + std::to_string(y) +
               "\" width=\"" + std::to_string(width) + "\" height=\"" + std::to_string(kBarHeight) +
               "\" fill=\"#4a78b5\"/><text x=\"" + std::to_string(kLabelWidth + width + 4) +
               "\" y=\"" + std::to_string(y + 13) + "\">" + Cell(value, "n/a") + "</text>\n";
      }
      out += "</svg></div>\n";
    }
  }
  out += "</body>\n</html>\n";
  return out;
}

}  // namespace loopbench::metrics

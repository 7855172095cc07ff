// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/metrics/tables.h"

#include <gtest/gtest.h>

#include "loopbench/common/error.h"
#include "loopbench/metrics/run_results.h"

namespace loopbench::metrics {
namespace {

Bench2DriveSummary Summary(double ds, double sr, std::optional<double> efficiency) {
  Bench2DriveSummary s;
  s.suite.driving_score = ds;
  s.suite.success_rate = sr;
  s.suite.route_count = 220;
  s.suite.evaluated = 220;
  s.efficiency = efficiency;
  for (AbilityScore& a : s.abilities.abilities) {
    a.routes = 10;
    a.successes = 3;
    a.value = 0.3;
  }
  s.abilities.mean = 0.3;
  return s;
}

Table TwoRuns() {
  return Bench2DriveTable({"UniAD-Base", "VAD"}, {Summary(45.806, 0.163636, 129.21),
                                                  Summary(42.35, 0.1591, std::nullopt)});
}

TEST(Tables, Bench2DriveMarkdownHasThePapersColumns) {
  const std::string md = FormatTable(TwoRuns(), TableFormat::kMarkdown);
  EXPECT_NE(md.find("| Method | DS | SR(%) | Efficiency | Comfort | Overtaking(%) | Merging(%) | "
                    "Emergency Brake(%) | Give Way(%) | Traffic Signs(%) | Mean(%) |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| UniAD-Base | 45.81 | 16.36 | 129.21 | n/a | 30.00 |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| VAD | 42.35 | 15.91 | n/a |"), std::string::npos) << md;
}

TEST(Tables, LatexUsesBooktabsAndBoldsTheBestPerColumn) {
  const std::string tex = FormatTable(TwoRuns(), TableFormat::kLatex);
  EXPECT_NE(tex.find("\\toprule"), std::string::npos);
  EXPECT_NE(tex.find("\\bottomrule"), std::string::npos);
  EXPECT_NE(tex.find("UniAD-Base & \\textbf{45.81} & \\textbf{16.36} & \\textbf{129.21} & n/a"),
            std::string::npos)
      << tex;
  EXPECT_NE(tex.find("VAD & 42.35 & 15.91 & n/a"), std::string::npos) << tex;
  EXPECT_NE(tex.find("SR(\\%)"), std::string::npos);
  // Equal values (the abilities) are all best.
  EXPECT_NE(tex.find("VAD & 42.35 & 15.91 & n/a & n/a & \\textbf{30.00}"), std::string::npos);
}

TEST(Tables, CsvLeavesMissingValuesEmpty) {
  const std::string csv = FormatTable(TwoRuns(), TableFormat::kCsv);
  EXPECT_NE(csv.find("VAD,42.35,15.91,,,30.00"), std::string::npos) << csv;
}

TEST(Tables, HtmlIsSelfContainedWithABarChartPerMetric) {
  const std::string html = FormatHtmlPage({TwoRuns()}, "results");
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("src="), std::string::npos);
  std::size_t charts = 0;
  for (std::size_t at = html.find("<svg"); at != std::string::npos;
       at = html.find("<svg", at + 1)) {
    ++charts;
  }
  EXPECT_EQ(charts, TwoRuns().columns.size());
}

TEST(Tables, DosTablePerType) {
  RunResults run;
  run.name = "expert";
  const auto add = [&run](const std::string& scenario, double rc, double penalty) {
    RouteRecord record;
    record.route_id = scenario;
    record.scenario_type = scenario;
    record.score_route = rc;
    record.score_penalty = penalty;
    record.score_composed = rc * penalty;
    run.records.push_back(record);
  };
  add("DOS_01_0", 100.0, 1.0);
  add("DOS_01_1", 50.0, 0.6);   // type 1: RC 75, IS 0.8, DS 65
  add("DOS_03_0", 100.0, 0.7);  // type 3: DS 70
  const DosSummary summary = SummariseDos(run);
  ASSERT_TRUE(summary.types[0]);
  EXPECT_DOUBLE_EQ(summary.types[0]->route_completion, 75.0);
  EXPECT_DOUBLE_EQ(summary.types[0]->infraction_score, 0.8);
  EXPECT_DOUBLE_EQ(summary.types[0]->driving_score, 65.0);
  EXPECT_FALSE(summary.types[1]);
  EXPECT_DOUBLE_EQ(*summary.average_driving_score, 67.5);
  const std::string md = FormatTable(DosTable({"expert"}, {summary}), TableFormat::kMarkdown);
  EXPECT_NE(md.find("| expert | 75.00 | 0.80 | 65.00 | n/a | n/a | n/a | 100.00 | 0.70 | 70.00 | "
                    "n/a | n/a | n/a | 67.50 |"),
            std::string::npos)
      << md;
}

TEST(Tables, RouteSetDifferencesNameTheMissingRoutes) {
  RunResults a;
  a.name = "a";
  RunResults b;
  b.name = "b";
  for (const char* id : {"r1", "r2", "r3"}) {
    RouteRecord record;
    record.route_id = id;
    a.records.push_back(record);
    if (std::string(id) != "r2") b.records.push_back(record);
  }
  const std::vector<std::string> lines = RouteSetDifferences({a, b});
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NE(lines[0].find("b ("), std::string::npos);
  EXPECT_NE(lines[0].find("lacks 1 route(s) other runs have: r2"), std::string::npos) << lines[0];
  EXPECT_TRUE(RouteSetDifferences({a, a}).empty());
}

TEST(Tables, FormatNames) {
  EXPECT_EQ(TableFormatByName("tex"), TableFormat::kLatex);
  EXPECT_THROW(TableFormatByName("xlsx"), InputError);
}

}  // namespace
}  // namespace loopbench::metrics

// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/metrics/abilities.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "loopbench/metrics/results_io.h"
#include "loopbench/metrics/run_results.h"

namespace loopbench::metrics {
namespace {

namespace fs = std::filesystem;

RouteRecord Record(const std::string& id, const std::string& scenario, bool success,
                   double score_route = 100.0) {
  RouteRecord record;
  record.route_id = id;
  record.scenario_type = scenario;
  for (const char* key : kInfractionKeys) record.infractions[key];
  record.status = success ? "Completed" : "Failed - TickRuntime";
  record.score_route = score_route;
  return record;
}

TEST(Abilities, ScenarioTypeDropsTheInstanceNumber) {
  EXPECT_EQ(ScenarioTypeOf("SignalizedJunctionRightTurn_1"), "SignalizedJunctionRightTurn");
  EXPECT_EQ(ScenarioTypeOf("T_Junction"), "T_Junction");
  EXPECT_EQ(ScenarioTypeOf("DOS_01_12"), "DOS_01");
}

TEST(Abilities, MappingHasTypesInTwoAbilities) {
  EXPECT_EQ(AbilitiesOf("EnterActorFlow"),
            (std::vector<Ability>{Ability::kMerging, Ability::kTrafficSigns}));
  EXPECT_EQ(AbilitiesOf("YieldToEmergencyVehicle"), std::vector<Ability>{Ability::kGiveWay});
  EXPECT_TRUE(AbilitiesOf("DOS_01").empty());
}

TEST(Abilities, SuccessesOverRoutesPresentAndTheJunctionRule) {
  std::vector<RouteRecord> records = {
      Record("1", "Accident_1", true), Record("2", "Accident_2", false),
      Record("3", "InvadingTurn_1", false),
      // Traffic_Signs (and Emergency_Brake) routes that failed: 50 % RC.
      Record("4", "PedestrianCrossing_1", false, 50.0),
      Record("5", "PedestrianCrossing_2", false, 50.0),
      Record("6", "PedestrianCrossing_3", false, 50.0)};
  records[4].infractions["red_light"].push_back("Agent ran a red light 3 at (x=1.0, y=2.0, z=0.0)");
  // Route 4: 0.5 > (30 + 8) / 100 passes; 5: ran a red light; 6: first junction too far.
  const std::map<std::string, JunctionInfo> junctions = {
      {"4", {30, 100}}, {"5", {30, 100}}, {"6", {43, 100}}};
  const AbilityScores scores =
      ComputeAbilities(records, &junctions, {{"Accident", "1"}, {"HardBreakRoute", "99"}});
  EXPECT_DOUBLE_EQ(*scores.at(Ability::kOvertaking).value, 0.5);
  EXPECT_DOUBLE_EQ(*scores.at(Ability::kGiveWay).value, 0.0);
  EXPECT_DOUBLE_EQ(*scores.at(Ability::kEmergencyBrake).value, 0.0);
  EXPECT_EQ(scores.at(Ability::kTrafficSigns).successes, 1);
  EXPECT_DOUBLE_EQ(*scores.at(Ability::kTrafficSigns).value, 1.0 / 3.0);
  EXPECT_FALSE(scores.at(Ability::kMerging).value);  // no Merging route: unknown, not 0
  EXPECT_FALSE(scores.mean);
  ASSERT_EQ(scores.crashed.size(), 1u);
  EXPECT_EQ(scores.crashed[0].second, "99");

  // Without junction facts a failed Traffic_Signs route cannot be decided.
  const AbilityScores unknown = ComputeAbilities(records, nullptr);
  EXPECT_FALSE(unknown.at(Ability::kTrafficSigns).value);
  EXPECT_FALSE(unknown.note.empty());
}

TEST(Efficiency, ParsesPercentagesAsTheScriptDoes) {
  RouteRecord a = Record("1", "Accident_1", true);
  a.infractions["min_speed_infractions"] = {
      "Average speed is 179.64% of the surrounding traffic's one",
      "Average speed is 100% of the surrounding traffic's one",
      "Average speed is 1500.5% of the surrounding traffic's one"};  // > 1000: dropped
  RouteRecord b = Record("2", "Accident_2", true);
  b.infractions["min_speed_infractions"] = {
      "Average speed is 60.0% of the surrounding traffic's one"};
  const RouteRecord none = Record("3", "Accident_3", true);  // skipped
  EXPECT_EQ(MinSpeedPercentages(a), (std::vector<double>{179.64, 100.0}));
  EXPECT_DOUBLE_EQ(*Efficiency({a, b, none}), ((179.64 + 100.0) / 2.0 + 60.0) / 2.0);
  EXPECT_FALSE(Efficiency({none}));
}

double Round2(double value) { return std::round(value * 100.0) / 100.0; }

const fs::path kZoo = fs::path(LOOPBENCH_SHARED_DATA) / "bench2drivezoo";

// The published UniAD-Base row (Bench2Drive's README table).
TEST(Bench2DriveZoo, UniADBaseAbilitiesAndEfficiency) {
  const fs::path file = kZoo / "UniAD-Base.json";
  if (!fs::exists(file)) GTEST_SKIP() << "no Bench2DriveZoo results at " << file;
  const RunResults run = LoadRun(file, ComfortMode::kBench2Drive);
  const Bench2DriveSummary summary = SummariseBench2Drive(run, ComfortMode::kBench2Drive);
  EXPECT_DOUBLE_EQ(Round2(summary.suite.driving_score), 45.81);
  EXPECT_DOUBLE_EQ(Round2(summary.suite.success_rate * 100.0), 16.36);
  EXPECT_DOUBLE_EQ(Round2(*summary.efficiency), 129.21);
  EXPECT_DOUBLE_EQ(Round2(*summary.abilities.at(Ability::kMerging).value * 100.0), 14.10);
  EXPECT_DOUBLE_EQ(Round2(*summary.abilities.at(Ability::kOvertaking).value * 100.0), 17.78);
  EXPECT_DOUBLE_EQ(Round2(*summary.abilities.at(Ability::kEmergencyBrake).value * 100.0), 21.67);
  EXPECT_DOUBLE_EQ(Round2(*summary.abilities.at(Ability::kGiveWay).value * 100.0), 10.00);
  // Traffic Signs and Comfort need the CARLA map and per-tick files: no number.
  EXPECT_FALSE(summary.abilities.at(Ability::kTrafficSigns).value);
  EXPECT_FALSE(summary.abilities.mean);
  EXPECT_FALSE(summary.comfort);
}

/// The number after `"key": ` in a JSON text (Python writes the shortest round-trip digits).
double StoredNumber(const fs::path& file, const std::string& key) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  const std::size_t at = text.find("\"" + key + "\": ");
  if (at == std::string::npos) return std::nan("");
  return std::strtod(text.c_str() + at + key.size() + 4, nullptr);
}

// merge_route_json.py adds score_composed in its checkpoints' order (bench2drive220.xml's, by
// route number) before it sorts the records: the same order gives the stored float exactly,
// the merged file's own (descending) order does not.
TEST(Bench2DriveZoo, UniADBaseDrivingScoreToTheLastDigit) {
  const fs::path file = kZoo / "UniAD-Base.json";
  if (!fs::exists(file)) GTEST_SKIP() << "no Bench2DriveZoo results at " << file;
  const double stored_ds = StoredNumber(file, "driving score");
  const double stored_sr = StoredNumber(file, "success rate");
  const RunResults run = LoadRun(file, ComfortMode::kBench2Drive);
  const SuiteSummary summary = Summarise(run.records, run.route_count);
  EXPECT_EQ(summary.driving_score, stored_ds);
  EXPECT_EQ(summary.success_rate, stored_sr);
  double file_order = 0.0;
  for (const RouteRecord& record : run.records) file_order += record.score_composed;
  EXPECT_NE(file_order / kBench2DriveRouteCount, stored_ds);
}

TEST(Bench2DriveZoo, VadEfficiency) {
  const fs::path file = kZoo / "VAD.json";
  if (!fs::exists(file)) GTEST_SKIP() << "no Bench2DriveZoo results at " << file;
  EXPECT_DOUBLE_EQ(Round2(*Efficiency(ReadRecords(file))), 157.95);  // the table prints 157.94
}

}  // namespace
}  // namespace loopbench::metrics

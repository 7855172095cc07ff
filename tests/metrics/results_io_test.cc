// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/metrics/results_io.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "loopbench/common/error.h"
#include "loopbench/metrics/criteria.h"

#include "trace_builders.h"

namespace loopbench::metrics {
namespace {

namespace fs = std::filesystem;

std::string ReadText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

void WriteText(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
}

class ResultsIo : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("loopbench_metrics_" + std::string(info->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// A record the evaluator produced, with a collision, for round trips.
  static RouteRecord Evaluated(const std::string& route_id, int index) {
    Trace trace{testing::StraightHeader(100.0), testing::DriveStraight(0.0, 5.0, 300)};
    trace.header.route_id = route_id;
    testing::AddContact(trace.ticks[40], 12, ActorKind::kVehicle);
    RouteRecord record = EvaluateTrace(trace);
    record.index = index;
    record.town = "Town01";
    record.scenario_type = "SignalizedJunctionRightTurn_1";
    record.weather_id = "0";
    record.save_name = route_id + "_Town01_SignalizedJunctionRightTurn_1_0";
    record.duration_system = 12.345;
    return record;
  }

  fs::path dir_;
};

void ExpectSameRecord(const RouteRecord& a, const RouteRecord& b) {
  EXPECT_EQ(a.route_id, b.route_id);
  EXPECT_EQ(a.index, b.index);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.score_route, b.score_route);
  EXPECT_EQ(a.score_penalty, b.score_penalty);
  EXPECT_EQ(a.score_composed, b.score_composed);
  EXPECT_EQ(a.infractions, b.infractions);
  EXPECT_EQ(a.duration_game, b.duration_game);
  EXPECT_EQ(a.duration_system, b.duration_system);
  EXPECT_EQ(a.route_length, b.route_length);
  EXPECT_EQ(a.town, b.town);
  EXPECT_EQ(a.scenario_type, b.scenario_type);
  EXPECT_EQ(a.weather_id, b.weather_id);
  EXPECT_EQ(a.save_name, b.save_name);
}

TEST_F(ResultsIo, RecordJsonHasBench2DrivesKeysInOrder) {
  const std::string json = RecordToJson(Evaluated("RouteScenario_7_rep0", 3));
  std::size_t at = 0;
  for (const char* key : {"\"index\": 3",
                          "\"route_id\": \"RouteScenario_7_rep0\"",
                          "\"scenario_name\"",
                          "\"weather_id\"",
                          "\"save_name\"",
                          "\"status\": \"Failed\"",
                          "\"num_infractions\": 13",
                          "\"infractions\"",
                          "\"collisions_layout\": []",
                          "\"collisions_pedestrian\"",
                          "\"collisions_vehicle\"",
                          "\"red_light\"",
                          "\"stop_infraction\"",
                          "\"outside_route_lanes\"",
                          "\"min_speed_infractions\"",
                          "\"yield_emergency_vehicle_infractions\"",
                          "\"scenario_timeouts\"",
                          "\"route_dev\"",
                          "\"vehicle_blocked\"",
                          "\"route_timeout\"",
                          "\"scores\"",
                          "\"score_route\": 74.0",
                          "\"score_penalty\": 0.6",
                          "\"score_composed\": 44.4",
                          "\"meta\"",
                          "\"route_length\": 100.0",
                          "\"duration_game\": 15.0",
                          "\"duration_system\": 12.345",
                          "\"town_name\": \"Town01\""}) {
    const std::size_t found = json.find(key, at);
    ASSERT_NE(found, std::string::npos) << key << "\n" << json;
    at = found;
  }
  EXPECT_EQ(json, RecordToJson(Evaluated("RouteScenario_7_rep0", 3)));
}

TEST_F(ResultsIo, CheckpointRoundTripIsExactAndDeterministic) {
  const std::vector<RouteRecord> records = {Evaluated("RouteScenario_7_rep0", 0),
                                            Evaluated("RouteScenario_12_rep0", 1)};
  WriteCheckpoint(dir_ / "a.json", records, 2);
  WriteCheckpoint(dir_ / "b.json", records, 2);
  EXPECT_FALSE(fs::exists(dir_ / "a.json.tmp"));
  EXPECT_EQ(ReadText(dir_ / "a.json"), ReadText(dir_ / "b.json"));
  const std::string text = ReadText(dir_ / "a.json");
  EXPECT_NE(text.find("\"entry_status\": \"Finished\""), std::string::npos);
  EXPECT_NE(text.find("\"progress\": [\n            2,\n            2\n        ]"),
            std::string::npos);
  EXPECT_NE(text.find("\"Avg. driving score\""), std::string::npos);

  const std::vector<RouteRecord> read = ReadRecords(dir_ / "a.json");
  ASSERT_EQ(read.size(), 2u);
  ExpectSameRecord(read[0], records[0]);
  ExpectSameRecord(read[1], records[1]);

  // Writing what was read gives the same bytes again.
  WriteCheckpoint(dir_ / "c.json", read, 2);
  EXPECT_EQ(ReadText(dir_ / "c.json"), text);
}

TEST_F(ResultsIo, UnfinishedCheckpointHasNoGlobalRecord) {
  WriteCheckpoint(dir_ / "a.json", {Evaluated("RouteScenario_7_rep0", 0)}, 5);
  const std::string text = ReadText(dir_ / "a.json");
  EXPECT_NE(text.find("\"global_record\": {}"), std::string::npos);
  EXPECT_NE(text.find("\"entry_status\": \"Started\""), std::string::npos);
  EXPECT_NE(text.find("\"eligible\": false"), std::string::npos);
  EXPECT_EQ(ReadRecords(dir_ / "a.json").size(), 1u);
}

TEST_F(ResultsIo, MergedSortsByRouteIdDescendingAndDropsIndex) {
  const std::vector<RouteRecord> records = {Evaluated("RouteScenario_12_rep0", 0),
                                            Evaluated("RouteScenario_7_rep0", 1),
                                            Evaluated("RouteScenario_3_rep0", 2)};
  WriteMerged(dir_ / "merged.json", records, 220);
  const std::string text = ReadText(dir_ / "merged.json");
  EXPECT_EQ(text.find("\"index\""), std::string::npos);
  const std::size_t seven = text.find("RouteScenario_7_rep0");
  const std::size_t three = text.find("RouteScenario_3_rep0");
  const std::size_t twelve = text.find("RouteScenario_12_rep0");
  EXPECT_LT(seven, three);  // string order, as merge_route_json.py sorts
  EXPECT_LT(three, twelve);
  EXPECT_NE(text.find("\"eval num\": 3"), std::string::npos);
  const std::vector<RouteRecord> read = ReadRecords(dir_ / "merged.json");
  ASSERT_EQ(read.size(), 3u);
  EXPECT_EQ(read[0].route_id, "RouteScenario_7_rep0");
  // Merged files have no index: ReadRecords ranks by route number (3, 7, 12), the order of the
  // checkpoints the merge read.
  EXPECT_EQ(read[0].index, 1);
  EXPECT_EQ(read[1].index, 0);
  EXPECT_EQ(read[2].index, 2);
}

/// A one-record merged file with `replace` substituted for `original` in its text.
fs::path BrokenFile(const fs::path& dir, const RouteRecord& record, const std::string& original,
                    const std::string& replace) {
  WriteMerged(dir / "good.json", {record}, 1);
  std::string text = ReadText(dir / "good.json");
  const std::size_t at = text.find(original);
  EXPECT_NE(at, std::string::npos) << original;
  text.replace(at, original.size(), replace);
  WriteText(dir / "bad.json", text);
  return dir / "bad.json";
}

std::string ErrorOf(const fs::path& file) {
  try {
    ReadRecords(file);
  } catch (const InputError& error) {
    return error.what();
  }
  return "no error";
}

TEST_F(ResultsIo, RefusesAMissingField) {
  const fs::path bad =
      BrokenFile(dir_, Evaluated("RouteScenario_7_rep0", 0), "\"score_penalty\": 0.6,", "");
  const std::string message = ErrorOf(bad);
  EXPECT_NE(message.find("bad.json"), std::string::npos) << message;
  EXPECT_NE(message.find("RouteScenario_7_rep0"), std::string::npos) << message;
  EXPECT_NE(message.find("scores.score_penalty"), std::string::npos) << message;
  EXPECT_NE(message.find("missing"), std::string::npos) << message;
}

TEST_F(ResultsIo, RefusesANaNScore) {
  const fs::path bad = BrokenFile(dir_, Evaluated("RouteScenario_7_rep0", 0),
                                  "\"score_composed\": 44.4", "\"score_composed\": NaN");
  const std::string message = ErrorOf(bad);
  EXPECT_NE(message.find("RouteScenario_7_rep0"), std::string::npos) << message;
  EXPECT_NE(message.find("scores.score_composed"), std::string::npos) << message;
  EXPECT_NE(message.find("NaN"), std::string::npos) << message;
}

TEST_F(ResultsIo, RefusesDuplicateRouteIds) {
  WriteCheckpoint(dir_ / "dup.json",
                  {Evaluated("RouteScenario_7_rep0", 0), Evaluated("RouteScenario_7_rep0", 1)}, 2);
  const std::string message = ErrorOf(dir_ / "dup.json");
  EXPECT_NE(message.find("record 1 (RouteScenario_7_rep0)"), std::string::npos) << message;
  EXPECT_NE(message.find("route_id"), std::string::npos) << message;
  EXPECT_NE(message.find("duplicate"), std::string::npos) << message;
}

TEST_F(ResultsIo, RefusesAWrongSchema) {
  WriteText(dir_ / "other.json", "{\"records\": []}");
  EXPECT_NE(ErrorOf(dir_ / "other.json").find("_checkpoint"), std::string::npos);
  WriteText(dir_ / "broken.json", "{\"_checkpoint\": ");
  EXPECT_NE(ErrorOf(dir_ / "broken.json").find("not valid JSON"), std::string::npos);
  EXPECT_NE(ErrorOf(dir_ / "absent.json").find("cannot open"), std::string::npos);
  const fs::path wrong_type = BrokenFile(dir_, Evaluated("RouteScenario_7_rep0", 0),
                                         "\"route_length\": 100.0", "\"route_length\": \"long\"");
  EXPECT_NE(ErrorOf(wrong_type).find("meta.route_length"), std::string::npos);
  const fs::path bad_count = BrokenFile(dir_, Evaluated("RouteScenario_7_rep0", 0),
                                        "\"num_infractions\": 13", "\"num_infractions\": 2");
  EXPECT_NE(ErrorOf(bad_count).find("num_infractions"), std::string::npos);
}

const fs::path kZoo = fs::path(LOOPBENCH_SHARED_DATA) / "bench2drivezoo";

double Round2(double value) { return std::round(value * 100.0) / 100.0; }

TEST(Bench2DriveZoo, UniADBaseGivesThePublishedScores) {
  const fs::path file = kZoo / "UniAD-Base.json";
  if (!fs::exists(file)) GTEST_SKIP() << "no Bench2DriveZoo results at " << file;
  const std::vector<RouteRecord> records = ReadRecords(file);
  ASSERT_EQ(records.size(), 218u);
  const SuiteSummary summary = Summarise(records, 220);
  EXPECT_DOUBLE_EQ(Round2(summary.driving_score), 45.81);
  EXPECT_DOUBLE_EQ(Round2(summary.success_rate * 100.0), 16.36);
  EXPECT_EQ(summary.evaluated, 218);
}

TEST(Bench2DriveZoo, EveryPublishedFileReads) {
  if (!fs::exists(kZoo)) GTEST_SKIP() << "no Bench2DriveZoo results at " << kZoo;
  for (const char* name :
       {"UniAD-Base.json", "UniAD-Tiny.json", "VAD.json", "TCP-only-traj.json"}) {
    EXPECT_NO_THROW(ReadRecords(kZoo / name)) << name;
  }
}

TEST(Bench2DriveZoo, MergedOutputMatchesBench2DrivesBytes) {
  const fs::path file = kZoo / "UniAD-Base.json";
  if (!fs::exists(file)) GTEST_SKIP() << "no Bench2DriveZoo results at " << file;
  const fs::path out = fs::temp_directory_path() / "loopbench_metrics_uniad_merged.json";
  WriteMerged(out, ReadRecords(file), 220);
  const std::string ours = ReadText(out);
  std::string theirs = ReadText(file);
  // Python writes an RC that never left its initial int 0 as "0"; loopbench keeps RC a double.
  for (std::size_t at = theirs.find("\"score_route\": 0,"); at != std::string::npos;
       at = theirs.find("\"score_route\": 0,", at)) {
    theirs.replace(at, 17, "\"score_route\": 0.0,");
  }
  // Everything up to the aggregates (whose last digit depends on Python's summation order).
  const std::size_t end = theirs.find("\"driving score\"");
  ASSERT_NE(end, std::string::npos);
  EXPECT_EQ(ours.substr(0, end), theirs.substr(0, end)) << "see " << out;
  if (ours.substr(0, end) == theirs.substr(0, end)) fs::remove(out);
  EXPECT_NE(ours.find("\"success rate\": 0.16363636363636364,\n    \"eval num\": 218\n}"),
            std::string::npos);
}

}  // namespace
}  // namespace loopbench::metrics

// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/metrics/trace_io.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "loopbench/common/error.h"

#include "trace_builders.h"

namespace loopbench::metrics {
namespace {

namespace fs = std::filesystem;

class TraceIo : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("loopbench_trace_" + std::string(info->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// A trace with something in every field: a collision, lane facts, flags, a yield check.
  static Trace Rich() {
    StopLine line{"tl1", 2, "e1_0", {30.0, -1.6}, {30.0, 1.6}, 0.0};
    Trace trace{testing::StraightHeader(100.0, {line}), {}};
    trace.header.stop_signs.push_back({"7", {60.0, 0.0}, {1.0, 2.0}});
    trace.header.route.points[40].in_junction = true;
    for (int k = 1; k <= 300; ++k) {
      TickRecord tick = testing::MakeTick(k, 0.25 * k, 0.1, 5.0, 0.01, 1, SignalState::kRed);
      tick.ego.acceleration = {0.3, -0.2};
      tick.ego.yaw_rate = 0.013 * k;
      tick.background_vehicle_count = 3;
      tick.background_mean_speed = 4.0 + 0.001 * k;
      tick.lane.known = true;
      tick.lane.driving_lane = k < 100 ? 1 : 2;
      tick.lane.driving_distance = 0.1;
      tick.lane.driving_width = 3.2;
      tick.lane.lookahead = {{0.25 * k, 0.0}, {0.25 * k + 0.5, 0.0}};
      tick.blocked_test_active = k < 50;
      tick.wrong_direction_test_active = k > 10;
      if (k == 40) testing::AddContact(tick, 12, ActorKind::kVehicle);
      if (k == 200) tick.emergency_vehicle_checks.push_back({ActorId{5}, Pose2{{1.0, 2.0}, 0.5}});
      trace.ticks.push_back(tick);
    }
    return trace;
  }

  fs::path dir_;
};

TEST_F(TraceIo, RoundTripIsExactAndRescoresToTheSameRecord) {
  const Trace trace = Rich();
  WriteTrace(dir_ / "a.trace", trace, {"RouteScenario_1_rep0", "bench2drive", "", 1234});
  TraceFileInfo info;
  const Trace read = ReadTrace(dir_ / "a.trace", &info);
  EXPECT_EQ(info.seed, 1234u);
  EXPECT_EQ(info.profile, "bench2drive");
  ASSERT_EQ(read.ticks.size(), trace.ticks.size());
  EXPECT_EQ(read.header.stop_signs[0].id, "7");
  EXPECT_EQ(read.ticks[199].emergency_vehicle_checks[0].pose, (Pose2{{1.0, 2.0}, 0.5}));
  EXPECT_EQ(read.ticks[299].ego.yaw_rate, trace.ticks[299].ego.yaw_rate);
  EXPECT_EQ(read.ticks[5].lane.parking_distance, trace.ticks[5].lane.parking_distance);  // inf
  const RouteRecord original = EvaluateTrace(trace);
  const RouteRecord rescored = RescoreTrace(read, info);
  EXPECT_EQ(rescored.status, original.status);
  EXPECT_EQ(rescored.score_composed, original.score_composed);
  EXPECT_EQ(rescored.infractions, original.infractions);
  // Writing the same trace again gives the same bytes.
  WriteTrace(dir_ / "b.trace", read, info);
  std::ifstream a(dir_ / "a.trace", std::ios::binary), b(dir_ / "b.trace", std::ios::binary);
  std::stringstream sa, sb;
  sa << a.rdbuf();
  sb << b.rdbuf();
  EXPECT_EQ(sa.str(), sb.str());
}

TEST_F(TraceIo, AHarnessStatusSurvivesTheRescore) {
  const Trace trace = Rich();
  RouteRecord record = EvaluateTrace(trace);
  record.status = "Failed - Agent crashed";
  record.route_id = "RouteScenario_1_rep3";
  WriteRouteFiles(dir_, "1_rep3", trace, record, 99);
  const auto traces = FindTraces(dir_);
  ASSERT_EQ(traces.size(), 1u);
  EXPECT_EQ(traces.begin()->first, "RouteScenario_1_rep3");
  TraceFileInfo info;
  const Trace read = ReadTrace(dir_ / "1_rep3.trace", &info);
  EXPECT_EQ(RescoreTrace(read, info).status, "Failed - Agent crashed");
  std::ifstream json(dir_ / "1_rep3.loopbench.json");
  std::stringstream text;
  text << json.rdbuf();
  EXPECT_NE(text.str().find("\"tick\": 40"), std::string::npos);  // the collision
  EXPECT_NE(text.str().find("\"seed\": 99"), std::string::npos);
  EXPECT_NE(text.str().find("\"first_junction\": 41"), std::string::npos);
  EXPECT_NE(text.str().find("\"physical\""), std::string::npos);
}

TEST_F(TraceIo, RefusesTruncatedWrongMagicAndOtherVersions) {
  WriteTrace(dir_ / "a.trace", Rich(), {});
  std::ifstream in(dir_ / "a.trace", std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string bytes = buffer.str();
  const auto write = [this](const std::string& name, const std::string& text) {
    std::ofstream out(dir_ / name, std::ios::binary);
    out << text;
    return dir_ / name;
  };
  try {
    ReadTrace(write("short.trace", bytes.substr(0, bytes.size() - 10)));
    FAIL() << "a truncated trace was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(error.place().find("tick record"), std::string::npos) << error.what();
    EXPECT_NE(error.reason().find("truncated"), std::string::npos) << error.what();
  }
  EXPECT_THROW(ReadTrace(write("half.trace", bytes.substr(0, bytes.size() / 2))), InputError);
  EXPECT_THROW(ReadTrace(write("magic.trace", "NOTATRACE" + bytes.substr(9))), InputError);
  std::string newer = bytes;
  newer[8] = 3;  // the version follows the 8-byte magic
  try {
    ReadTrace(write("v3.trace", newer));
    FAIL() << "version 3 was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(error.reason().find("version 3"), std::string::npos) << error.what();
  }
}

// Version 2 ends each tick with its running yield tests; a version-1 file (the same without
// them) is still read, with none.
TEST_F(TraceIo, RunningYieldTestsRoundTripAndVersionOneIsStillRead) {
  Trace trace{testing::StraightHeader(100.0), {testing::MakeTick(1, 10.0, 0.0, 5.0)}};
  trace.ticks[0].emergency_vehicles_active.push_back({ActorId{4}, Pose2{{2.0, 0.5}, 0.25}});
  WriteTrace(dir_ / "v2.trace", trace, {"RouteScenario_1_rep0", "bench2drive", "", 7});
  TraceFileInfo info;
  const Trace read = ReadTrace(dir_ / "v2.trace", &info);
  EXPECT_EQ(info.format_version, kTraceFormatVersion);
  ASSERT_EQ(read.ticks[0].emergency_vehicles_active.size(), 1u);
  EXPECT_EQ(read.ticks[0].emergency_vehicles_active[0].vehicle, ActorId{4});
  EXPECT_EQ(read.ticks[0].emergency_vehicles_active[0].pose, (Pose2{{2.0, 0.5}, 0.25}));

  trace.ticks[0].emergency_vehicles_active.clear();
  WriteTrace(dir_ / "none.trace", trace, {"RouteScenario_1_rep0", "bench2drive", "", 7});
  std::ifstream in(dir_ / "none.trace", std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string old_bytes = buffer.str();
  old_bytes[8] = 1;
  old_bytes.resize(old_bytes.size() - 4);  // the last tick's (empty) running-test count
  {
    std::ofstream out(dir_ / "v1.trace", std::ios::binary);
    out << old_bytes;
  }
  const Trace old_trace = ReadTrace(dir_ / "v1.trace", &info);
  EXPECT_EQ(info.format_version, 1u);
  ASSERT_EQ(old_trace.ticks.size(), 1u);
  EXPECT_TRUE(old_trace.ticks[0].emergency_vehicles_active.empty());
  EXPECT_EQ(old_trace.ticks[0].ego.pose, trace.ticks[0].ego.pose);
}

}  // namespace
}  // namespace loopbench::metrics

// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// The scenario language: parsing and its errors, validation against a town, and the engine's
// triggers and actors for Bench2Drive types, with a synthetic ego driving the route.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>

#include <gtest/gtest.h>

#include "loopbench/common/error.h"
#include "loopbench/routes/route_planner.h"
#include "loopbench/routes/towns.h"
#include "loopbench/scenarios/scenario_episode.h"
#include "loopbench/scenarios/scenario_file.h"
#include "loopbench/scenarios/suite.h"

#include "scenario_run.h"

namespace loopbench::scenarios {
namespace {

using test_support::kSuites;
using test_support::RecordingWorld;
using test_support::ScenarioRun;

class ScenarioFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("loopbench_scenario_test_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path Write(const std::string& text, const std::string& name = "s.yaml") {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  static bool Has(const std::vector<Diagnostic>& diagnostics, const std::string& place,
                  const std::string& text) {
    for (const auto& d : diagnostics) {
      if (d.ToString().find(place) != std::string::npos &&
          d.message.find(text) != std::string::npos) {
        return true;
      }
    }
    return false;
  }
  static std::string All(const std::vector<Diagnostic>& diagnostics) {
    std::string text;
    for (const auto& d : diagnostics) text += d.ToString() + "\n";
    return text;
  }
  std::filesystem::path dir_;
};

TEST_F(ScenarioFileTest, ReportsEveryParseErrorWithLineAndColumn) {
  const auto file = Write(R"(name: bad
town: town01_grid
keypoints: [[205.25, 30], [205.25, 150]]
colour: red
actors:
  - name: a
    kind: spaceship
    spawn: {from: trigger, s: 10}
  - name: b
    kind: vehicle
    spawn: {actor: nobody}
behaviour:
  sequence:
    - teleport: a
    - keep_velocity: {actor: b, speed: $fast}
)");
  const auto diagnostics = ValidateScenarioFile(file);
  const std::string all = All(diagnostics);
  EXPECT_TRUE(Has(diagnostics, "s.yaml:4:1", "unknown key 'colour'")) << all;
  EXPECT_TRUE(Has(diagnostics, "s.yaml:7:11", "unknown actor kind 'spaceship'")) << all;
  EXPECT_TRUE(Has(diagnostics, "s.yaml:11:20", "unknown actor 'nobody'")) << all;
  EXPECT_TRUE(Has(diagnostics, "s.yaml:14:7", "unknown behaviour 'teleport'")) << all;
  EXPECT_TRUE(Has(diagnostics, "s.yaml:15:", "unknown parameter '$fast'")) << all;
  EXPECT_EQ(diagnostics.size(), 5u) << all;
  EXPECT_THROW(LoadScenario(file), InputError);
}

TEST_F(ScenarioFileTest, RefusesWhatCannotHappenOnTheMap) {
  const auto file = Write(R"(name: bad_on_map
town: town01_grid
keypoints: [[205.25, 30], [205.25, 150]]
trigger: {from: route, s: 12}
actors:
  - {name: a, kind: vehicle, spawn: {from: trigger, s: 20}}
  - {name: b, kind: vehicle, spawn: {from: trigger, s: 22}}
  - {name: c, kind: vehicle, spawn: {from: trigger, s: 40, lane: parking}}
behaviour:
  sequence:
    - wait: {ego_near: {point: {at: [300, 300]}, distance: 10}}
    - wait: {ego_left_junction: 1}
)");
  const auto diagnostics = ValidateScenarioFile(file);
  const std::string all = All(diagnostics);
  EXPECT_TRUE(Has(diagnostics, "s.yaml:7:", "overlaps actor 'a'")) << all;
  EXPECT_TRUE(Has(diagnostics, "s.yaml:8:", "no parking lane")) << all;
  EXPECT_TRUE(Has(diagnostics, "s.yaml:11:", "can never fire")) << all;
  EXPECT_TRUE(Has(diagnostics, "s.yaml:12:", "no junction 1")) << all;
  const auto town = Write("name: t\ntown: atlantis\nkeypoints: [[0, 0], [10, 0]]\n", "t.yaml");
  EXPECT_TRUE(Has(ValidateScenarioFile(town), "t.yaml:2:", "unknown town 'atlantis'"));
}

TEST_F(ScenarioFileTest, RangesAreSampledFromTheSeedWithinBounds) {
  const auto file = Write(R"(name: ranges
town: town01_grid
keypoints: [[205.25, 30], [205.25, 150]]
parameters:
  speed: {from: 8, to: 12}
  double_speed: 2 * $speed
  side: left
)");
  const Scenario scenario = LoadScenario(file);
  auto shared = std::make_shared<const Scenario>(scenario);
  const auto network = routes::RoadNetwork::Load(routes::ResolveTown("town01_grid"));
  const DenseRoute route = routes::PlanRoute(network, scenario.keypoints, "test");
  std::set<double> seen;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const ScenarioEpisode episode(shared, network, route, seed);
    const double speed = episode.Parameter("speed");
    EXPECT_GE(speed, 8.0);
    EXPECT_LT(speed, 12.0);
    EXPECT_DOUBLE_EQ(episode.Parameter("double_speed"), 2.0 * speed);
    EXPECT_EQ(episode.ParameterText("side"), "left");
    seen.insert(speed);
    EXPECT_EQ(ScenarioEpisode(shared, network, route, seed).Parameter("speed"), speed);
  }
  EXPECT_GT(seen.size(), 15u);
}

TEST(ScenarioTypes, AllFortyFourTypesParse) {
  auto names = ScenarioTypeNames();
  // The DOS types (DOS_01..DOS_04) live beside Bench2Drive's; dos_test.cc covers them.
  std::erase_if(names, [](const std::string& name) { return name.starts_with("DOS_"); });
  EXPECT_EQ(names.size(), 44u);
  for (const auto& name : names) {
    std::vector<Diagnostic> diagnostics;
    const Scenario scenario = ParseScenarioFile(ScenarioTypeFile(name), &diagnostics);
    EXPECT_TRUE(diagnostics.empty()) << name << ": " << diagnostics.front().ToString();
    EXPECT_EQ(scenario.type, name);
    EXPECT_FALSE(scenario.abilities.empty()) << name;
  }
}

TEST(ScenarioTypes, EveryBench2Drive220RouteValidates) {
  ScenarioValidator validator;
  int files = 0;
  std::map<std::string, int> per_type;
  for (const auto& entry : std::filesystem::directory_iterator(kSuites / "bench2drive220")) {
    ++files;
    const auto diagnostics = validator.Validate(entry.path());
    EXPECT_TRUE(diagnostics.empty()) << diagnostics.front().ToString();
    ++per_type[LoadScenario(entry.path()).type];
  }
  EXPECT_EQ(files, 220);
  EXPECT_EQ(per_type.size(), 44u);
  for (const auto& [type, count] : per_type) EXPECT_EQ(count, 5) << type;
}

TEST(ScenarioTypes, SuitesListTheirRouteFiles) {
  const Suite dev10 = LoadSuite(ResolveSuite("dev10"));
  ASSERT_EQ(dev10.episodes.size(), 10u);
  std::set<std::string> types;
  for (const auto& episode : dev10.episodes) {
    ASSERT_TRUE(episode.scenario) << episode.route_id;
    EXPECT_TRUE(episode.refused.empty()) << episode.refused;
    EXPECT_GE(episode.weather, 0);
    types.insert(episode.scenario->type);
  }
  EXPECT_EQ(types, (std::set<std::string>{
                       "ParkingExit", "ParkingCrossingPedestrian", "StaticCutIn",
                       "HazardAtSideLane", "YieldToEmergencyVehicle", "ConstructionObstacleTwoWays",
                       "NonSignalizedJunctionLeftTurn", "BlockedIntersection",
                       "SequentialLaneChange", "SignalizedJunctionLeftTurnEnterFlow"}));
  EXPECT_EQ(LoadSuite(ResolveSuite("bench2drive220")).episodes.size(), 220u);
}

TEST(ScenarioTypes, Bench2DriveXmlChildrenMapOntoParameters) {
  std::vector<std::string> ignored;
  const auto overrides = MapBench2DriveParameters(
      "CrossingBicycleFlow",
      {{"trigger_point", {{"x", "1"}, {"y", "2"}}},
       {"start_actor_flow", {{"x", "964.2"}, {"y", "5002.3"}, {"z", "371.4"}}},
       {"end_actor_flow", {{"x", "1012.2"}, {"y", "5002.2"}}},
       {"flow_speed", {{"value", "8"}}},
       {"source_dist_interval", {{"from", "15"}, {"to", "29"}}}},
      {10.0, 20.0}, &ignored);
  EXPECT_EQ(overrides.at("flow_speed"), "8");
  EXPECT_EQ(overrides.at("source_dist_interval_min"), "15");
  EXPECT_EQ(overrides.at("source_dist_interval_max"), "29");
  EXPECT_NEAR(std::stod(overrides.at("start_actor_flow_x")), 974.2, 1e-6);
  EXPECT_NEAR(std::stod(overrides.at("start_actor_flow_y")), -4982.3, 1e-6);
  // Bench2Drive's CrossingBicycleFlow ignores end_actor_flow (catalogue 5.4).
  EXPECT_EQ(ignored, std::vector<std::string>{"end_actor_flow"});
  // Every mapped name is a parameter of the type's template.
  const Scenario type = LoadScenario(ScenarioTypeFile("CrossingBicycleFlow"));
  for (const auto& [name, text] : overrides) {
    EXPECT_TRUE(std::any_of(type.parameters.begin(), type.parameters.end(),
                            [&](const ParameterDecl& p) { return p.name == name; }))
        << name;
  }
}

TEST(ScenarioEngine, PedestrianCrossingWalkersStartAtTheDocumentedDistanceAndSpeed) {
  ScenarioRun run(kSuites / "bench2drive220/PedestrianCrossing_1.yaml");
  const Pose2 collision = *run.episode().Point("collision");
  // Before T the walkers are hidden.
  while (!run.episode().triggered()) {
    run.Drive(8.0, 0.05);
    if (!run.episode().triggered()) {
      EXPECT_FALSE(run.episode().FindActor("walker1")->visible);
    }
  }
  std::map<std::string, Vec2> start;
  for (const char* name : {"walker1", "walker2", "walker3"}) {
    const auto* walker = run.episode().FindActor(name);
    ASSERT_TRUE(walker && walker->visible) << name;
    start[name] = walker->pose.position;
  }
  // Drive until TTA < 3.5 s or within 12 m; the walkers must not have moved before.
  while (Distance(run.ego().pose.position, collision.position) / 8.0 >= 3.5) {
    run.Drive(8.0, 0.05);
    for (const auto& [name, position] : start) {
      EXPECT_EQ(run.episode().FindActor(name)->pose.position, position) << name;
    }
  }
  // Fired on this tick (time to arrival < 3.5 s); each walker idles at most 1.5 s, then walks.
  run.Drive(8.0, 0.05);
  run.Drive(1.0, 2.5);
  for (const auto& [name, position] : start) {
    const auto* walker = run.episode().FindActor(name);
    const double speed = Norm(walker->velocity);
    EXPECT_GE(speed, 1.3 - 1e-6) << name;
    EXPECT_LE(speed, 2.0 + 1e-6) << name;
    // Crossing: perpendicular to the ego's lane, right to left.
    const Vec2 across = collision.Left();
    EXPECT_GT(Dot(walker->pose.position - position, across), 0.5) << name;
  }
}

TEST(ScenarioEngine, YieldToEmergencyVehicleAppearsBehindAtEgoSpeedPlus25AndFailsWhenNotLetPass) {
  ScenarioRun run(kSuites / "bench2drive220/YieldToEmergencyVehicle_2.yaml");
  const double distance = run.episode().Parameter("distance");
  EXPECT_GE(distance, 26.0);
  EXPECT_LE(distance, 30.0);
  run.Drive(10.0, 0.05);
  while (!run.episode().triggered()) run.Drive(10.0, 0.05);
  const auto* ev = run.episode().FindActor("emergency");
  ASSERT_TRUE(ev && ev->visible);
  EXPECT_NEAR(Distance(ev->pose.position, run.episode().trigger_pose().position), distance, 1.0);
  // The ego stays in its lane: the ambulance, blocked, tailgates at the ego's speed without
  // hitting it, and the yield criterion fails.
  run.Drive(10.0, 2.0);
  const auto* blocked = run.episode().FindActor("emergency");
  EXPECT_NEAR(Norm(blocked->velocity), 10.0, 0.5);
  EXPECT_GT(Distance(blocked->pose.position, run.ego().pose.position), 5.0);
  run.Drive(10.0, 20.0);
  ASSERT_TRUE(run.episode().ended());
  ASSERT_EQ(run.events.size(), 1u);
  EXPECT_EQ(run.events[0].criterion, "yield_to_emergency_vehicle");
  EXPECT_TRUE(run.events[0].failed);
  EXPECT_DOUBLE_EQ(run.events[0].penalty, 0.7);

  // Moving one lane to the left lets it pass: no failure.
  ScenarioRun yielding(kSuites / "bench2drive220/YieldToEmergencyVehicle_2.yaml");
  while (!yielding.episode().triggered()) yielding.Drive(10.0, 0.05);
  yielding.Drive(6.0, 1.0, 4.0);
  // Unblocked it drives at the ego's speed + 25 m/s (+90 km/h).
  EXPECT_NEAR(Norm(yielding.episode().FindActor("emergency")->velocity), 6.0 + 25.0, 0.5);
  yielding.Drive(6.0, 20.0, 4.0);
  ASSERT_EQ(yielding.events.size(), 1u);
  EXPECT_FALSE(yielding.events[0].failed) << yielding.events[0].message;
}

TEST(ScenarioEngine, ParkingExitStartsTheEgoInAParkingSlotBetweenTwoParkedCars) {
  ScenarioRun run(kSuites / "bench2drive220/ParkingExit_1.yaml");
  const auto start = run.episode().ego_start();
  ASSERT_TRUE(start);
  const auto lane = run.network().NearestLane(*start, routes::LaneType::kParking);
  ASSERT_TRUE(lane);
  EXPECT_LT(lane->distance, 0.6);  // in the parking lane
  const auto* front = run.episode().FindActor("parked_front");
  const auto* behind = run.episode().FindActor("parked_behind");
  ASSERT_TRUE(front && behind);
  const Vec2 front_local = start->ToLocal(front->pose.position);
  const Vec2 behind_local = start->ToLocal(behind->pose.position);
  EXPECT_NEAR(front_local.x, 9.0, 0.1);
  EXPECT_NEAR(behind_local.x, -9.0, 0.1);
  EXPECT_NEAR(front_local.y, 0.0, 0.3);
  EXPECT_NEAR(behind_local.y, 0.0, 0.3);
  // Both are there from the start, and the ego fits between them.
  run.Drive(0.0, 0.05);
  EXPECT_TRUE(run.episode().FindActor("parked_front")->visible);
  EXPECT_GT(front_local.x - 4.5 / 2 - 4.89 / 2, 1.0);
}

/// Whether two near-parallel boxes overlap (footprints along their headings).
bool Overlap(const Pose2& a, double a_length, double a_width, const Pose2& b, double b_length,
             double b_width) {
  const Vec2 local = a.ToLocal(b.position);
  return std::fabs(local.x) < (a_length + b_length) / 2.0 &&
         std::fabs(local.y) < (a_width + b_width) / 2.0;
}

TEST(ScenarioEngine, StaticCutInCarCutsInFrontOfTheEgoAtItsTriggerAndABlindEgoHitsIt) {
  ScenarioRun run(kSuites / "bench2drive220/StaticCutIn_1.yaml");
  const double speed = 12.0;
  while (!run.episode().triggered()) run.Drive(speed, 0.05);
  const Pose2 beside = *run.episode().Point("beside_adversary");
  const auto* adversary = run.episode().FindActor("adversary");
  ASSERT_TRUE(adversary && adversary->visible);
  const Vec2 parked = adversary->pose.position;
  // It stands in the side lane (right of the ego's) until the ego is 2.7 s or 15 m away.
  EXPECT_GT(beside.ToLocal(parked).y, -4.5);
  EXPECT_LT(beside.ToLocal(parked).y, -2.5);
  bool hit = false;
  double gap_at_start = -1.0;
  for (int i = 0; i < 400 && !run.episode().ended(); ++i) {
    run.Drive(speed, 0.05);
    const auto* a = run.episode().FindActor("adversary");
    if (gap_at_start < 0.0 && a->moving) {
      gap_at_start = Distance(run.ego().pose.position, beside.position);
    }
    if (gap_at_start < 0.0) {
      EXPECT_EQ(a->pose.position, parked);
    } else if (Overlap(run.ego().pose, run.ego().length, run.ego().width, a->pose, a->length,
                       a->width)) {
      hit = true;
      // In the ego's lane when they meet: it cut in front, it did not wait beside the lane.
      EXPECT_LT(std::fabs(run.ego().pose.ToLocal(a->pose.position).y), 1.0);
      break;
    }
  }
  // Fired at time to arrival 2.7 s (or 15 m) from the point beside it ...
  ASSERT_GT(gap_at_start, 0.0);
  EXPECT_NEAR(gap_at_start, std::max(2.7 * speed, 15.0), speed * 0.05 + 0.5);
  // ... and starting from standstill it is in the way of an ego that does not brake.
  EXPECT_TRUE(hit);
}

TEST(ScenarioEngine, VanillaRedLightIsRedWhenACarFromTheRouteStartArrives) {
  for (int index = 1; index <= 5; ++index) {
    const std::string file =
        "bench2drive220/VanillaSignalizedTurnEncounterRedLight_" + std::to_string(index) + ".yaml";
    ScenarioRun run(kSuites / file);
    const auto lines = routes::StopLinesOnRoute(run.network(), run.route());
    ASSERT_FALSE(lines.empty()) << file;
    const Vec2 line = (lines.front().left + lines.front().right) * 0.5;
    // The ego as a blind planner drives it: from standstill at 1.5 m/s^2 up to 8 m/s.
    double speed = 0.0;
    double triggered_at = -1.0;
    double time = 0.0;
    size_t red_overrides = 0;
    while (Distance(run.ego().pose.position, line) > 1.0 && time < 30.0) {
      speed = std::min(8.0, speed + 1.5 * 0.05);
      run.Drive(speed, 0.05);
      time += 0.05;
      if (triggered_at < 0.0 && run.episode().triggered()) {
        triggered_at = time;
        red_overrides = run.world.overrides.size();
      }
    }
    ASSERT_GT(triggered_at, 0.0) << file;
    ASSERT_GT(red_overrides, 0u) << file;
    // At the stop line the red of T is still on: no green override has come yet.
    EXPECT_LT(time - triggered_at, 5.0) << file;
    EXPECT_EQ(run.world.overrides.size(), red_overrides) << file;
    for (const auto& [link, state] : run.world.overrides) {
      EXPECT_EQ(state, SignalState::kRed) << file << " " << link;
    }
  }
}

TEST(ScenarioEngine, ParkingExitCarBesideTheEgoStartsFromStandstill) {
  ScenarioRun run(kSuites / "bench2drive220/ParkingExit_1.yaml");
  const Pose2 start = *run.episode().ego_start();
  run.Drive(0.0, 0.05);
  const auto* passing = run.episode().FindActor("passing");
  ASSERT_TRUE(passing && passing->visible);
  // Beside the ego in the driving lane, on its left.
  const Vec2 local = start.ToLocal(passing->pose.position);
  EXPECT_LT(std::fabs(local.x), 1.0);
  EXPECT_GT(local.y, 2.0);
  EXPECT_LT(local.y, 4.0);
  // Gathering speed: still beside the ego after a second, so pulling straight out hits it.
  run.Drive(0.0, 1.0);
  const auto* later = run.episode().FindActor("passing");
  EXPECT_LT(Norm(later->velocity), 4.0);
  EXPECT_LT(start.ToLocal(later->pose.position).x, (4.89 + later->length) / 2.0);
}

TEST(ScenarioEngine, CrossingBicycleFlowRidesTheBikeLaneAcrossTheEgosTurn) {
  // The cyclists rode the ego's exit car lane (the flow was planned on driving lanes): they must
  // stay on bike lanes, from the far side of the junction through it, across the ego's route.
  ScenarioRun run(kSuites / "bench2drive220/CrossingBicycleFlow_1.yaml");
  const Vec2 source{run.episode().Parameter("start_actor_flow_x"),
                    run.episode().Parameter("start_actor_flow_y")};
  bool before_junction = false;
  bool past_junction = false;
  for (int i = 0; i < 20 * 20 && !run.episode().ended(); ++i) {
    run.Drive(i < 20 ? 8.0 : 0.0, 0.05);  // past the trigger, then wait before the junction
    for (const auto& actor : run.episode().actors()) {
      if (!actor.visible || !actor.name.starts_with("flow")) continue;
      const auto bike = run.network().NearestLane(actor.pose, routes::LaneType::kBike);
      ASSERT_TRUE(bike.has_value());
      EXPECT_LT(bike->distance, 0.5) << actor.name << " at (" << actor.pose.position.x << ", "
                                     << actor.pose.position.y << ") is off the bike lanes";
      before_junction = before_junction || actor.pose.position.x > 215.0;
      past_junction = past_junction || actor.pose.position.x < 185.0;
    }
  }
  EXPECT_TRUE(before_junction);
  EXPECT_TRUE(past_junction);
  // The ego's route crosses the cyclists' lane (the source's y) inside the junction.
  bool crosses = false;
  for (const auto& point : run.route().points) {
    crosses = crosses || (std::fabs(point.pose.position.y - source.y) < 0.5 &&
                          std::fabs(point.pose.position.x - 200.0) < 12.0);
  }
  EXPECT_TRUE(crosses);
}

TEST(ScenarioEngine, FlowCarsSpawnAtLeastTheMinimumGapFromEachOther) {
  // Prefilled flows (MergerIntoSlowTraffic_2 was refused mid-run: its source measured the gap from
  // the car nearest the sink and spawned onto the one nearest the source) and an ego that stops
  // on a flow's path: every new car keeps source_dist_interval_min from the others.
  for (const char* file : {"bench2drive220/MergerIntoSlowTraffic_2.yaml",
                           "bench2drive220/SignalizedJunctionRightTurn_3.yaml",
                           "bench2drive220/CrossingBicycleFlow_3.yaml"}) {
    ScenarioRun run(kSuites / file);
    const double gap_min = run.episode().Parameter("source_dist_interval_min");
    ASSERT_GT(gap_min, 4.0) << file;
    std::set<std::string> seen;
    int spawned = 0;
    for (int i = 0; i < 60 * 20 && !run.episode().ended(); ++i) {
      run.Drive(i < 40 ? 8.0 : 0.0, 0.05);
      const auto& actors = run.episode().actors();
      for (const auto& actor : actors) {
        if (!actor.visible || !actor.name.starts_with("flow") || seen.contains(actor.name))
          continue;
        seen.insert(actor.name);
        ++spawned;
        for (const auto& other : actors) {
          if (&other == &actor || !other.visible || !other.name.starts_with("flow")) continue;
          EXPECT_GT(Distance(actor.pose.position, other.pose.position), gap_min - 1.0)
              << file << ": " << actor.name << " appeared next to " << other.name << " at tick "
              << i;
        }
      }
    }
    EXPECT_GT(spawned, 3) << file;
  }
}

TEST(ScenarioEngine, SignalisedLeftTurnFreezesLightsAndRunsAFlowThatNeverYields) {
  ScenarioRun run(kSuites / "bench2drive220/SignalizedJunctionLeftTurnEnterFlow_1.yaml");
  run.Drive(0.0, 0.05);
  run.Drive(8.0, 1.0);
  ASSERT_TRUE(run.episode().triggered());
  ASSERT_FALSE(run.world.overrides.empty());
  bool ego_red = false;
  for (const auto& [link, state] : run.world.overrides)
    ego_red = ego_red || state == SignalState::kRed;
  EXPECT_TRUE(ego_red);
  const size_t before = run.world.spawns.size();
  run.Drive(0.0, 30.0);  // the ego waits; the flow keeps coming
  EXPECT_GT(run.world.spawns.size(), before + 3);
  // The flow cars ride at flow_speed.
  const double flow_speed = run.episode().Parameter("flow_speed");
  bool checked = false;
  for (const auto& actor : run.episode().actors()) {
    if (actor.name.starts_with("flow1#") && actor.moving) {
      EXPECT_NEAR(Norm(actor.velocity), flow_speed, 0.2) << actor.name;
      checked = true;
    }
  }
  EXPECT_TRUE(checked);
}

// Bench2Drive draws the left turn's oncoming flow among the opposite entry lanes (catalogue
// E1): over seeds the flow comes down each of town08_dos_wide's three northbound lanes, and
// each car keeps its lane straight through the junction (source and sink name the same lane).
TEST(ScenarioEngine, LeftTurnFlowDrawsItsLaneAmongTheOppositeLanesAndGoesStraight) {
  std::set<int> lanes_drawn;  // x (m) of the northbound lane, rounded
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    ScenarioRun run(kSuites / "bench2drive220/SignalizedJunctionLeftTurn_2.yaml", seed);
    run.Drive(0.0, 0.05);
    run.Drive(8.0, 1.0);
    ASSERT_TRUE(run.episode().triggered()) << "seed " << seed;
    run.Drive(0.0, 10.0);  // the first car is through the junction (0, 0)
    const ScenarioActorState* first = nullptr;
    for (const auto& actor : run.episode().actors()) {
      if (actor.name.starts_with("flow") && actor.visible &&
          (first == nullptr || actor.pose.position.y > first->pose.position.y)) {
        first = &actor;
      }
    }
    ASSERT_NE(first, nullptr) << "seed " << seed;
    ASSERT_GT(first->pose.position.y, 5.0) << "seed " << seed << ": not yet across";
    const auto spawn =
        std::find_if(run.world.spawns.begin(), run.world.spawns.end(),
                     [](const ActorSpawn& s) { return s.name.find("flow") != std::string::npos; });
    ASSERT_NE(spawn, run.world.spawns.end());
    EXPECT_LT(spawn->pose.position.y, -20.0) << "seed " << seed << ": source south of the junction";
    EXPECT_NEAR(first->pose.position.x, spawn->pose.position.x, 0.3) << "seed " << seed;
    EXPECT_GT(spawn->pose.position.x, 0.0) << "seed " << seed << ": an opposite (northbound) lane";
    lanes_drawn.insert(static_cast<int>(std::lround(spawn->pose.position.x)));
  }
  EXPECT_EQ(lanes_drawn.size(), 3u);
}

TEST(ScenarioEngine, ConstructionObstacleTwoWaysDisablesTheWrongLaneTestAndTimesOut) {
  ScenarioRun run(kSuites / "bench2drive220/ConstructionObstacleTwoWays_2.yaml");
  // Hidden cones appear at T; the ego stops short of the site and waits out the 240 s.
  run.Drive(5.0, 3.0);
  ASSERT_TRUE(run.episode().triggered());
  EXPECT_TRUE(run.episode().FindActor("cone1")->visible);
  run.Drive(0.0, 245.0);
  ASSERT_TRUE(run.episode().ended());
  ASSERT_EQ(run.events.size(), 1u);
  EXPECT_EQ(run.events[0].criterion, "scenario_timeout");
  EXPECT_TRUE(run.events[0].failed);
}

/// A recording world that reports the ego's contacts the test tells it about.
class ContactWorld : public RecordingWorld {
 public:
  const std::vector<ContactEvent>& NewContacts() const override { return contacts; }
  std::vector<ContactEvent> contacts;
};

/// An ActorFlow from the route start through an ego standing 40 m along it; the flow cars' speeds
/// and poses over `seconds`. With `report_contacts`, the first overlap of a flow car with the ego
/// is reported as a contact, as sim::World does.
struct FlowRun {
  std::vector<ScenarioActorState> cars;  ///< At the end.
  std::vector<std::string> slowed;       ///< Cars that ever went below the flow speed.
  EgoState ego;
  bool contact{false};
};

FlowRun RunFlowThroughStandingEgo(const std::filesystem::path& file, bool report_contacts,
                                  double seconds) {
  auto scenario = std::make_shared<const Scenario>(LoadScenario(file));
  const routes::RoadNetwork network =
      routes::RoadNetwork::Load(routes::ResolveTown(scenario->town));
  const DenseRoute route = routes::PlanRoute(network, scenario->keypoints, file.string());
  ScenarioEpisode episode(scenario, network, route, 3);
  ContactWorld world;
  episode.Start(world);
  FlowRun run;
  run.ego.pose = route.points.front().pose;
  run.ego.pose.position = run.ego.pose.ToWorld({40.0, 0.0});
  std::set<std::string> slowed;
  for (Tick tick = 0; tick < static_cast<Tick>(std::lround(seconds / kTickSeconds)); ++tick) {
    world.contacts.clear();
    for (const auto& actor : episode.actors()) {
      if (!report_contacts || run.contact || !actor.visible) continue;
      if (Overlap(run.ego.pose, run.ego.length, run.ego.width, actor.pose, actor.length,
                  actor.width)) {
        world.contacts.push_back({tick, actor.id, ActorKind::kVehicle, run.ego.pose.position});
        run.contact = true;
      }
    }
    episode.Tick(tick, run.ego, {});
    for (const auto& actor : episode.actors()) {
      if (actor.visible && Norm(actor.velocity) < 8.0 - 1e-6) slowed.insert(actor.name);
    }
  }
  for (const auto& actor : episode.actors()) {
    if (actor.visible) run.cars.push_back(actor);
  }
  run.slowed.assign(slowed.begin(), slowed.end());
  return run;
}

TEST_F(ScenarioFileTest, ActorFlowRespectsVehiclesOnceOneOfItsCarsCollided) {
  // Catalogue 1.3: constant velocity through everything until any flow car's collision sensor
  // fires, then all flow cars respect vehicles (sim's ActorFlow controller).
  const auto file = Write(R"(name: flow_collision
town: town01_grid
keypoints: [[20, 194.75], [170, 194.75]]
trigger: {from: route, s: 5}
behaviour:
  actor_flow: {source: {from: route, s: 0}, sink: {from: route, s: 145}, speed: 8, gap: [15, 15]}
)");
  // Without a contact every car keeps 8 m/s, through the ego.
  const FlowRun blind = RunFlowThroughStandingEgo(file, false, 12.0);
  EXPECT_TRUE(blind.slowed.empty()) << blind.slowed.front();
  ASSERT_GE(blind.cars.size(), 4u);
  EXPECT_GT(blind.ego.pose.ToLocal(blind.cars.front().pose.position).x, 5.0);  // went through

  // After the first car hits the ego, the cars behind it brake and stop short of the ego.
  const FlowRun hit = RunFlowThroughStandingEgo(file, true, 15.0);
  ASSERT_TRUE(hit.contact);
  ASSERT_GE(hit.cars.size(), 3u);
  for (size_t i = 1; i < hit.cars.size(); ++i) {
    const ScenarioActorState& car = hit.cars[i];
    EXPECT_LT(Norm(car.velocity), 0.1) << car.name;
    EXPECT_FALSE(
        Overlap(hit.ego.pose, hit.ego.length, hit.ego.width, car.pose, car.length, car.width))
        << car.name;
    EXPECT_LT(hit.ego.pose.ToLocal(car.pose.position).x, 0.0) << car.name;  // still behind it
  }
}

/// m from `p` to the route polyline.
double DistanceToRoute(const DenseRoute& route, Vec2 p) {
  double best = 1e300;
  for (size_t i = 1; i < route.points.size(); ++i) {
    const Vec2 a = route.points[i - 1].pose.position;
    const Vec2 b = route.points[i].pose.position;
    const Vec2 d = b - a;
    const double t = std::clamp(Dot(p - a, d) / std::max(1e-12, Dot(d, d)), 0.0, 1.0);
    best = std::min(best, Distance(p, a + d * t));
  }
  return best;
}

TEST(ScenarioEngine, HighwayCutInChangesLaneOverTheCatalogueTwoSeconds) {
  // Catalogue B3 / 1.3: CutIn's 2 s lane change is 2 s x the car's own speed long (it comes off
  // its synchronised approach at that speed) and is driven at 80 % of the ego's speed.
  constexpr double kEgoSpeed = 15.0;
  for (const char* file :
       {"bench2drive220/HighwayCutIn_1.yaml", "bench2drive220/HighwayCutIn_3.yaml"}) {
    ScenarioRun run(kSuites / file);
    std::vector<double> times, distances, speeds;
    for (int i = 0; i < 40 * 20 && !run.episode().ended(); ++i) {
      run.Drive(kEgoSpeed, kTickSeconds);
      const auto* merger = run.episode().FindActor("merger");
      if (!merger || !merger->visible) continue;
      times.push_back(static_cast<double>(i + 1) * kTickSeconds);
      distances.push_back(DistanceToRoute(run.route(), merger->pose.position));
      speeds.push_back(Norm(merger->velocity));
    }
    // The lane change starts from the same-lane leg: the last tick its distance from the ego's
    // lane held still before it fell to zero.
    size_t plateau = 0;
    for (size_t k = 1; k < distances.size() && distances[k] > 0.05; ++k) {
      if (std::fabs(distances[k] - distances[k - 1]) < 1e-3 && distances[k] > 1.0) plateau = k;
    }
    ASSERT_GT(plateau, 1u) << file;
    const double d0 = distances[plateau];
    size_t start = plateau;  // its first tick: the approach's last, at the synchronised speed
    while (start > 0 && std::fabs(distances[start] - distances[start - 1]) < 1e-3) --start;
    const double own_speed = speeds[start];
    double t10 = -1.0, t90 = -1.0;  // 10 % and 90 % of the way across
    for (size_t k = plateau; k < distances.size(); ++k) {
      if (t10 < 0.0 && distances[k] <= 0.9 * d0) t10 = times[k];
      if (t90 < 0.0 && distances[k] <= 0.1 * d0) t90 = times[k];
    }
    ASSERT_GT(t90, t10) << file;
    // A smooth step spends 61 % of its time between 10 % and 90 %.
    const double change = (t90 - t10) / 0.608;
    const double expected = 2.0 * own_speed / (0.8 * kEgoSpeed);
    EXPECT_NEAR(change, expected, 0.15 * expected)
        << file << ": own speed " << own_speed << " m/s, across " << d0 << " m";
    EXPECT_GT(change, 1.2) << file;  // not the sub-second swerve of the old engine
  }
}

}  // namespace
}  // namespace loopbench::scenarios

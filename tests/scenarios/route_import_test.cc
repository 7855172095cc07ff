// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// The real third-party route files as suites on the imported CARLA towns (docs/real_data.md):
// Bench2Drive-220 (route XML with <scenario> parameters) and DOS's 100 Town05 cases (route
// XML + event JSON). Loads, maps and prepares every route; starts a few with the expert. The
// whole sets are started by route_import_long_test (label long).
#include "loopbench/scenarios/route_import.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <set>

#include <gtest/gtest.h>

#include "loopbench/routes/route_file.h"
#include "loopbench/scenarios/scenario_episode.h"

#include "route_import_fixture.h"

namespace loopbench::scenarios {
namespace {

using testing::Bench2DriveSuite;
using testing::CarlaTownsDir;
using testing::DosSuite;
using testing::SharedData;
using testing::StartEpisode;

// ../shared/data/README.md: the 220 routes per town; Town11/12/13/15 have no map there.
const std::map<std::string, int> kRoutesPerTown = {
    {"Town01", 4}, {"Town02", 4},   {"Town03", 11}, {"Town04", 12},  {"Town05", 9},  {"Town06", 6},
    {"Town07", 5}, {"Town10HD", 4}, {"Town11", 7},  {"Town12", 104}, {"Town13", 47}, {"Town15", 7}};
const std::set<std::string> kTownsWithoutMap = {"Town11", "Town12", "Town13", "Town15"};

const runner::PreparedEpisode* FindPrepared(const std::vector<runner::PreparedEpisode>& all,
                                            const std::string& id) {
  for (const auto& episode : all) {
    if (episode.spec.route_id == id) return &episode;
  }
  return nullptr;
}

TEST(Bench2DriveRoutes, EveryRouteLoadsAndOnlyTownsWithoutAMapAreRefused) {
  LOOPBENCH_REQUIRE_SHARED(SharedData("bench2drive/bench2drive220.xml"));
  LOOPBENCH_REQUIRE_SHARED(SharedData("xodr/Town01.xodr"));
  const Suite suite = LoadSuite(Bench2DriveSuite());
  ASSERT_EQ(suite.episodes.size(), 220u);
  std::map<std::string, int> per_town, per_type;
  int without_map = 0;
  for (const EpisodeSpec& episode : suite.episodes) {
    ++per_town[episode.town_name];
    ASSERT_TRUE(episode.scenario) << episode.route_id;
    ++per_type[episode.scenario->type];
    if (kTownsWithoutMap.contains(episode.town_name)) {
      ++without_map;
      EXPECT_TRUE(episode.town.empty()) << episode.route_id;
      EXPECT_NE(episode.refused.find("is not available"), std::string::npos) << episode.refused;
    } else {
      // Every route of a town with a map gets its type with its parameters, nothing refused.
      EXPECT_TRUE(episode.refused.empty()) << episode.route_id << ": " << episode.refused;
      EXPECT_EQ(episode.town, CarlaTownsDir() / (episode.town_name + ".net.xml"));
      EXPECT_GE(episode.weather, 0) << episode.route_id;
    }
  }
  EXPECT_EQ(per_town, kRoutesPerTown);
  EXPECT_EQ(without_map, 7 + 104 + 47 + 7);
  EXPECT_EQ(per_type.size(), 44u);
  for (const auto& [type, count] : per_type) EXPECT_EQ(count, 5) << type;
}

TEST(Bench2DriveRoutes, ScenarioParametersAndTriggerPointReachTheEpisode) {
  LOOPBENCH_REQUIRE_SHARED(SharedData("bench2drive/bench2drive220.xml"));
  LOOPBENCH_REQUIRE_SHARED(SharedData("xodr/Town10HD.xodr"));
  const Suite suite = LoadSuite(Bench2DriveSuite());
  const auto prepared = runner::PrepareSuite(suite);
  // Route 24240 (Town10HD): <scenario name="Accident_1" type="Accident"> with distance 42,
  // direction right, speed 53 and trigger_point x=-45.7 y=...; values read from the file.
  const auto check = [&](const std::string& id, const std::map<std::string, double>& numbers,
                         const std::map<std::string, std::string>& words) {
    const runner::PreparedEpisode* episode = FindPrepared(prepared, id);
    ASSERT_TRUE(episode) << id;
    ASSERT_TRUE(episode->spec.refused.empty()) << id << ": " << episode->spec.refused;
    const ScenarioEpisode scenario(episode->spec.scenario, *episode->network, episode->header.route,
                                   episode->spec.seed);
    for (const auto& [name, value] : numbers) {
      EXPECT_NEAR(scenario.Parameter(name), value, 1e-6) << id << " " << name;
    }
    for (const auto& [name, value] : words) {
      EXPECT_EQ(scenario.ParameterText(name), value) << id << " " << name;
    }
    // T lies on the route (within the 2 m the trigger fires at).
    EXPECT_GT(scenario.trigger_s(), -1e-9) << id;
  };
  check("24240", {{"distance", 42}, {"speed", 53}}, {{"direction", "right"}});
  check("25955", {{"distance", 44}, {"frequency", 82}, {"bicycle_speed", 11}}, {});
  check("26956",
        {{"flow_speed", 12}, {"source_dist_interval_min", 22}, {"source_dist_interval_max", 38}},
        {});
  // A location child is converted to the net frame with the town's transform.
  const runner::PreparedEpisode* enter = FindPrepared(prepared, "27506");
  ASSERT_TRUE(enter);
  const ScenarioEpisode flow(enter->spec.scenario, *enter->network, enter->header.route,
                             enter->spec.seed);
  const Vec2 start = routes::CarlaToNet({-76.8, -84.5}, enter->network->net_offset());
  EXPECT_NEAR(flow.Parameter("start_actor_flow_x"), start.x, 1e-3);
  EXPECT_NEAR(flow.Parameter("start_actor_flow_y"), start.y, 1e-3);
}

TEST(Bench2DriveRoutes, PlacementsFitTheCarlaHighwaysBendsAndAngledCrossings) {
  LOOPBENCH_REQUIRE_SHARED(SharedData("bench2drive/bench2drive220.xml"));
  LOOPBENCH_REQUIRE_SHARED(SharedData("xodr/Town04.xodr"));
  const auto prepared = runner::PrepareSuite(LoadSuite(Bench2DriveSuite()));
  const auto episode_of = [&](const std::string& id) -> std::unique_ptr<ScenarioEpisode> {
    const runner::PreparedEpisode* episode = FindPrepared(prepared, id);
    if (!episode) return nullptr;
    EXPECT_TRUE(episode->spec.refused.empty()) << id << ": " << episode->spec.refused;
    if (!episode->spec.refused.empty()) return nullptr;
    return std::make_unique<ScenarioEpisode>(episode->spec.scenario, *episode->network,
                                             episode->header.route, episode->spec.seed);
  };
  const auto network_of = [&](const std::string& id) -> const routes::RoadNetwork& {
    return *FindPrepared(prepared, id)->network;
  };
  // Town04/06 highways have shoulders, no sidewalk: the side prop stands right of the road's
  // driving lanes, beside T, off every driving lane but on the map (the world's 5 m).
  for (const char* id : {"24367", "24785", "24795", "24757"}) {
    const auto scenario = episode_of(id);
    ASSERT_TRUE(scenario) << id;
    const ScenarioActorState* prop = scenario->FindActor("side_prop");
    ASSERT_TRUE(prop) << id;
    const auto& net = network_of(id);
    const auto driving = net.NearestLane(prop->pose, routes::LaneType::kDriving);
    ASSERT_TRUE(driving) << id;
    EXPECT_GE(driving->distance,
              net.lanes()[static_cast<std::size_t>(driving->lane)].width / 2.0 - 0.01)
        << id << ": on a driving lane";
    EXPECT_LT(driving->distance, 8.0) << id;
    EXPECT_LT(scenario->trigger_pose().ToLocal(prop->pose.position).y, -1.0) << id << ": not right";
    EXPECT_LT(std::fabs(scenario->trigger_pose().ToLocal(prop->pose.position).x), 2.0) << id;
  }
  // 26944 (Town04): the crossing road meets the junction at about 45 degrees, so square to the
  // route 41 m out is off the map; the police car starts on that road's approach lane instead,
  // heading for the conflict point it crosses.
  const auto runner = episode_of("26944");
  ASSERT_TRUE(runner);
  const ScenarioActorState* adversary = runner->FindActor("adversary");
  ASSERT_TRUE(adversary);
  const auto& net = network_of("26944");
  const auto lane = net.NearestLane(adversary->pose, routes::LaneType::kDriving);
  ASSERT_TRUE(lane);
  EXPECT_LT(lane->distance, net.lanes()[static_cast<std::size_t>(lane->lane)].width / 2.0);
  const auto conflict = runner->Point("conflict");
  ASSERT_TRUE(conflict);
  const Vec2 local = adversary->pose.ToLocal(conflict->position);
  EXPECT_GT(local.x, 20.0);
  EXPECT_LT(std::fabs(local.y), 0.5);
}

TEST(Bench2DriveRoutes, OneRoutePerSomeTypesStartsWithTheExpert) {
  LOOPBENCH_REQUIRE_SHARED(SharedData("bench2drive/bench2drive220.xml"));
  LOOPBENCH_REQUIRE_SHARED(SharedData("xodr/Town05.xodr"));
  const auto prepared = runner::PrepareSuite(LoadSuite(Bench2DriveSuite()));
  // An obstacle, a cut-in, a pedestrian, a junction flow and a parking type, on four towns.
  // And the two TwoWays routes whose oncoming flow starts beyond a bend.
  for (const char* id : {"25318", "24759", "24211", "26956", "26393", "25857", "25896"}) {
    const runner::PreparedEpisode* episode = FindPrepared(prepared, id);
    ASSERT_TRUE(episode) << id;
    EXPECT_EQ(StartEpisode(*episode), "") << id << " (" << episode->spec.scenario->type << ")";
  }
  // A route whose town has no map is recorded as not run, with the reason.
  const runner::PreparedEpisode* missing = FindPrepared(prepared, "1711");
  ASSERT_TRUE(missing);
  const runner::EpisodeOutcome outcome =
      runner::UnrunOutcome(*missing, runner::kScenarioRefusedStatus, missing->spec.refused);
  EXPECT_EQ(outcome.record.status, runner::kScenarioRefusedStatus);
  EXPECT_NE(outcome.failure_reason.find("Town12 is not available"), std::string::npos);
}

// ../reference/scenario-catalogue.md 3.7, "event used" per route of DOS_01..04.
const std::map<std::string, std::vector<int>> kCatalogueEvents = {
    {"DOS_01",
     {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24}},
    {"DOS_02",
     {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 0, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24}},
    {"DOS_03",
     {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 3, 10, 15, 16, 17, 18, 0, 1, 10, 9, 2, 24}},
    {"DOS_04",
     {0, 1, 2, 3, 4, 0, 15, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 12}},
};

int EventOf(const Scenario& scenario) {
  const std::size_t at = scenario.description.find(", event ");
  return at == std::string::npos ? -1 : std::stoi(scenario.description.substr(at + 8));
}

TEST(DosRoutes, TheHundredCasesLoadOnTown05WithTheCataloguesEvents) {
  LOOPBENCH_REQUIRE_SHARED(SharedData("dos/DOS_01_town05.xml"));
  LOOPBENCH_REQUIRE_SHARED(SharedData("xodr/Town05.xodr"));
  const Suite suite = LoadSuite(DosSuite());
  ASSERT_EQ(suite.episodes.size(), 100u);
  std::map<std::string, int> per_type;
  int matching_catalogue = 0;
  std::set<std::string> refused;
  for (const EpisodeSpec& episode : suite.episodes) {
    EXPECT_EQ(episode.criteria_profile, "dos");
    if (!episode.refused.empty()) refused.insert(episode.route_id);
    ASSERT_TRUE(episode.scenario) << episode.route_id << ": " << episode.refused;
    const std::string& type = episode.scenario->type;
    ++per_type[type];
    EXPECT_EQ(episode.route_id.rfind(type + "_", 0), 0u) << episode.route_id;
    const int route = std::stoi(episode.route_id.substr(type.size() + 1));
    const int expected = kCatalogueEvents.at(type).at(static_cast<std::size_t>(route));
    if (EventOf(*episode.scenario) == expected) ++matching_catalogue;
  }
  EXPECT_EQ(per_type, (std::map<std::string, int>{
                          {"DOS_01", 25}, {"DOS_02", 25}, {"DOS_03", 25}, {"DOS_04", 25}}));
  // The catalogue's matching is approximate (without the CARLA map); ours is DOS's rule on
  // the imported map and agrees on every case.
  EXPECT_EQ(matching_catalogue, 100);
  // Every case gets its parameters, also DOS_04 3 and 13, whose runner's line is only 38 and
  // 41 m after T (catalogue 3.7: T at s 0, runner lon +38 and +41): as DOS, their truck column
  // is shorter (fewer than the type's four trucks), so that its front truck still brakes 7 m
  // before that line.
  EXPECT_TRUE(refused.empty()) << *refused.begin();
  std::map<std::string, int> short_columns;
  for (const EpisodeSpec& episode : suite.episodes) {
    if (episode.scenario->type != "DOS_04") continue;
    int trucks = 0;
    for (const ActorDecl& actor : episode.scenario->actors) {
      if (actor.name.rfind("truck", 0) == 0) ++trucks;
    }
    EXPECT_GE(trucks, 1) << episode.route_id;
    EXPECT_TRUE(episode.scenario->FindActor("runner")) << episode.route_id;
    if (trucks < 4) short_columns[episode.route_id] = trucks;
  }
  for (const auto& [id, trucks] : short_columns) std::printf("%s: %d trucks\n", id.c_str(), trucks);
  EXPECT_TRUE(short_columns.contains("DOS_04_3"));
  EXPECT_TRUE(short_columns.contains("DOS_04_13"));
}

TEST(RouteFileSuites, ARouteFileRunsAsItIsWithTheTownsFromTheEnvironment) {
  LOOPBENCH_REQUIRE_SHARED(SharedData("dos/DOS_01_town05.xml"));
  LOOPBENCH_REQUIRE_SHARED(SharedData("xodr/Town05.xodr"));
  const std::filesystem::path xml = SharedData("dos/DOS_01_town05.xml");
  // What `run --routes FILE` does without --carla-towns: a clear refusal, nothing run.
  unsetenv("LOOPBENCH_CARLA_TOWNS");
  try {
    LoadSuite(xml);
    FAIL() << "a route file without towns loaded";
  } catch (const InputError& error) {
    EXPECT_NE(error.reason().find("--carla-towns"), std::string::npos) << error.reason();
  }
  // `run --routes DOS_01_town05.xml --carla-towns DIR`: the .json beside it gives the events.
  LoadSuite(DosSuite());  // imports Town05 into the shared folder if needed
  setenv("LOOPBENCH_CARLA_TOWNS", CarlaTownsDir().c_str(), 1);
  const Suite suite = LoadSuite(xml);
  unsetenv("LOOPBENCH_CARLA_TOWNS");
  ASSERT_EQ(suite.episodes.size(), 25u);
  EXPECT_EQ(suite.name, "DOS_01_town05");
  for (const EpisodeSpec& episode : suite.episodes) {
    EXPECT_EQ(episode.route_id.rfind("DOS_01_", 0), 0u);
    EXPECT_EQ(episode.criteria_profile, "dos");
    EXPECT_TRUE(episode.refused.empty()) << episode.route_id << ": " << episode.refused;
  }
}

TEST(RouteFileSuites, UnknownKeysAndMissingTownsFolderAreErrorsWithTheirLine) {
  const auto expect_error = [](const std::string& body, const std::string& part) {
    const std::filesystem::path file =
        std::filesystem::temp_directory_path() / "loopbench_route_import_bad.yaml";
    std::ofstream(file) << body;
    try {
      LoadSuite(file);
      ADD_FAILURE() << "loaded: " << body;
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find(part), std::string::npos) << error.what();
    }
  };
  expect_error("name: x\nbench2drive_routes: a.xml\ncarla_townz: t\n",
               "line 3:1: unknown key 'carla_townz'");
  expect_error("name: x\nbench2drive_routes: a.xml\n", "needs 'carla_towns'");
  expect_error("name: x\ncarla_towns: t\ndos_routes: [{routes: a.xml}]\n",
               "needs routes: and events:");
}

}  // namespace
}  // namespace loopbench::scenarios

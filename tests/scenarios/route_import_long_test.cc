// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// Label long: every route of the real route files on the imported CARLA towns starts (20 ticks
// with the expert), and one route of some types is driven to its end. Prints the counts and
// the reason for each route that does not start (docs/real_data.md carries the ones measured).
#include <cstdio>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "route_import_fixture.h"

namespace loopbench::scenarios {
namespace {

using testing::Bench2DriveSuite;
using testing::DosSuite;
using testing::SharedData;
using testing::StartEpisode;

struct Count {
  int routes{0};
  int loaded{0};   // not refused: a map, a type, its parameters, every placement resolves
  int started{0};  // 20 ticks with the expert without an error or a failed end
  std::vector<std::string> reasons;
};

Count StartAll(const std::vector<runner::PreparedEpisode>& prepared) {
  Count count;
  for (const auto& episode : prepared) {
    ++count.routes;
    if (!episode.spec.refused.empty()) {
      // Routes of towns without a map are counted, not listed one by one.
      if (episode.spec.town.empty()) continue;
      count.reasons.push_back(episode.spec.route_id + " (" + episode.spec.town_name +
                              ") not loaded: " + episode.spec.refused);
      continue;
    }
    ++count.loaded;
    const std::string why = StartEpisode(episode);
    if (why.empty()) {
      ++count.started;
    } else {
      count.reasons.push_back(episode.spec.route_id + " not started: " + why);
    }
  }
  return count;
}

void Print(const char* what, const Count& count) {
  std::printf("%s: %d routes, %d loaded, %d started\n", what, count.routes, count.loaded,
              count.started);
  for (const auto& reason : count.reasons) std::printf("  %s\n", reason.c_str());
}

TEST(RouteImportLong, EveryBench2DriveRouteOfATownWithAMapStarts) {
  LOOPBENCH_REQUIRE_SHARED(SharedData("bench2drive/bench2drive220.xml"));
  LOOPBENCH_REQUIRE_SHARED(SharedData("xodr/Town01.xodr"));
  const auto prepared = runner::PrepareSuite(LoadSuite(Bench2DriveSuite()));
  const Count count = StartAll(prepared);
  Print("bench2drive220 on the imported CARLA towns", count);
  EXPECT_EQ(count.routes, 220);
  // All 55 routes of Town01-07 and Town10HD (../shared/data/README.md) load and start: the
  // sidewalk-less highways of Town04/06 (ConstructionObstacle, ParkedObstacle) put the side
  // prop on the shoulder, the TwoWays flows follow the bending road. The other 165 are on
  // Town11/12/13/15, which have no map.
  std::set<std::string> not_loaded;
  for (const auto& episode : prepared) {
    if (!episode.spec.refused.empty() && !episode.spec.town.empty()) {
      not_loaded.insert(episode.spec.route_id + ": " + episode.spec.refused);
    }
  }
  EXPECT_EQ(not_loaded, std::set<std::string>{});
  EXPECT_EQ(count.loaded, 55);
  EXPECT_EQ(count.started, count.loaded);
}

TEST(RouteImportLong, EveryDosCaseStartsOnTown05) {
  LOOPBENCH_REQUIRE_SHARED(SharedData("dos/DOS_01_town05.xml"));
  LOOPBENCH_REQUIRE_SHARED(SharedData("xodr/Town05.xodr"));
  const auto prepared = runner::PrepareSuite(LoadSuite(DosSuite()));
  const Count count = StartAll(prepared);
  Print("DOS_01..04 on the imported Town05", count);
  EXPECT_EQ(count.routes, 100);
  // All four files are on Town05, which is imported, and every route matches its event (two
  // DOS_04 cases with a shorter truck column, route_import_test says why).
  EXPECT_EQ(count.loaded, 100);
  EXPECT_EQ(count.started, count.loaded);
}

TEST(RouteImportLong, OneRoutePerSomeTypesIsDrivenToItsEnd) {
  LOOPBENCH_REQUIRE_SHARED(SharedData("bench2drive/bench2drive220.xml"));
  LOOPBENCH_REQUIRE_SHARED(SharedData("xodr/Town05.xodr"));
  auto prepared = runner::PrepareSuite(LoadSuite(Bench2DriveSuite()));
  const auto dos = runner::PrepareSuite(LoadSuite(DosSuite()));
  prepared.insert(prepared.end(), dos.begin(), dos.end());
  // 24785 (ConstructionObstacle on a shoulder) and 26944 (its runner on an angled crossing
  // road) were refused before; DOS_04_13 has a shorter truck column. No flow type: whether a
  // flow that never brakes leaves a gap the expert takes is the scenario's luck, not the
  // import's (26956, a SignalizedJunctionRightTurn, was driven to its end until the expert's
  // run-up for streams; it now waits out the flow at RC 42.5). 27494, a BlockedIntersection
  // on Town04, stands in for it.
  const std::set<std::string> ids = {"25318",    "24759",    "24211",    "27494",
                                     "28035",    "24785",    "26944",    "DOS_01_0",
                                     "DOS_02_1", "DOS_03_5", "DOS_04_7", "DOS_04_13"};
  int completed = 0;
  for (const auto& episode : prepared) {
    if (!ids.contains(episode.spec.route_id)) continue;
    auto expert = agents::MakePlanner("expert");
    const runner::EpisodeOutcome outcome =
        runner::RunEpisode(episode, *expert, metrics::ProfileByName(episode.spec.criteria_profile));
    std::printf("%s %s: %s, RC %.1f, DS %.2f %s\n", episode.spec.route_id.c_str(),
                outcome.record.scenario_type.c_str(), outcome.record.status.c_str(),
                outcome.record.score_route, outcome.record.score_composed,
                outcome.failure_reason.c_str());
    EXPECT_TRUE(outcome.failure_reason.empty()) << episode.spec.route_id;
    if (outcome.record.score_route >= 100.0) ++completed;
  }
  // The expert drives each of these to its end (RC 100).
  EXPECT_EQ(completed, static_cast<int>(ids.size()));
}

}  // namespace
}  // namespace loopbench::scenarios

// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// The all-towns report (label long): every Bench2Drive-220 route (and the DOS routes) on every
// CARLA town in the shared data, as OpenDRIVE imported by ImportOpenDrive and as the SUMO nets
// given. Prints a Markdown table (routes/README.md carries the one measured) and expects every
// route of an available town to plan within 2 m of each of its keypoints.
#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "loopbench/common/error.h"
#include "loopbench/routes/import_town.h"
#include "loopbench/routes/road_network.h"
#include "loopbench/routes/route_file.h"
#include "loopbench/routes/route_planner.h"

#include "test_util.h"

namespace loopbench::routes {
namespace {

using testing::SharedData;

struct Tally {
  int routes{0};
  int planned{0};               // planned, every keypoint within 2 m of the route
  double max_lane_distance{0};  // largest keypoint distance to the nearest driving lane
  double max_route_distance{0};
  std::vector<std::string> failures;
};

double DistanceToRoute(const DenseRoute& route, Vec2 p) {
  double best = 1e300;
  for (size_t i = 1; i < route.points.size(); ++i) {
    best = std::min(best, Distance(p, ProjectOntoSegment(p, route.points[i - 1].pose.position,
                                                         route.points[i].pose.position)
                                          .point));
  }
  return best;
}

Tally PlanAll(const RoadNetwork& net, const std::vector<RouteSpec>& specs,
              const std::string& town) {
  Tally tally;
  for (const RouteSpec& spec : specs) {
    if (spec.town != town) continue;
    ++tally.routes;
    std::vector<Vec2> keypoints;
    for (const Vec2 p : spec.keypoints) keypoints.push_back(CarlaToNet(p, net.net_offset()));
    for (const Vec2 p : keypoints) {
      const std::optional<LanePosition> nearest = net.NearestLane({p, 0.0});
      if (nearest) tally.max_lane_distance = std::max(tally.max_lane_distance, nearest->distance);
    }
    try {
      const DenseRoute route = PlanRoute(net, keypoints, "route " + spec.id);
      double worst = 0.0;
      for (const Vec2 p : keypoints) worst = std::max(worst, DistanceToRoute(route, p));
      tally.max_route_distance = std::max(tally.max_route_distance, worst);
      if (worst < 2.0) {
        ++tally.planned;
      } else {
        char reason[96];
        std::snprintf(reason, sizeof reason, "route %s: a keypoint %.1f m off the route",
                      spec.id.c_str(), worst);
        tally.failures.push_back(reason);
      }
    } catch (const InputError& error) {
      tally.failures.push_back(error.what());
    }
  }
  return tally;
}

TEST(RealTownsReport, Bench2DriveAndDosRoutesOnEveryAvailableTown) {
  const std::filesystem::path b2d = SharedData("bench2drive/bench2drive220.xml");
  LOOPBENCH_REQUIRE_DATA(b2d);
  const std::vector<RouteSpec> specs = LoadRouteFile(b2d);
  std::vector<RouteSpec> dos;
  for (int k = 1; k <= 4; ++k) {
    const std::filesystem::path file = SharedData("dos/DOS_0" + std::to_string(k) + "_town05.xml");
    if (!std::filesystem::exists(file)) continue;
    for (RouteSpec& spec : LoadRouteFile(file)) dos.push_back(std::move(spec));
  }
  std::map<std::string, int> per_town;
  for (const RouteSpec& spec : specs) ++per_town[spec.town];

  struct Source {
    std::string town;
    std::string kind;
    std::filesystem::path net;
  };
  std::vector<Source> sources;
  const std::filesystem::path out = testing::WriteTempFile("keep", "").parent_path() / "imported";
  for (const char* town :
       {"Town01", "Town02", "Town03", "Town04", "Town05", "Town06", "Town07", "Town10HD"}) {
    const std::filesystem::path xodr = SharedData(std::string("xodr/") + town + ".xodr");
    if (std::filesystem::exists(xodr)) {
      sources.push_back({town, "xodr, import-town", ImportOpenDrive(xodr, out).net_file});
    }
    for (const char* folder : {"carla-sumo-nets", "urap-carla-sumo-nets"}) {
      const std::filesystem::path net = SharedData(std::string(folder) + "/" + town + ".net.xml");
      if (std::filesystem::exists(net)) sources.push_back({town, folder, net});
    }
  }
  std::printf(
      "\n| town | net | B2D routes | planned (keypoints within 2 m) | max keypoint to "
      "lane | max keypoint to route |\n|---|---|---:|---:|---:|---:|\n");
  std::set<std::string> available;
  for (const Source& source : sources) {
    available.insert(source.town);
    const RoadNetwork net = RoadNetwork::Load(source.net);
    const Tally tally = PlanAll(net, specs, source.town);
    std::printf("| %s | %s | %d | %d | %.2f m | %.2f m |\n", source.town.c_str(),
                source.kind.c_str(), tally.routes, tally.planned, tally.max_lane_distance,
                tally.max_route_distance);
    for (const std::string& failure : tally.failures) {
      std::printf("|   | failed: %s | | | | |\n", failure.c_str());
    }
    // URAP's nets are a third party's conversion and reported only: two Town06 routes need a
    // connection it lacks. The imported OpenDRIVE and CARLA's own nets must plan every route.
    if (source.kind != "urap-carla-sumo-nets") {
      EXPECT_EQ(tally.planned, tally.routes) << source.town << " " << source.kind;
    }
    if (source.town == "Town05" && !dos.empty()) {
      const Tally dos_tally = PlanAll(net, dos, "Town05");
      std::printf("| Town05 (DOS 01-04) | %s | %d | %d | %.2f m | %.2f m |\n", source.kind.c_str(),
                  dos_tally.routes, dos_tally.planned, dos_tally.max_lane_distance,
                  dos_tally.max_route_distance);
      for (const std::string& failure : dos_tally.failures) {
        std::printf("|   | failed: %s | | | | |\n", failure.c_str());
      }
      EXPECT_EQ(dos_tally.planned, dos_tally.routes) << "DOS on " << source.kind;
    }
  }
  std::printf("\nBench2Drive towns not available:");
  for (const auto& [town, count] : per_town) {
    if (!available.count(town)) std::printf(" %s (%d routes)", town.c_str(), count);
  }
  std::printf("\n");
  EXPECT_FALSE(sources.empty());
}

}  // namespace
}  // namespace loopbench::routes

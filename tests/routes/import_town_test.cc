// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// import-town: CARLA's OpenDRIVE Town01 becomes a net on which Bench2Drive's Town01 routes plan.
#include "loopbench/routes/import_town.h"

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "loopbench/common/error.h"
#include "loopbench/routes/road_network.h"
#include "loopbench/routes/route_file.h"
#include "loopbench/routes/route_planner.h"

#include "test_util.h"

namespace loopbench::routes {
namespace {

using testing::SharedData;

std::filesystem::path OutDir(const std::string& name) {
  return testing::WriteTempFile("keep", "").parent_path() / name;
}

TEST(ImportTown, Town01FromOpenDrive) {
  const std::filesystem::path xodr = SharedData("xodr/Town01.xodr");
  LOOPBENCH_REQUIRE_DATA(xodr);
  const ImportedTown town = ImportOpenDrive(xodr, OutDir("import_town01"));
  EXPECT_EQ(town.town, "Town01");
  EXPECT_EQ(town.net_file.filename(), "Town01.net.xml");
  const RoadNetwork net = RoadNetwork::Load(town.net_file);
  EXPECT_EQ(net.net_offset(), town.net_offset);

  // CARLA's lane types survive: sidewalks and shoulders next to the driving lanes.
  int sidewalks = 0;
  int shoulders = 0;
  for (const Lane& lane : net.lanes()) {
    sidewalks += lane.type == LaneType::kSidewalk && !lane.internal;
    shoulders += lane.type == LaneType::kShoulder;
  }
  EXPECT_GT(sidewalks, 20);
  EXPECT_GT(shoulders, 20);

  // The transform file names the offset the net carries.
  std::ifstream stream(town.transform_file);
  std::stringstream text;
  text << stream.rdbuf();
  char offset[96];
  std::snprintf(offset, sizeof offset, "[%.6f, %.6f]", net.net_offset().x, net.net_offset().y);
  EXPECT_NE(text.str().find(std::string("\"net_offset\": ") + offset), std::string::npos)
      << text.str();
  EXPECT_NE(text.str().find("y_net = -y + net_offset[1]"), std::string::npos);

  // CARLA's own co-simulation net of Town01 was made from the same map: same offset.
  const std::filesystem::path carla_net = SharedData("carla-sumo-nets/Town01.net.xml");
  if (std::filesystem::exists(carla_net)) {
    const Vec2 carla_offset = RoadNetwork::Load(carla_net).net_offset();
    EXPECT_NEAR(carla_offset.x, net.net_offset().x, 0.05);
    EXPECT_NEAR(carla_offset.y, net.net_offset().y, 0.05);
  }

  // Bench2Drive's Town01 routes, in CARLA coordinates, plan on it within 2 m of every keypoint.
  const std::filesystem::path routes = SharedData("bench2drive/bench2drive220.xml");
  LOOPBENCH_REQUIRE_DATA(routes);
  int planned = 0;
  for (const RouteSpec& spec : LoadRouteFile(routes)) {
    if (spec.town != "Town01") continue;
    std::vector<Vec2> keypoints;
    for (const Vec2 p : spec.keypoints) keypoints.push_back(CarlaToNet(p, net.net_offset()));
    const DenseRoute route = PlanRoute(net, keypoints, routes.string());
    for (size_t i = 0; i < keypoints.size(); ++i) {
      double best = 1e300;
      for (size_t k = 1; k < route.points.size(); ++k) {
        best = std::min(best,
                        Distance(keypoints[i],
                                 ProjectOntoSegment(keypoints[i], route.points[k - 1].pose.position,
                                                    route.points[k].pose.position)
                                     .point));
      }
      EXPECT_LT(best, 2.0) << "route " << spec.id << " keypoint " << i;
    }
    ++planned;
  }
  EXPECT_EQ(planned, 4);
}

TEST(ImportTown, NetconvertFailureNamesTheFileAndTheReason) {
  const std::filesystem::path bad = testing::WriteTempFile("broken.xodr", "<OpenDRIVE><header");
  try {
    ImportOpenDrive(bad, OutDir("import_broken"));
    FAIL() << "a malformed xodr imported";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), bad.string());
    EXPECT_NE(error.place().find("netconvert"), std::string::npos) << error.what();
    EXPECT_NE(error.reason().find("Error"), std::string::npos) << error.what();
  }
  EXPECT_THROW(ImportOpenDrive(bad.parent_path() / "absent.xodr", OutDir("x")), InputError);
}

}  // namespace
}  // namespace loopbench::routes

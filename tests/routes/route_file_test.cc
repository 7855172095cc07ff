// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/routes/route_file.h"

#include <gtest/gtest.h>

#include "loopbench/common/error.h"

#include "test_util.h"

namespace loopbench::routes {
namespace {

using testing::SharedData;
using testing::WriteTempFile;

TEST(RouteFile, ReadsBench2Drive220) {
  const std::filesystem::path file = SharedData("bench2drive/bench2drive220.xml");
  LOOPBENCH_REQUIRE_DATA(file);
  const std::vector<RouteSpec> routes = LoadRouteFile(file);
  ASSERT_EQ(routes.size(), 220u);
  // The first route starts on the same line as <routes>.
  EXPECT_EQ(routes[0].id, "1711");
  EXPECT_EQ(routes[0].town, "Town12");
  EXPECT_TRUE(routes[0].carla_frame);
  EXPECT_DOUBLE_EQ(routes[0].keypoints[0].x, -497.6);
  EXPECT_DOUBLE_EQ(routes[0].keypoints[0].y, 3672.9);
  for (const RouteSpec& route : routes) {
    EXPECT_FALSE(route.scenario_type.empty()) << route.id;
    EXPECT_GE(route.keypoints.size(), 17u) << route.id;
    EXPECT_LE(route.keypoints.size(), 68u) << route.id;
  }
  const auto shortest = std::find_if(routes.begin(), routes.end(),
                                     [](const RouteSpec& r) { return r.id == "25975"; });
  ASSERT_NE(shortest, routes.end());
  EXPECT_EQ(shortest->town, "Town07");
  EXPECT_EQ(shortest->keypoints.size(), 17u);
  EXPECT_DOUBLE_EQ(shortest->keypoints.back().x, -60.2);
  EXPECT_DOUBLE_EQ(shortest->keypoints.back().y, 58.8);
}

TEST(RouteFile, ReadsDosLeaderboard10) {
  const std::filesystem::path file = SharedData("dos/DOS_01_town05.xml");
  LOOPBENCH_REQUIRE_DATA(file);
  const std::vector<RouteSpec> routes = LoadRouteFile(file);
  ASSERT_EQ(routes.size(), 25u);
  EXPECT_EQ(routes[0].id, "0");
  EXPECT_EQ(routes[0].town, "Town05");
  EXPECT_TRUE(routes[0].carla_frame);
  ASSERT_EQ(routes[0].keypoints.size(), 2u);
  EXPECT_DOUBLE_EQ(routes[0].keypoints[0].x, -111.6204833984375);
  EXPECT_DOUBLE_EQ(routes[0].keypoints[1].y, 2.699314594268799);
  EXPECT_TRUE(routes[0].scenario_type.empty());
  EXPECT_EQ(routes.back().id, "24");
}

TEST(RouteFile, ReadsOwnNetFrameFormatWhateverTheLayout) {
  const std::filesystem::path file = WriteTempFile(
      "own.xml",
      R"(<routes frame="net"><route id="r1" town="town01_grid"><scenario type="PedestrianCrossing"/><keypoint x="205.25" y="20"/><keypoint
      x="300" y="194.75"/></route>
      <route id="r2" town="town01_grid">
        <keypoint x="1" y="2"/>
        <keypoint x="3" y="4"/>
      </route></routes>)");
  const std::vector<RouteSpec> routes = LoadRouteFile(file);
  ASSERT_EQ(routes.size(), 2u);
  EXPECT_EQ(routes[0].id, "r1");
  EXPECT_FALSE(routes[0].carla_frame);
  EXPECT_EQ(routes[0].scenario_type, "PedestrianCrossing");
  EXPECT_EQ(routes[0].keypoints[1], (Vec2{300.0, 194.75}));
  EXPECT_EQ(routes[1].keypoints[1], (Vec2{3.0, 4.0}));
}

TEST(RouteFile, CarlaToNetFlipsYAndAddsTheOffset) {
  EXPECT_EQ(CarlaToNet({10.0, 20.0}, {0.06, 328.61}), (Vec2{10.06, 308.61}));
}

TEST(RouteFile, ErrorsNameFileRouteAndReason) {
  const auto expect_error = [](const std::string& text, const std::vector<std::string>& needles) {
    const std::filesystem::path file = WriteTempFile("bad_routes.xml", text);
    try {
      LoadRouteFile(file);
      ADD_FAILURE() << "accepted " << text;
    } catch (const InputError& error) {
      const std::string message = error.what();
      EXPECT_EQ(error.file(), file.string());
      for (const std::string& needle : needles) {
        EXPECT_NE(message.find(needle), std::string::npos) << message << " lacks " << needle;
      }
    }
  };
  expect_error("<routes>\n<route id=\"7\" town=\"T\"><waypoint x=\"1\" y=\"oops\"/>\n",
               {"line 2", "malformed"});
  expect_error(
      "<routes>\n<route id=\"7\" town=\"T\">\n<waypoint x=\"1\" y=\"2\"/>\n"
      "<waypoint x=\"1\" y=\"oops\"/></route></routes>",
      {"route id=\"7\"", "keypoint 1", "line 4", "oops"});
  expect_error(
      "<routes><route id=\"8\" town=\"T\"><waypoints><position x=\"1\" y=\"2\"/>"
      "</waypoints></route></routes>",
      {"route id=\"8\"", "at least two"});
  expect_error("<routes><route town=\"T\"/></routes>", {"route #0", "no id"});
  expect_error("<routes/>", {"no <route>"});
  expect_error("<other/>", {"no <routes>"});
}

}  // namespace
}  // namespace loopbench::routes

// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/routes/route_planner.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "loopbench/common/error.h"
#include "loopbench/routes/route_file.h"

#include "test_util.h"

namespace loopbench::routes {
namespace {

using testing::SharedData;
using testing::Town01GridNet;

std::vector<RoadOption> DistinctOptions(const DenseRoute& route) {
  std::vector<RoadOption> options;
  for (const RoutePoint& point : route.points) {
    if (options.empty() || options.back() != point.option) options.push_back(point.option);
  }
  return options;
}

double DistanceToRoute(const DenseRoute& route, Vec2 p) {
  double best = 1e300;
  for (size_t i = 1; i < route.points.size(); ++i) {
    best = std::min(best, Distance(p, ProjectOntoSegment(p, route.points[i - 1].pose.position,
                                                         route.points[i].pose.position)
                                          .point));
  }
  return best;
}

class Town01GridPlanning : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { net_ = new RoadNetwork(RoadNetwork::Load(Town01GridNet())); }
  static void TearDownTestSuite() { delete net_; }
  static RoadNetwork* net_;

  static void ExpectEvenSpacing(const DenseRoute& route) {
    for (size_t i = 1; i < route.points.size(); ++i) {
      const double gap = Distance(route.points[i - 1].pose.position, route.points[i].pose.position);
      ASSERT_LT(gap, 1.2) << "at point " << i;
    }
  }
};
RoadNetwork* Town01GridPlanning::net_ = nullptr;

using enum RoadOption;

TEST_F(Town01GridPlanning, RightTurnAtTheSignalisedJunction) {
  // Northbound on s_c (right lane), right into c_e (eastbound right lane).
  const DenseRoute route = PlanRoute(*net_, {{205.25, 100.0}, {300.0, 194.75}}, "test");
  EXPECT_EQ(DistinctOptions(route), (std::vector{kLaneFollow, kRight, kLaneFollow}));
  EXPECT_NEAR(route.Length(), 89.0 + 89.0 + 11.0, 6.0);  // two straights and a tight turn
  ExpectEvenSpacing(route);
  for (const RoutePoint& point : route.points) {
    EXPECT_EQ(point.in_junction, point.option == kRight);
    EXPECT_NEAR(point.speed_limit, point.in_junction ? point.speed_limit : 13.89, 1e-9);
  }
  EXPECT_NEAR(route.points.front().pose.heading, std::numbers::pi / 2, 1e-9);
  EXPECT_NEAR(route.points.back().pose.heading, 0.0, 1e-9);
}

TEST_F(Town01GridPlanning, LeftTurnAndStraight) {
  // Left lane of s_c, left into c_w (westbound, left lane at y = 201.75).
  const DenseRoute left = PlanRoute(*net_, {{201.75, 100.0}, {100.0, 201.75}}, "test");
  EXPECT_EQ(DistinctOptions(left), (std::vector{kLaneFollow, kLeft, kLaneFollow}));
  EXPECT_NEAR(std::cos(left.points.back().pose.heading), -1.0, 1e-9);  // west
  // Straight through c from s_c to c_n.
  const DenseRoute straight = PlanRoute(*net_, {{205.25, 100.0}, {205.25, 300.0}}, "test");
  EXPECT_EQ(DistinctOptions(straight), (std::vector{kLaneFollow, kStraight, kLaneFollow}));
  EXPECT_NEAR(straight.Length(), 200.0, 0.5);
  ExpectEvenSpacing(straight);
}

TEST_F(Town01GridPlanning, ChangesLaneBeforeALeftTurn) {
  // From the right lane of s_c, a left turn at c needs the left lane first.
  const DenseRoute route = PlanRoute(*net_, {{205.25, 50.0}, {100.0, 201.75}}, "test");
  EXPECT_EQ(DistinctOptions(route),
            (std::vector{kChangeLaneLeft, kLaneFollow, kLeft, kLaneFollow}));
  ExpectEvenSpacing(route);
  // The change starts at the first keypoint and ends on the left lane's centre line.
  const auto last_change =
      std::find_if(route.points.rbegin(), route.points.rend(),
                   [](const RoutePoint& p) { return p.option == kChangeLaneLeft; });
  EXPECT_NEAR(last_change->pose.position.x, 201.75, 0.5);
}

TEST_F(Town01GridPlanning, LeftTurnAtThePriorityJunction) {
  // Eastbound on the south perimeter (sw_s), left at the priority T-junction s into s_c.
  const DenseRoute route = PlanRoute(*net_, {{100.0, -1.75}, {201.75, 100.0}}, "test");
  EXPECT_EQ(DistinctOptions(route), (std::vector{kLaneFollow, kLeft, kLaneFollow}));
  // Through s straight on the perimeter.
  const DenseRoute straight = PlanRoute(*net_, {{100.0, -5.25}, {300.0, -5.25}}, "test");
  EXPECT_EQ(DistinctOptions(straight), (std::vector{kLaneFollow, kStraight, kLaneFollow}));
}

TEST_F(Town01GridPlanning, ManyKeypointsAndALoopBack) {
  // Keypoints every 2 m along one lane, a small backward jitter, then on across c.
  std::vector<Vec2> keypoints;
  for (double y = 20.0; y < 180.0; y += 2.0) keypoints.push_back({205.25, y});
  keypoints.push_back({205.25, 179.5});  // 0.5 m behind the previous one: not a loop
  keypoints.push_back({205.25, 300.0});
  const DenseRoute route = PlanRoute(*net_, keypoints, "test");
  EXPECT_NEAR(route.Length(), 280.0, 0.5);
  for (const Vec2 keypoint : keypoints) EXPECT_LT(DistanceToRoute(route, keypoint), 0.01);
}

TEST_F(Town01GridPlanning, KeypointFarFromAnyLane) {
  try {
    PlanRoute(*net_, {{205.25, 100.0}, {100.0, 100.0}}, "my_routes.xml");
    FAIL() << "a keypoint 90 m from the road was accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), "my_routes.xml");
    EXPECT_EQ(error.place(), "keypoint 1");
    EXPECT_NE(error.reason().find("keypoint 1 is 9"), std::string::npos) << error.what();
    EXPECT_NE(error.reason().find("m from the nearest driving lane"), std::string::npos);
  }
}

TEST(RoutePlanner, UnconnectedKeypointsNameBothIndices) {
  const std::filesystem::path file = testing::WriteTempFile("oneway.net.xml", R"(<net version="1.9">
  <edge id="ab" from="a" to="b"><lane id="ab_0" index="0" speed="10" shape="0,0 100,0"/></edge>
  <edge id="cd" from="c" to="d"><lane id="cd_0" index="0" speed="10" shape="0,50 100,50"/></edge>
</net>)");
  const RoadNetwork net = RoadNetwork::Load(file);
  // Forward on one lane works; backwards and across do not.
  EXPECT_EQ(PlanRoute(net, {{10, 0}, {90, 0}}, "r").points.size(), 81u);
  try {
    PlanRoute(net, {{10, 0}, {90, 0}, {50, 50}}, "r");
    FAIL() << "unconnected keypoints planned";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("keypoint 2"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("keypoint 1"), std::string::npos) << error.what();
  }
  EXPECT_THROW(PlanRoute(net, {{90, 0}, {10, 0}}, "r"), InputError);
}

// Plans every route of `route_file` on `town` and checks each keypoint lies on the route.
void ExpectRoutesPlan(const std::string& net_name, const std::string& route_name,
                      const std::string& town) {
  const std::filesystem::path net_file = SharedData("carla-sumo-nets/" + net_name);
  const std::filesystem::path route_file = SharedData(route_name);
  LOOPBENCH_REQUIRE_DATA(net_file);
  LOOPBENCH_REQUIRE_DATA(route_file);
  const RoadNetwork net = RoadNetwork::Load(net_file);
  int planned = 0;
  for (const RouteSpec& spec : LoadRouteFile(route_file)) {
    if (spec.town != town) continue;
    std::vector<Vec2> keypoints;
    for (const Vec2 p : spec.keypoints) keypoints.push_back(CarlaToNet(p, net.net_offset()));
    const DenseRoute route = PlanRoute(net, keypoints, route_file.string());
    for (size_t i = 0; i < keypoints.size(); ++i) {
      EXPECT_LT(DistanceToRoute(route, keypoints[i]), 2.0)
          << "route " << spec.id << " keypoint " << i;
    }
    ++planned;
  }
  EXPECT_GT(planned, 0);
}

TEST(RoutePlanner, DosAndBench2DriveRoutesOnCarlaTown05) {
  ExpectRoutesPlan("Town05.net.xml", "dos/DOS_01_town05.xml", "Town05");
  ExpectRoutesPlan("Town05.net.xml", "bench2drive/bench2drive220.xml", "Town05");
}

TEST(RoutePlanner, Bench2DriveRoutesOnCarlaTown01) {
  const std::filesystem::path net_file = SharedData("carla-sumo-nets/Town01.net.xml");
  const std::filesystem::path route_file = SharedData("bench2drive/bench2drive220.xml");
  LOOPBENCH_REQUIRE_DATA(net_file);
  LOOPBENCH_REQUIRE_DATA(route_file);
  const RoadNetwork net = RoadNetwork::Load(net_file);
  int planned = 0;
  for (const RouteSpec& spec : LoadRouteFile(route_file)) {
    if (spec.town != "Town01") continue;
    std::vector<Vec2> keypoints;
    for (const Vec2 p : spec.keypoints) keypoints.push_back(CarlaToNet(p, net.net_offset()));
    const DenseRoute route = PlanRoute(net, keypoints, route_file.string());
    ASSERT_GT(route.points.size(), 10u) << spec.id;
    for (size_t i = 0; i < keypoints.size(); ++i) {
      EXPECT_LT(DistanceToRoute(route, keypoints[i]), 2.0)
          << "route " << spec.id << " keypoint " << i;
    }
    // No detours: the route is at most a little longer than the keypoint polyline.
    double polyline = 0.0;
    for (size_t i = 1; i < keypoints.size(); ++i)
      polyline += Distance(keypoints[i - 1], keypoints[i]);
    EXPECT_LT(route.Length(), polyline * 1.3 + 10.0) << spec.id;
    std::printf("route %s: %zu keypoints, %.1f m dense\n", spec.id.c_str(), keypoints.size(),
                route.Length());
    ++planned;
  }
  EXPECT_EQ(planned, 4);
}

}  // namespace
}  // namespace loopbench::routes

namespace loopbench::routes {
namespace {

// The five default routes routes/towns/README.md suggests; each must plan, be 150 to 400 m long
// and meet its junctions with the road options a planner is told.
struct DefaultRoute {
  const char* name;
  Vec2 start;
  Vec2 end;
  std::vector<RoadOption> options;
};

TEST(RoutePlanner, DefaultRoutesOfTown01Grid) {
  const RoadNetwork net = RoadNetwork::Load(testing::Town01GridNet());
  using enum RoadOption;
  const std::vector<DefaultRoute> routes = {
      {"signalised right", {205.25, 40.0}, {360.0, 194.75}, {kLaneFollow, kRight, kLaneFollow}},
      {"signalised left", {201.75, 40.0}, {40.0, 201.75}, {kLaneFollow, kLeft, kLaneFollow}},
      {"signalised straight",
       {205.25, 40.0},
       {205.25, 360.0},
       {kLaneFollow, kStraight, kLaneFollow}},
      {"priority left", {60.0, -1.75}, {201.75, 150.0}, {kLaneFollow, kLeft, kLaneFollow}},
      {"priority right", {194.75, 150.0}, {60.0, 5.25}, {kLaneFollow, kRight, kLaneFollow}},
  };
  for (const DefaultRoute& spec : routes) {
    const DenseRoute route = PlanRoute(net, {spec.start, spec.end}, spec.name);
    std::printf("%s: %.1f m\n", spec.name, route.Length());
    EXPECT_GE(route.Length(), 150.0) << spec.name;
    EXPECT_LE(route.Length(), 400.0) << spec.name;
    EXPECT_EQ(DistinctOptions(route), spec.options) << spec.name;
  }
}

}  // namespace
}  // namespace loopbench::routes

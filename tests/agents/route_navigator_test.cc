// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/agents/route_navigator.h"

#include <gtest/gtest.h>

namespace loopbench::agents {
namespace {

// A 200 m route east along y = 0 with a left turn section between 100 m and 110 m.
DenseRoute StraightRouteWithTurnSection() {
  DenseRoute route;
  for (int i = 0; i <= 200; ++i) {
    RoutePoint point;
    point.pose = {{static_cast<double>(i), 0.0}, 0.0};
    point.option = (i >= 100 && i < 110) ? RoadOption::kLeft : RoadOption::kLaneFollow;
    route.points.push_back(point);
  }
  return route;
}

TEST(DownsampleRoute, KeepsEndsOptionChangesAndEvery50Metres) {
  const auto plan = DownsampleRoute(StraightRouteWithTurnSection(), 50.0);
  std::vector<double> xs;
  for (const auto& point : plan) xs.push_back(point.pose.position.x);
  // 0 (start), 51 (> 50 m), 100 (turn starts), 110 (turn ends), 161 (> 50 m), 200 (end).
  EXPECT_EQ(xs, (std::vector<double>{0, 51, 100, 110, 161, 200}));
}

TEST(RouteNavigator, TargetIsNextPlanPointAndAdvancesWithinFourMetres) {
  RouteNavigator navigator(DownsampleRoute(StraightRouteWithTurnSection()));
  EXPECT_DOUBLE_EQ(navigator.Update({0.0, 0.0}).pose.position.x, 51.0);
  // 3 m short of the point at 51: it is popped, the target becomes the turn's start.
  const RoutePoint& target = navigator.Update({48.0, 0.0});
  EXPECT_DOUBLE_EQ(target.pose.position.x, 100.0);
  EXPECT_EQ(target.option, RoadOption::kLeft);
  // Far from every point: nothing is popped.
  EXPECT_DOUBLE_EQ(navigator.Update({70.0, 0.0}).pose.position.x, 100.0);
  // Driving on to the end, the last point becomes and stays the target.
  for (double x = 70.0; x <= 199.0; x += 1.0) navigator.Update({x, 0.0});
  EXPECT_DOUBLE_EQ(navigator.Update({199.0, 0.0}).pose.position.x, 200.0);
}

}  // namespace
}  // namespace loopbench::agents

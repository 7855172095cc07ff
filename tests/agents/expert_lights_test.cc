// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// The expert at a light that turns red with no yellow while its front is already over the stop
// line (Bench2Drive's VanillaSignalizedTurnEncounterGreenLight: a short green, then all red).
// Running the light counts when the ego's tail (0.8 of the half length behind its centre to
// 1 m behind its rear) crosses the line, so the ego stops when it still can before that.
#include <gtest/gtest.h>

#include "expert_planner.h"
#include "expert_scene.h"

namespace loopbench::agents {
namespace {

constexpr double kLine = 40.0;  // m: the stop line across the route

class ExpertLightsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scene_.route = test_scene::StraightRoute(200);
    scene_.stop_lines.push_back({"tls", 0, "lane", {kLine, 1.75}, {kLine, -1.75}, 0.0});
    scene_.signals = {SignalState::kRed};
    expert_.Reset(0);
  }

  /// One step with the ego's front `front_over` m past the line at `speed` m/s.
  VehicleControl StepOver(double front_over, double speed) {
    EgoState& ego = scene_.observation.ego;
    ego.pose = {{kLine + front_over - ego.length / 2.0, 0.0}, 0.0};
    ego.velocity = {speed, 0.0};
    return expert_.Step(scene_.observation);
  }

  test_scene::ExpertScene scene_;
  ExpertPlanner expert_;
};

TEST_F(ExpertLightsTest, StopsForARedThatComesWithItsFrontOverTheLineWhenItCan) {
  // 3 m/s stops in 0.8 m at 6 m/s^2; the tail is 2.9 m short of the line.
  const VehicleControl control = StepOver(1.5, 3.0);
  EXPECT_GT(control.brake, 0.5);
  EXPECT_EQ(control.throttle, 0.0);
}

TEST_F(ExpertLightsTest, StopsForARedWithItsCentreJustPastTheLine) {
  // Centre 1 m past the line, 1.5 m/s: the tail is still 0.96 m short of it.
  const VehicleControl control = StepOver(1.0 + scene_.observation.ego.length / 2.0, 1.5);
  EXPECT_GT(control.brake, 0.5);
}

TEST_F(ExpertLightsTest, StaysStoppedOverTheLineUntilGreen) {
  EXPECT_GT(StepOver(2.0, 0.0).brake, 0.5);
  scene_.signals = {SignalState::kGreen};
  EXPECT_GT(StepOver(2.0, 0.0).throttle, 0.0);
}

TEST_F(ExpertLightsTest, GoesOnThroughARedItCannotStopForBeforeItsTailCrosses) {
  // 9 m/s needs 6.75 m at 6 m/s^2; the tail is 2.4 m short: braking would only end over it.
  const VehicleControl control = StepOver(2.0, 9.0);
  EXPECT_EQ(control.brake, 0.0);
}

}  // namespace
}  // namespace loopbench::agents
